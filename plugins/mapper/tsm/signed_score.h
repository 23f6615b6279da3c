#pragma once
// TSM signed distance score: + inside obstacles, - in free space, normalised to [-1, 1].

#include <opencv2/core/mat.hpp>

namespace saferpath::tsm {

// How distances become scores.
// No defaults here: the tsm schema holds them (tsm_parameters.h; score_defaults()).
struct ScoreSettings {
  enum class Normalisation {
    kFrameMax,    // divide by the largest |score| of the frame (official)
    kFixedScale,  // divide by `distance_scale` pixels, then clip to [-1, 1]
  };
  Normalisation normalisation{};
  double distance_scale{};  // pixels, > 0 (kFixedScale)
  // Pixels subtracted from every distance, so that bilinear interpolation crosses 0 exactly
  // midway between the last free and the first obstacle pixel centre. 0 = official (no pixel
  // is 0; the boundary pixels are +-1 / max).
  double boundary_offset{};
};

// Computes the score image of a free-space mask. Thread-safety: one thread at a time per
// object; buffers are kept between calls.
class SignedScore {
 public:
  explicit SignedScore(const ScoreSettings& settings);

  // In:  free_mask CV_8UC1, non-zero = free, 0 = obstacle.
  // Out: score CV_32FC1 of the same size (reallocated only when its size or type differs):
  //      obstacle pixel p: +(d_O(p) - offset) / scale, free pixel: -(d_P(p) - offset) / scale,
  //      d_O / d_P = exact Euclidean distance (cv::distanceTransform DIST_L2,
  //      DIST_MASK_PRECISE) to the nearest pixel of the other region. All free gives -1
  //      everywhere, all obstacle +1; never NaN.
  void compute(const cv::Mat& free_mask, cv::Mat& score);

  // The unnormalised distances of the last compute() (pixels; 0 on the other region).
  const cv::Mat& obstacle_distance() const { return obstacle_distance_; }
  const cv::Mat& free_distance() const { return free_distance_; }

 private:
  // `distance` = cv::distanceTransform(region) (exact Euclidean), computed on the region's
  // bounding box only.
  static void distance_in_region(const cv::Mat& region, cv::Mat& distance);

  ScoreSettings settings_;
  cv::Mat obstacle_mask_, obstacle_distance_, free_distance_;
};

}  // namespace saferpath::tsm
