#include "octomap_score_field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "lane_dispatch.h"

namespace saferpath::octomap_memory {
namespace {

// std::lround(c) for c > -0.5 (the callers' range), without the library call: the integer part
// and the fraction are exact in double, so the comparison decides as lround does (halves up).
int nearest_index(double c) {
  const int whole = static_cast<int>(c);  // toward zero: 0 for c in (-0.5, 0)
  return whole + (c - whole >= 0.5 ? 1 : 0);
}

}  // namespace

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
  known_.assign(static_cast<std::size_t>(grid_.known.rows) * grid_.score.step1() + 1, 0.0f);
  for (int r = 0; r < grid_.known.rows; ++r) {
    const unsigned char* row = grid_.known.ptr<unsigned char>(r);
    float* out = known_.data() + static_cast<std::size_t>(r) * grid_.score.step1();
    for (int c = 0; c < grid_.known.cols; ++c) out[c] = row[c] != 0 ? 1.0f : 0.0f;
  }
  FusedLookUp& L = look_up_;
  L.score = grid_.score.ptr<float>(0);
  L.known = known_.data();
  L.stride = grid_.score.step1();
  L.cols = grid_.score.cols;
  L.rows = grid_.score.rows;
  L.capture_x = capture_.x;
  L.capture_y = capture_.y;
  L.cos = cos_;
  L.sin = sin_;
  L.origin_x = grid_.origin.x;
  L.origin_y = grid_.origin.y;
  L.resolution = grid_.resolution;
  L.in_view_max = in_view_ == InViewFusion::kMax;
  L.unobserved_current = unobserved_.kind == UnobservedPolicy::Kind::kCurrent;
  L.unobserved_value = unobserved_.value;
}

bool OctomapScoreField::memory_score(Point2 p, double& score, Point2* gradient) const {
  // Odometry coordinates, then continuous cell coordinates (cell centres at integers).
  const double qx = capture_.x + cos_ * p.x - sin_ * p.y, qy = capture_.y + sin_ * p.x + cos_ * p.y;
  const double u = (qx - grid_.origin.x) / grid_.resolution, v = (qy - grid_.origin.y) / grid_.resolution;
  const int cols = grid_.score.cols, rows = grid_.score.rows;
  if (!(u > -0.5 && u < cols - 0.5 && v > -0.5 && v < rows - 0.5)) return false;  // also NaN
  if (grid_.known.ptr<unsigned char>(nearest_index(v))[nearest_index(u)] == 0) return false;
  // Bilinear over the cell centres, constant over the outer half cell (zero derivative there).
  const double uc = std::clamp(u, 0.0, cols - 1.0), vc = std::clamp(v, 0.0, rows - 1.0);
  const int i0 = std::min(static_cast<int>(uc), std::max(cols - 2, 0)),
            j0 = std::min(static_cast<int>(vc), std::max(rows - 2, 0));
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
    *gradient = {cos_ * gx + sin_ * gy, -sin_ * gx + cos_ * gy};                // R^T g: robot frame
  }
  return true;
}

double OctomapScoreField::fuse(Point2 p, double current, bool in_view, Point2 current_gradient,
                               Point2* gradient) const {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
    if (gradient) *gradient = {0.0, 0.0};
    return 1.0;
  }
  double remembered = 0.0;
  Point2 remembered_gradient{0.0, 0.0};
  const bool known = memory_score(p, remembered, gradient ? &remembered_gradient : nullptr);
  if (in_view) {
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

// The current field's batch look-ups (score and visibility), then the fusion per point, in
// blocks so that the visibility flags stay on the stack.
constexpr std::size_t kBlock = 256;

void OctomapScoreField::score(const Point2* points, std::size_t count, double* scores) const {
  static_assert(sizeof(Point2) == 2 * sizeof(double), "Point2 is read as interleaved doubles");
  current_->score(points, count, scores);  // the batch look-up of the current field, in place
  unsigned char flags[kBlock];
  double in_view[kBlock];
  for (std::size_t i = 0; i < count; i += kBlock) {
    const std::size_t n = std::min(kBlock, count - i);
    current_->observed(points + i, n, flags);
    for (std::size_t j = 0; j < n; ++j) in_view[j] = flags[j] != 0 ? 1.0 : 0.0;
    const double* xy = &points[i].x;
    double* out = scores + i;  // fused in place: each lane reads its current score before writing
    simd::run_widest_first(
        n,
        [&](std::size_t first, std::size_t k) {
          return fuse_avx512(look_up_, xy + 2 * first, k, out + first, in_view + first, out + first);
        },
        [&](std::size_t first, std::size_t k) {
          return fuse_avx2(look_up_, xy + 2 * first, k, out + first, in_view + first, out + first);
        },
        [&](std::size_t first, std::size_t k) {
          fuse_portable(look_up_, xy + 2 * first, k, out + first, in_view + first, out + first);
          return k;
        });
  }
}

void OctomapScoreField::score_with_gradient(const Point2* points, std::size_t count, double* scores,
                                            Point2* gradients) const {
  current_->score_with_gradient(points, count, scores, gradients);
  unsigned char in_view[kBlock];
  for (std::size_t i = 0; i < count; i += kBlock) {
    const std::size_t n = std::min(kBlock, count - i);
    current_->observed(points + i, n, in_view);
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t k = i + j;
      scores[k] = fuse(points[k], scores[k], in_view[j] != 0, gradients[k], &gradients[k]);
    }
  }
}

bool OctomapScoreField::is_observed(Point2 p) const {
  double unused = 0.0;
  return current_->is_observed(p) || memory_score(p, unused, nullptr);
}

void OctomapScoreField::observed(const Point2* points, std::size_t count, unsigned char* flags) const {
  current_->observed(points, count, flags);
  double unused = 0.0;
  for (std::size_t i = 0; i < count; ++i)
    if (flags[i] == 0) flags[i] = memory_score(points[i], unused, nullptr) ? 1 : 0;
}

}  // namespace saferpath::octomap_memory
