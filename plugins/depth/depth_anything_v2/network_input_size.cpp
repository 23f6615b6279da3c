#include "network_input_size.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace saferpath::depth {
namespace {

// Upstream constrain_to_multiple_of(x, min_val) without max_val.
int constrain_to_multiple_of(double x, int multiple, int min_value) {
  const double m = multiple;
  int y = static_cast<int>(std::nearbyint(x / m) * m);  // numpy round: half to even (default FE_TONEAREST)
  if (y < min_value) y = static_cast<int>(std::ceil(x / m) * m);
  return y;
}

}  // namespace

cv::Size network_input_size(cv::Size frame, int input_size, int multiple) {
  if (frame.width <= 0 || frame.height <= 0) throw std::invalid_argument("depth: empty frame");
  if (input_size <= 0 || multiple <= 0) throw std::invalid_argument("depth: input size and multiple must be > 0");
  const double scale_h = static_cast<double>(input_size) / frame.height;
  const double scale_w = static_cast<double>(input_size) / frame.width;
  const double scale = std::max(scale_h, scale_w);
  return {constrain_to_multiple_of(scale * frame.width, multiple, input_size),
          constrain_to_multiple_of(scale * frame.height, multiple, input_size)};
}

}  // namespace saferpath::depth
