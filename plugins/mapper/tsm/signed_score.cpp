#include "signed_score.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace saferpath::tsm {

SignedScore::SignedScore(const ScoreSettings& settings) : settings_(settings) {}

void SignedScore::compute(const cv::Mat& free_mask, cv::Mat& score) {
  score.create(free_mask.size(), CV_32FC1);
  const int free_count = cv::countNonZero(free_mask);
  const int total = static_cast<int>(free_mask.total());
  if (free_count == 0 || free_count == total) {  // one region only: no boundary to measure from
    score.setTo(free_count == 0 ? 1.0f : -1.0f);
    obstacle_distance_.create(free_mask.size(), CV_32FC1);
    free_distance_.create(free_mask.size(), CV_32FC1);
    obstacle_distance_.setTo(0.0f);
    free_distance_.setTo(0.0f);
    return;
  }
  cv::compare(free_mask, 0, obstacle_mask_, cv::CMP_EQ);
  // distanceTransform gives each non-zero pixel its distance to the nearest zero pixel.
  cv::distanceTransform(obstacle_mask_, obstacle_distance_, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  cv::distanceTransform(free_mask, free_distance_, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);

  const float offset = static_cast<float>(settings_.boundary_offset);
  float largest = 0.0f;
  for (int r = 0; r < score.rows; ++r) {
    const unsigned char* free = free_mask.ptr<unsigned char>(r);
    const float* d_obstacle = obstacle_distance_.ptr<float>(r);
    const float* d_free = free_distance_.ptr<float>(r);
    float* out = score.ptr<float>(r);
    for (int c = 0; c < score.cols; ++c) {
      out[c] = free[c] ? offset - d_free[c] : d_obstacle[c] - offset;
      largest = std::max(largest, std::abs(out[c]));
    }
  }
  const bool frame_max = settings_.normalisation == ScoreSettings::Normalisation::kFrameMax;
  const float scale = frame_max ? largest : static_cast<float>(settings_.distance_scale);
  if (!(scale > 0.0f)) {
    score.setTo(0.0f);
    return;
  }
  const float inverse = 1.0f / scale;
  for (int r = 0; r < score.rows; ++r) {
    float* out = score.ptr<float>(r);
    for (int c = 0; c < score.cols; ++c) out[c] = std::clamp(out[c] * inverse, -1.0f, 1.0f);
  }
}

}  // namespace saferpath::tsm
