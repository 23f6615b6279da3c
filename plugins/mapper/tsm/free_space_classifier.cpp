#include "free_space_classifier.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace saferpath::tsm {

FreeSpaceClassifier::FreeSpaceClassifier(const ClassifierSettings& settings) : settings_(settings) {}

void FreeSpaceClassifier::classify(const cv::Mat& disparity, cv::Mat& free_mask) {
  const int rows = disparity.rows, cols = disparity.cols;
  // Step 1, normalisation to [0, 1]. Blur and Sobel are linear, so (d - min) / (max - min)
  // is applied as the Sobel scale instead of an extra pass over the image.
  sanitised_.create(rows, cols, CV_32FC1);
  float lo = 1.0f, hi = 0.0f;
  for (int r = 0; r < rows; ++r) {
    const float* in = disparity.ptr<float>(r);
    float* out = sanitised_.ptr<float>(r);
    for (int c = 0; c < cols; ++c) {
      const float v = in[c] >= 0.0f ? std::min(in[c], 1.0f) : 0.0f;  // NaN -> 0, inf -> 1
      out[c] = v;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  gradient_scale_ = hi - lo > 1e-6f ? 1.0 / (static_cast<double>(hi) - lo) : 0.0;

  // Steps 2-3: Gaussian smoothing, vertical Sobel.
  const int k = settings_.blur_kernel;
  if (k > 1)
    cv::GaussianBlur(sanitised_, blurred_, cv::Size(k, k), settings_.blur_sigma, settings_.blur_sigma);
  else
    sanitised_.copyTo(blurred_);
  cv::Sobel(blurred_, gradient_y_, CV_32F, 0, 1, settings_.sobel_kernel, gradient_scale_);

  // Steps 4-5: row weight and the threshold tau = mean(w |g_y|) * factor.
  row_weights_.resize(static_cast<std::size_t>(rows));
  double sum = 0.0;
  for (int r = 0; r < rows; ++r) {
    const float w = static_cast<float>(settings_.row_weight_offset + settings_.row_weight_slope * r / rows);
    row_weights_[static_cast<std::size_t>(r)] = w;
    const float* g = gradient_y_.ptr<float>(r);
    float row_sum = 0.0f;
    for (int c = 0; c < cols; ++c) row_sum += std::abs(g[c]);
    sum += static_cast<double>(w) * row_sum;
  }
  threshold_ = sum / (static_cast<double>(rows) * cols) * settings_.threshold_factor;

  // Step 6: a strong weighted vertical gradient is floor; the bottom rows are forced free.
  free_mask.create(rows, cols, CV_8UC1);
  const float tau = static_cast<float>(threshold_);
  const float floor_gradient = static_cast<float>(settings_.min_gradient);
  const int forced_from = rows - std::min(settings_.bottom_rows, rows);
  for (int r = 0; r < rows; ++r) {
    unsigned char* out = free_mask.ptr<unsigned char>(r);
    if (r >= forced_from) {
      std::fill(out, out + cols, static_cast<unsigned char>(255));
      continue;
    }
    const float* g = gradient_y_.ptr<float>(r);
    const float w = row_weights_[static_cast<std::size_t>(r)];
    for (int c = 0; c < cols; ++c) {
      const float weighted = w * std::abs(g[c]);
      out[c] = (weighted >= tau && (floor_gradient <= 0.0f || weighted > floor_gradient)) ? 255 : 0;
    }
  }
}

}  // namespace saferpath::tsm
