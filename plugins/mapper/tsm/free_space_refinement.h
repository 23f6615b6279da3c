#pragma once
// TSM refinement of the preliminary free-space map by horizontal and vertical gradient
// analysis (the official code's "gradient refinement" is a no-op; this one does real work).

#include <vector>

#include <opencv2/core/mat.hpp>

#include "free_space_classifier.h"

namespace saferpath::tsm {

// Switches and constants of the refinement; each step can be turned off on its own.
// No defaults here: the tsm schema holds them (tsm_parameters.h; refinement_defaults()).
struct RefinementSettings {
  bool enabled{};
  // Side edges: a pixel whose horizontal disparity gradient dominates its vertical one
  // (|g_x| > |g_y|) and is strong (w |g_x| >= side_edge_factor * tau) is a depth
  // discontinuity at an obstacle's side, not floor: it becomes obstacle. 0 = off.
  double side_edge_factor{};
  // Top edges: a vertical gradient above jump_factor times the median |g_y| of the
  // preliminary free pixels is a depth jump (an obstacle's top edge), not floor slope: a
  // floor's disparity is (nearly) linear in the row, so its gradient is (nearly) constant.
  // 0 = off.
  double jump_factor{};
  // Free space must be 4-connected to the robot: to the free pixels of the bottom row.
  bool connect_to_bottom{};
  // Obstacle components smaller than this fraction of the image area (noise specks) become
  // free. 0 = off.
  double min_obstacle_fraction{};
};

// Refines `free_mask` (CV_8UC1, 255 = free, as produced by `classifier` on the same frame)
// in place. Buffers are kept between calls. Thread-safety: one thread at a time per object.
class FreeSpaceRefinement {
 public:
  explicit FreeSpaceRefinement(const RefinementSettings& settings);
  void refine(const FreeSpaceClassifier& classifier, cv::Mat& free_mask);
  const RefinementSettings& settings() const { return settings_; }

 private:
  void mark_discontinuities(const FreeSpaceClassifier& classifier, cv::Mat& free_mask);
  void keep_connected_to_bottom(cv::Mat& free_mask);
  void remove_obstacle_specks(cv::Mat& free_mask);

  RefinementSettings settings_;
  cv::Mat gradient_x_, obstacle_, labels_;
  std::vector<float> band_values_;
  std::vector<int> areas_;            // pixels per obstacle component label
  std::vector<unsigned char> small_;  // 1 for the labels of specks
};

}  // namespace saferpath::tsm
