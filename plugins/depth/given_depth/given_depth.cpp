// `given_depth` depth estimator: the relative inverse depth the caller already has
// (Observation::relative_depth — a stereo disparity, another network's output), passed on in
// the depth contract's form: CV_32FC1 in [0, 1], larger = nearer, at the RGB image's size
// (or its own when the observation has no RGB image). For hosts that estimate depth themselves.
#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "saferpath/depth_estimator.h"
#include "saferpath/plugin.h"

namespace saferpath {
namespace {

class GivenDepth final : public DepthEstimator {
 public:
  static ParameterSchema schema() {
    ParameterSchema s;
    s.add_enum("normalisation", "minmax", {"minmax", "none"},
               "minmax: per-frame (d - min) / (max - min), as the official Depth-Anything-V2 post-processing "
               "(a constant frame gives 0); none: the values are already in [0, 1] (others are an error)");
    return s;
  }

  GivenDepth(const Parameters& p, const PluginContext&) : minmax_(p.get_enum("normalisation") == "minmax") {}

  cv::Mat estimate(const Observation& observation) override {
    const cv::Mat& given = observation.relative_depth;
    if (given.empty())
      throw std::runtime_error("given_depth: the observation has no relative depth image (Observation::relative_depth)");
    if (given.channels() != 1 || (given.depth() != CV_32F && given.depth() != CV_64F))
      throw std::runtime_error("given_depth: Observation::relative_depth must be one channel of float or double, got "
                               "type " + std::to_string(given.type()));
    cv::Mat out;
    given.convertTo(out, CV_32F);
    if (!cv::checkRange(out, true, nullptr, -1e30, 1e30))
      throw std::runtime_error("given_depth: Observation::relative_depth holds a non-finite value");
    const cv::Size size = observation.rgb.empty() ? out.size() : observation.rgb.size();
    if (out.size() != size) {
      cv::Mat resized;
      cv::resize(out, resized, size, 0, 0, size.area() < out.size().area() ? cv::INTER_AREA : cv::INTER_LINEAR);
      out = resized;
    }
    double lo = 0.0, hi = 0.0;
    cv::minMaxLoc(out, &lo, &hi);
    if (minmax_) {
      if (hi > lo) {
        out = (out - lo) / (hi - lo);
      } else {
        out.setTo(0.0);
      }
    } else if (lo < 0.0 || hi > 1.0) {
      throw std::runtime_error("given_depth: normalisation none needs values in [0, 1], found [" + std::to_string(lo) +
                               ", " + std::to_string(hi) + "]");
    }
    return out;
  }

 private:
  bool minmax_;
};

}  // namespace
}  // namespace saferpath

SAFERPATH_REGISTER_PLUGIN(saferpath::GivenDepth, "given_depth",
                          "The caller's own relative inverse depth (Observation::relative_depth), normalised to [0, 1]")
