#include "octomap_score_field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace saferpath::octomap_memory {

OctomapScoreField::OctomapScoreField(std::shared_ptr<const ScoreField> current, Pose2 capture, MetricGrid grid,
                                     UnobservedPolicy unobserved, std::string description, InViewFusion in_view)
    : current_(std::move(current)),
      capture_(capture),
      cos_(std::cos(capture.theta)),
      sin_(std::sin(capture.theta)),
      grid_(std::move(grid)),
      unobserved_(unobserved),
      description_(std::move(description)),
      in_view_(in_view) {
  if (current_ == nullptr) throw std::invalid_argument("octomap field: no current field");
  if (grid_.score.type() != CV_32FC1 || grid_.known.type() != CV_8UC1 || grid_.score.size() != grid_.known.size() ||
      grid_.score.empty() || !(grid_.resolution > 0))
    throw std::invalid_argument("octomap field: malformed memory grid");
}

bool OctomapScoreField::memory_score(Point2 p, double& score, Point2* gradient) const {
  // Odometry coordinates, then continuous cell coordinates (cell centres at integers).
  const double qx = capture_.x + cos_ * p.x - sin_ * p.y, qy = capture_.y + sin_ * p.x + cos_ * p.y;
  const double u = (qx - grid_.origin.x) / grid_.resolution, v = (qy - grid_.origin.y) / grid_.resolution;
  const int cols = grid_.score.cols, rows = grid_.score.rows;
  if (!(u > -0.5 && u < cols - 0.5 && v > -0.5 && v < rows - 0.5)) return false;  // also NaN
  if (grid_.known.at<unsigned char>(static_cast<int>(std::lround(v)), static_cast<int>(std::lround(u))) == 0)
    return false;
  // Bilinear over the cell centres, constant over the outer half cell (zero derivative there).
  const double uc = std::clamp(u, 0.0, cols - 1.0), vc = std::clamp(v, 0.0, rows - 1.0);
  const int i0 = std::min(static_cast<int>(uc), std::max(cols - 2, 0)), j0 = std::min(static_cast<int>(vc), std::max(rows - 2, 0));
  const int i1 = std::min(i0 + 1, cols - 1), j1 = std::min(j0 + 1, rows - 1);
  const double fu = uc - i0, fv = vc - j0;
  const float* r0 = grid_.score.ptr<float>(j0);
  const float* r1 = grid_.score.ptr<float>(j1);
  const double s00 = r0[i0], s10 = r0[i1], s01 = r1[i0], s11 = r1[i1];
  score = (1 - fv) * ((1 - fu) * s00 + fu * s10) + fv * ((1 - fu) * s01 + fu * s11);
  if (gradient != nullptr) {
    const bool clamped_u = u != uc || cols < 2, clamped_v = v != vc || rows < 2;
    const double ds_du = clamped_u ? 0.0 : (1 - fv) * (s10 - s00) + fv * (s11 - s01);
    const double ds_dv = clamped_v ? 0.0 : (1 - fu) * (s01 - s00) + fu * (s11 - s10);
    const double gx = ds_du / grid_.resolution, gy = ds_dv / grid_.resolution;  // odometry frame
    *gradient = {cos_ * gx + sin_ * gy, -sin_ * gx + cos_ * gy};             // R^T g: robot frame
  }
  return true;
}

double OctomapScoreField::fuse(Point2 p, double current, Point2 current_gradient, Point2* gradient) const {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
    if (gradient) *gradient = {0.0, 0.0};
    return 1.0;
  }
  double remembered = 0.0;
  Point2 remembered_gradient{0.0, 0.0};
  const bool known = memory_score(p, remembered, gradient ? &remembered_gradient : nullptr);
  if (current_->is_observed(p)) {
    if (known && in_view_ == InViewFusion::kMax && remembered > current) {
      if (gradient) *gradient = remembered_gradient;
      return remembered;
    }
    if (gradient) *gradient = current_gradient;
    return current;
  }
  if (known) {
    if (gradient) *gradient = remembered_gradient;
    return remembered;
  }
  if (unobserved_.kind == UnobservedPolicy::Kind::kCurrent) {
    if (gradient) *gradient = current_gradient;
    return current;
  }
  if (gradient) *gradient = {0.0, 0.0};
  return unobserved_.value;
}

void OctomapScoreField::score(const Point2* points, std::size_t count, double* scores) const {
  current_->score(points, count, scores);  // the batch look-up of the current field, in place
  for (std::size_t i = 0; i < count; ++i) scores[i] = fuse(points[i], scores[i], {}, nullptr);
}

void OctomapScoreField::score_with_gradient(const Point2* points, std::size_t count, double* scores,
                                            Point2* gradients) const {
  current_->score_with_gradient(points, count, scores, gradients);
  for (std::size_t i = 0; i < count; ++i) scores[i] = fuse(points[i], scores[i], gradients[i], &gradients[i]);
}

bool OctomapScoreField::is_observed(Point2 p) const {
  double unused = 0.0;
  return current_->is_observed(p) || memory_score(p, unused, nullptr);
}

}  // namespace saferpath::octomap_memory
