#include "tsm_score_field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "lane_dispatch.h"

namespace saferpath::tsm {

TsmScoreField::TsmScoreField(cv::Mat score, const CameraModel& camera, const ViewPolicy& policy,
                             std::string description)
    : score_(std::move(score)),
      camera_(camera),
      policy_(policy),
      description_(std::move(description)),
      projector_(camera_) {
  if (score_.type() != CV_32FC1 || score_.empty())
    throw std::invalid_argument("tsm score field: the score image must be a non-empty CV_32FC1");
  if (score_.cols != camera_.width() || score_.rows != camera_.height())
    throw std::invalid_argument("tsm score field: camera size differs from the score image size");
  ScoreLookUp& L = look_up_;
  L.data = score_.ptr<float>(0);
  L.stride = score_.step1();
  L.width = score_.cols;
  L.height = score_.rows;
  L.below_reads = policy_.below_view_reads_bottom_row;
  L.out_value = policy_.out_of_view_value;
  L.below_value = policy_.below_value();
  // The nearest floor the camera sees (the far end of the bottom row's curve on the floor, so
  // that every moved point lands inside the image).
  const double near_floor = camera_.nearest_visible_floor();
  L.near_x = near_floor + 1e-6;
  L.near_reads = policy_.below_view_reads_bottom_row && near_floor > 0.0;
  L.behind = -policy_.near_floor_behind;
  L.projection = projector_.coefficients();
}

Point2 TsmScoreField::near_floor_query(Point2 p) const {
  // Between the robot (from the back of its footprint) and the nearest visible floor: the floor
  // at the same lateral offset, at that nearest distance (the official code reads along the
  // camera ray instead, which lands far to the side for points beside the robot). The same rule,
  // from the same values, as the batch look-up's.
  const ScoreLookUp& L = look_up_;
  if (L.near_reads && p.x >= L.behind && p.x < L.near_x) return {L.near_x, p.y};
  return p;
}

bool TsmScoreField::readable(const Pixel& p, bool in_field_of_view) const {
  if (in_field_of_view && p.u >= -0.5 && p.u < look_up_.width - 0.5 && p.v >= -0.5 && p.v < look_up_.height - 0.5)
    return true;
  // The floor between the robot and the bottom row, also beside it: the clamped bottom row
  // (which the TSM forces traversable), as the official code's clamping reads it.
  return policy_.below_view_reads_bottom_row && p.v >= look_up_.height - 0.5;
}

double TsmScoreField::interpolate(double u, double v, double* ds_du, double* ds_dv) const {
  // Bilinear interpolation between pixel centres, constant beyond the outermost centres.
  const int width = look_up_.width, height = look_up_.height;
  const double uc = std::clamp(u, 0.0, width - 1.0), vc = std::clamp(v, 0.0, height - 1.0);
  const int u0 = std::min(static_cast<int>(uc), std::max(width - 2, 0));
  const int v0 = std::min(static_cast<int>(vc), std::max(height - 2, 0));
  const int u1 = std::min(u0 + 1, width - 1), v1 = std::min(v0 + 1, height - 1);
  const double a = uc - u0, b = vc - v0;
  const float* row0 = look_up_.data + static_cast<std::size_t>(v0) * look_up_.stride;
  const float* row1 = look_up_.data + static_cast<std::size_t>(v1) * look_up_.stride;
  const double s00 = row0[u0], s10 = row0[u1], s01 = row1[u0], s11 = row1[u1];
  const double top = s00 + a * (s10 - s00), bottom = s01 + a * (s11 - s01);
  if (ds_du) *ds_du = uc == u ? (1.0 - b) * (s10 - s00) + b * (s11 - s01) : 0.0;
  if (ds_dv) *ds_dv = vc == v ? bottom - top : 0.0;
  return top + b * (bottom - top);
}

double TsmScoreField::evaluate(Point2 query, Point2* gradient) const {
  if (gradient) *gradient = {0.0, 0.0};
  if (!is_finite(query)) return 1.0;
  const Point2 point = near_floor_query(query);
  const bool moved = point.x != query.x;
  const GroundProjection p = camera_.project_ground_with_jacobian(point);
  if (!p.in_front) return policy_.out_of_view_value;
  if (!readable(p.pixel, p.in_field_of_view))
    return p.pixel.v >= look_up_.height - 0.5 ? policy_.below_value() : policy_.out_of_view_value;
  double ds_du = 0.0, ds_dv = 0.0;
  const double value = interpolate(p.pixel.u, p.pixel.v, gradient ? &ds_du : nullptr, gradient ? &ds_dv : nullptr);
  if (gradient)  // a moved point's score does not change with its x
    *gradient = {moved ? 0.0 : ds_du * p.du_dx + ds_dv * p.dv_dx, ds_du * p.du_dy + ds_dv * p.dv_dy};
  return value;
}

void TsmScoreField::score(const Point2* points, std::size_t count, double* scores) const {
  // The hot path of every refiner, without branches: bit for bit the same whichever instruction
  // set scores a point. evaluate() (score_with_gradient()) agrees with it to rounding only: it
  // projects with X / Z (CameraModel::project_ground_with_jacobian) where this path multiplies
  // by 1 / Z (GroundProjector), a difference of a few ulp in the pixel (tests allow 1e-8 in the
  // score).
  static_assert(sizeof(Point2) == 2 * sizeof(double), "Point2 is read as interleaved doubles");
  const double* xy = &points->x;
  simd::run_widest_first(
      count, [&](std::size_t first, std::size_t n) { return score_avx512(look_up_, xy + 2 * first, n, scores + first); },
      [&](std::size_t first, std::size_t n) { return score_avx2(look_up_, xy + 2 * first, n, scores + first); },
      [&](std::size_t first, std::size_t n) {
        score_portable(look_up_, xy + 2 * first, n, scores + first);
        return n;
      });
}

void TsmScoreField::score_with_gradient(const Point2* points, std::size_t count, double* scores,
                                        Point2* gradients) const {
  for (std::size_t i = 0; i < count; ++i) scores[i] = evaluate(points[i], &gradients[i]);
}

bool TsmScoreField::is_observed(Point2 point) const {
  Pixel p;
  if (projector_.project(point, p) != GroundProjector::Result::kInFieldOfView) return false;       // also NaN
  return p.u >= -0.5 && p.u < look_up_.width - 0.5 && p.v >= -0.5 && p.v < look_up_.height - 0.5;  // NaN: false
}

void TsmScoreField::observed(const Point2* points, std::size_t count, unsigned char* flags) const {
  constexpr std::size_t kBlock = 256;
  double visible[kBlock];
  for (std::size_t i = 0; i < count; i += kBlock) {
    const std::size_t n = std::min(kBlock, count - i);
    const double* xy = &points[i].x;
    simd::run_widest_first(
        n, [&](std::size_t first, std::size_t k) { return observed_avx512(look_up_, xy + 2 * first, k, visible + first); },
        [&](std::size_t first, std::size_t k) { return observed_avx2(look_up_, xy + 2 * first, k, visible + first); },
        [&](std::size_t first, std::size_t k) {
          observed_portable(look_up_, xy + 2 * first, k, visible + first);
          return k;
        });
    for (std::size_t j = 0; j < n; ++j) flags[i + j] = visible[j] != 0.0 ? 1 : 0;
  }
}

}  // namespace saferpath::tsm
