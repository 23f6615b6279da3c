#pragma once
// TSM steps 1-6: relative inverse depth -> preliminary binary free-space map.

#include <vector>

#include <opencv2/core/mat.hpp>

namespace saferpath::tsm {

// Constants of the preliminary map; defaults are the official code's (docs/official-code.md §B.2).
// No defaults here: the tsm schema holds them (tsm_parameters.h; classifier_defaults()).
struct ClassifierSettings {
  int blur_kernel{};            // Gaussian kernel side, odd, pixels
  double blur_sigma{};        // pixels; 0 = derived from the kernel as OpenCV does (1.1 for 5)
  int sobel_kernel{};           // 1, 3, 5 or 7
  double row_weight_offset{};  // w(row) = offset + slope * row / H
  double row_weight_slope{};
  double threshold_factor{};  // tau = mean(w |g_y|) * factor
  int bottom_rows{};            // rows at the image bottom forced traversable
  double min_gradient{};     // w |g_y| must also exceed this to be free (0 = official)
};

// Labels each pixel of a disparity-like image (CV_32FC1, larger = nearer) as free (255) or
// obstacle (0): a ground plane has a steady vertical disparity gradient, obstacles and far
// walls have a flat one. NaN and negative inputs count as 0, values above 1 as 1.
// Buffers are kept between calls (no reallocation for a constant size).
// Thread-safety: one thread at a time per object.
class FreeSpaceClassifier {
 public:
  explicit FreeSpaceClassifier(const ClassifierSettings& settings);

  // Writes the preliminary free-space mask (CV_8UC1, 255 = free) of `disparity` to `free_mask`.
  void classify(const cv::Mat& disparity, cv::Mat& free_mask);

  // Results of the last classify(), for the refinement: the smoothed input normalised to
  // [0, 1] only up to the factor gradient_scale(); gradients must be multiplied by it.
  const cv::Mat& smoothed() const { return blurred_; }
  double gradient_scale() const { return gradient_scale_; }
  // Signed vertical gradient of the normalised image (CV_32FC1, gradient_scale applied).
  const cv::Mat& vertical_gradient() const { return gradient_y_; }
  // w(row) for every row of the last image.
  const std::vector<float>& row_weights() const { return row_weights_; }
  // The threshold tau on w |g_y| of the last image.
  double threshold() const { return threshold_; }
  const ClassifierSettings& settings() const { return settings_; }

 private:
  ClassifierSettings settings_;
  cv::Mat sanitised_, blurred_, gradient_y_;
  std::vector<float> row_weights_;
  std::vector<float> row_sums_;  // sum of |g_y| per row
  double gradient_scale_ = 1.0;
  double threshold_ = 0.0;
};

}  // namespace saferpath::tsm
