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
  // min and max are exact in any order, so eight interleaved accumulators (which the compiler
  // can keep in vector registers) give the same extremes as one scan.
  constexpr int kLanes = 8;
  float lo_lane[kLanes], hi_lane[kLanes];
  std::fill(lo_lane, lo_lane + kLanes, 1.0f);
  std::fill(hi_lane, hi_lane + kLanes, 0.0f);
  for (int r = 0; r < rows; ++r) {
    const float* in = disparity.ptr<float>(r);
    float* out = sanitised_.ptr<float>(r);
    int c = 0;
    for (; c + kLanes <= cols; c += kLanes)
      for (int j = 0; j < kLanes; ++j) {
        const float v = in[c + j] >= 0.0f ? std::min(in[c + j], 1.0f) : 0.0f;  // NaN -> 0, inf -> 1
        out[c + j] = v;
        lo_lane[j] = std::min(lo_lane[j], v);
        hi_lane[j] = std::max(hi_lane[j], v);
      }
    for (; c < cols; ++c) {
      const float v = in[c] >= 0.0f ? std::min(in[c], 1.0f) : 0.0f;
      out[c] = v;
      lo_lane[0] = std::min(lo_lane[0], v);
      hi_lane[0] = std::max(hi_lane[0], v);
    }
  }
  const float lo = *std::min_element(lo_lane, lo_lane + kLanes), hi = *std::max_element(hi_lane, hi_lane + kLanes);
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
  for (int r = 0; r < rows; ++r)
    row_weights_[static_cast<std::size_t>(r)] =
        static_cast<float>(settings_.row_weight_offset + settings_.row_weight_slope * r / rows);
  // Each row's sum of |g_y| is accumulated in float from left to right; four rows at a time
  // (independent chains, the same additions in the same order), then weighted in row order.
  row_sums_.resize(static_cast<std::size_t>(rows));
  int r = 0;
  for (; r + 4 <= rows; r += 4) {
    const float *g0 = gradient_y_.ptr<float>(r), *g1 = gradient_y_.ptr<float>(r + 1),
                *g2 = gradient_y_.ptr<float>(r + 2), *g3 = gradient_y_.ptr<float>(r + 3);
    float s0 = 0.0f, s1 = 0.0f, s2 = 0.0f, s3 = 0.0f;
    for (int c = 0; c < cols; ++c) {
      s0 += std::abs(g0[c]);
      s1 += std::abs(g1[c]);
      s2 += std::abs(g2[c]);
      s3 += std::abs(g3[c]);
    }
    float* sums = &row_sums_[static_cast<std::size_t>(r)];
    sums[0] = s0;
    sums[1] = s1;
    sums[2] = s2;
    sums[3] = s3;
  }
  for (; r < rows; ++r) {
    const float* g = gradient_y_.ptr<float>(r);
    float row_sum = 0.0f;
    for (int c = 0; c < cols; ++c) row_sum += std::abs(g[c]);
    row_sums_[static_cast<std::size_t>(r)] = row_sum;
  }
  double sum = 0.0;
  for (std::size_t row = 0; row < row_sums_.size(); ++row)
    sum += static_cast<double>(row_weights_[row]) * row_sums_[row];
  threshold_ = sum / (static_cast<double>(rows) * cols) * settings_.threshold_factor;

  // Step 6: a strong weighted vertical gradient is floor; the bottom rows are forced free.
  free_mask.create(rows, cols, CV_8UC1);
  const float tau = static_cast<float>(threshold_);
  const float floor_gradient = static_cast<float>(settings_.min_gradient);
  // Without the floor (min_gradient <= 0) the second test always holds (g is finite).
  const float floor_limit = floor_gradient > 0.0f ? floor_gradient : -INFINITY;
  const int forced_from = rows - std::min(settings_.bottom_rows, rows);
  for (int row = 0; row < rows; ++row) {
    unsigned char* out = free_mask.ptr<unsigned char>(row);
    if (row >= forced_from) {
      std::fill(out, out + cols, static_cast<unsigned char>(255));
      continue;
    }
    const float* g = gradient_y_.ptr<float>(row);
    const float w = row_weights_[static_cast<std::size_t>(row)];
    for (int c = 0; c < cols; ++c) {
      const float weighted = w * std::abs(g[c]);
      out[c] = static_cast<unsigned char>(((weighted >= tau) & (weighted > floor_limit)) ? 255 : 0);
    }
  }
}

}  // namespace saferpath::tsm
