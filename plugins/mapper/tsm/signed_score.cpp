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
  distance_in_region(obstacle_mask_, obstacle_distance_);
  distance_in_region(free_mask, free_distance_);

  // The normalisation scale: the largest |score|. Rounding is monotonic, so over a region
  // |d - offset| is largest at the region's largest or smallest distance; the smallest is 1
  // (some pixel of each region has a 4-neighbour in the other), and the other region's zeros
  // cannot exceed the largest one.
  const float offset = static_cast<float>(settings_.boundary_offset);
  const bool frame_max = settings_.normalisation == ScoreSettings::Normalisation::kFrameMax;
  float scale = static_cast<float>(settings_.distance_scale);
  if (frame_max) {
    double obstacle_max = 0.0, free_max = 0.0;
    cv::minMaxLoc(obstacle_distance_, nullptr, &obstacle_max);
    cv::minMaxLoc(free_distance_, nullptr, &free_max);
    scale = std::max({std::abs(static_cast<float>(obstacle_max) - offset),
                      std::abs(static_cast<float>(free_max) - offset), std::abs(1.0f - offset)});
  }
  if (!(scale > 0.0f)) {
    score.setTo(0.0f);
    return;
  }
  // +(d_O - offset) on obstacles, -(d_P - offset) = offset - d_P on free pixels, scaled, clipped.
  const float inverse = 1.0f / scale;
  for (int r = 0; r < score.rows; ++r) {
    const unsigned char* free = free_mask.ptr<unsigned char>(r);
    const float* d_obstacle = obstacle_distance_.ptr<float>(r);
    const float* d_free = free_distance_.ptr<float>(r);
    float* out = score.ptr<float>(r);
    for (int c = 0; c < score.cols; ++c) {
      const float value = free[c] ? offset - d_free[c] : d_obstacle[c] - offset;
      out[c] = std::clamp(value * inverse, -1.0f, 1.0f);
    }
  }
}

void SignedScore::distance_in_region(const cv::Mat& region, cv::Mat& distance) {
  // Only inside the bounding box of the region grown by one pixel: the nearest zero pixel of
  // any region pixel p lies in it (clamping a zero pixel q outside it onto the grown box moves
  // q closer to p, onto a pixel outside the region, i.e. a zero pixel), so the distances equal
  // those of the whole image; outside it every pixel is zero, with distance 0.
  const cv::Rect image(0, 0, region.cols, region.rows);
  const cv::Rect box = cv::boundingRect(region);
  const cv::Rect roi = cv::Rect(box.x - 1, box.y - 1, box.width + 2, box.height + 2) & image;
  distance.create(region.size(), CV_32FC1);
  const cv::Rect outside[] = {
      cv::Rect(0, 0, image.width, roi.y), cv::Rect(0, roi.br().y, image.width, image.height - roi.br().y),
      cv::Rect(0, roi.y, roi.x, roi.height), cv::Rect(roi.br().x, roi.y, image.width - roi.br().x, roi.height)};
  for (const cv::Rect& rect : outside)
    if (!rect.empty()) distance(rect).setTo(0.0f);
  cv::Mat inside = distance(roi);
  cv::distanceTransform(region(roi), inside, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
}

}  // namespace saferpath::tsm
