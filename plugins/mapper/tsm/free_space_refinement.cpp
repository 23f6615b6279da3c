#include "free_space_refinement.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <opencv2/imgproc.hpp>

namespace saferpath::tsm {
namespace {

constexpr unsigned char kFree = 255;
constexpr unsigned char kReached = 128;
constexpr std::size_t kMedianSamples = 4096;

}  // namespace

FreeSpaceRefinement::FreeSpaceRefinement(const RefinementSettings& settings) : settings_(settings) {}

void FreeSpaceRefinement::refine(const FreeSpaceClassifier& classifier, cv::Mat& free_mask) {
  if (!settings_.enabled) return;
  mark_discontinuities(classifier, free_mask);
  if (settings_.connect_to_bottom) keep_connected_to_bottom(free_mask);
  if (settings_.min_obstacle_fraction > 0.0) remove_obstacle_specks(free_mask);
}

void FreeSpaceRefinement::mark_discontinuities(const FreeSpaceClassifier& classifier, cv::Mat& free_mask) {
  const bool sides = settings_.side_edge_factor > 0.0, jumps = settings_.jump_factor > 0.0;
  if (!(sides || jumps) || classifier.gradient_scale() == 0.0) return;
  const int rows = free_mask.rows, cols = free_mask.cols;
  const int forced_from = rows - std::min(classifier.settings().bottom_rows, rows);
  const cv::Mat& gy = classifier.vertical_gradient();

  // The typical floor slope: median |g_y| over a regular subsample of the free pixels.
  float jump_limit = INFINITY;
  if (jumps) {
    const std::size_t total = static_cast<std::size_t>(rows) * cols;
    const int step = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(total) / kMedianSamples)));
    band_values_.clear();
    for (int r = 0; r < forced_from; r += step) {
      const unsigned char* m = free_mask.ptr<unsigned char>(r);
      const float* g = gy.ptr<float>(r);
      for (int c = 0; c < cols; c += step)
        if (m[c] == kFree) band_values_.push_back(std::abs(g[c]));
    }
    if (!band_values_.empty()) {
      auto mid = band_values_.begin() + static_cast<std::ptrdiff_t>(band_values_.size() / 2);
      std::nth_element(band_values_.begin(), mid, band_values_.end());
      jump_limit = static_cast<float>(settings_.jump_factor) * *mid;
    }
  }
  if (sides)
    cv::Sobel(classifier.smoothed(), gradient_x_, CV_32F, 1, 0, classifier.settings().sobel_kernel,
              classifier.gradient_scale());
  const float side_limit = static_cast<float>(settings_.side_edge_factor * classifier.threshold());
  const std::vector<float>& weights = classifier.row_weights();

  // A free pixel becomes obstacle on a jump, or (sides) on a side edge; without branches.
  for (int r = 0; r < forced_from; ++r) {
    unsigned char* m = free_mask.ptr<unsigned char>(r);
    const float* g = gy.ptr<float>(r);
    const float* gx = sides ? gradient_x_.ptr<float>(r) : g;  // not used without sides
    const float w = weights[static_cast<std::size_t>(r)];
    for (int c = 0; c < cols; ++c) {
      const float vertical = std::abs(g[c]), horizontal = std::abs(gx[c]);
      const bool jump = vertical > jump_limit;
      const bool side = sides & (horizontal > vertical) & (w * horizontal >= side_limit);
      m[c] = (m[c] == kFree) & (jump | side) ? 0 : m[c];
    }
  }
}

void FreeSpaceRefinement::keep_connected_to_bottom(cv::Mat& free_mask) {
  const int bottom = free_mask.rows - 1;
  unsigned char* last = free_mask.ptr<unsigned char>(bottom);
  for (int c = 0; c < free_mask.cols; ++c)
    if (last[c] == kFree) cv::floodFill(free_mask, cv::Point(c, bottom), kReached, nullptr, 0, 0, 4);
  // Reached pixels are free; free pixels the flood did not reach are cut off from the robot.
  for (int r = 0; r <= bottom; ++r) {
    unsigned char* m = free_mask.ptr<unsigned char>(r);
    for (int c = 0; c < free_mask.cols; ++c) m[c] = m[c] == kReached ? kFree : 0;
  }
}

void FreeSpaceRefinement::remove_obstacle_specks(cv::Mat& free_mask) {
  const double min_area = settings_.min_obstacle_fraction * free_mask.total();
  if (min_area < 1.0) return;
  cv::compare(free_mask, 0, obstacle_, cv::CMP_EQ);
  // The areas are counted here: connectedComponentsWithStats also gathers bounding boxes and
  // centroids and is ~10x slower than the labelling alone. Which pixels form a component does
  // not depend on how the components are numbered, so the result is the same.
  const int count = cv::connectedComponents(obstacle_, labels_, 8, CV_32S);
  // Counted run by run: labels come in long runs along a row.
  areas_.assign(static_cast<std::size_t>(count), 0);
  for (int r = 0; r < labels_.rows; ++r) {
    const int* label = labels_.ptr<int>(r);
    for (int c = 0; c < labels_.cols;) {
      const int first = c, current = label[c];
      while (c < labels_.cols && label[c] == current) ++c;
      areas_[static_cast<std::size_t>(current)] += c - first;
    }
  }
  // small_[label] = 1 when the label is a speck (never the background label 0).
  small_.assign(static_cast<std::size_t>(count), 0);
  bool any_small = false;
  for (int i = 1; i < count; ++i) {
    small_[static_cast<std::size_t>(i)] = areas_[static_cast<std::size_t>(i)] < min_area ? 1 : 0;
    any_small |= small_[static_cast<std::size_t>(i)] != 0;
  }
  if (!any_small) return;
  for (int r = 0; r < free_mask.rows; ++r) {
    unsigned char* m = free_mask.ptr<unsigned char>(r);
    const int* label = labels_.ptr<int>(r);
    for (int c = 0; c < free_mask.cols;) {
      const int first = c, current = label[c];
      while (c < free_mask.cols && label[c] == current) ++c;
      if (small_[static_cast<std::size_t>(current)]) std::fill(m + first, m + c, kFree);
    }
  }
}

}  // namespace saferpath::tsm
