#include "tsm_score_field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace saferpath::tsm {

TsmScoreField::TsmScoreField(cv::Mat score, const CameraModel& camera, const ViewPolicy& policy,
                             std::string description)
    : score_(std::move(score)),
      camera_(camera),
      projector_(camera),
      policy_(policy),
      description_(std::move(description)) {
  if (score_.type() != CV_32FC1 || score_.empty())
    throw std::invalid_argument("tsm score field: the score image must be a non-empty CV_32FC1");
  if (score_.cols != camera_.width() || score_.rows != camera_.height())
    throw std::invalid_argument("tsm score field: camera size differs from the score image size");
  data_ = score_.ptr<float>(0);
  width_ = score_.cols;
  height_ = score_.rows;
  stride_ = score_.step1();
}

bool TsmScoreField::readable(const Pixel& p, bool in_field_of_view) const {
  if (in_field_of_view && p.u >= -0.5 && p.u < width_ - 0.5 && p.v >= -0.5 && p.v < height_ - 0.5) return true;
  // The floor between the robot and the bottom row, also beside it: the clamped bottom row
  // (which the TSM forces traversable), as the official code's clamping reads it.
  return policy_.below_view_reads_bottom_row && p.v >= height_ - 0.5;
}

double TsmScoreField::interpolate(double u, double v, double* ds_du, double* ds_dv) const {
  // Bilinear interpolation between pixel centres, constant beyond the outermost centres.
  const double uc = std::clamp(u, 0.0, width_ - 1.0), vc = std::clamp(v, 0.0, height_ - 1.0);
  const int u0 = std::min(static_cast<int>(uc), std::max(width_ - 2, 0));
  const int v0 = std::min(static_cast<int>(vc), std::max(height_ - 2, 0));
  const int u1 = std::min(u0 + 1, width_ - 1), v1 = std::min(v0 + 1, height_ - 1);
  const double a = uc - u0, b = vc - v0;
  const float* row0 = data_ + static_cast<std::size_t>(v0) * stride_;
  const float* row1 = data_ + static_cast<std::size_t>(v1) * stride_;
  const double s00 = row0[u0], s10 = row0[u1], s01 = row1[u0], s11 = row1[u1];
  const double top = s00 + a * (s10 - s00), bottom = s01 + a * (s11 - s01);
  if (ds_du) *ds_du = uc == u ? (1.0 - b) * (s10 - s00) + b * (s11 - s01) : 0.0;
  if (ds_dv) *ds_dv = vc == v ? bottom - top : 0.0;
  return top + b * (bottom - top);
}

double TsmScoreField::evaluate(Point2 point, Point2* gradient) const {
  if (gradient) *gradient = {0.0, 0.0};
  if (!is_finite(point)) return 1.0;
  const GroundProjection p = camera_.project_ground_with_jacobian(point);
  if (!p.in_front || !readable(p.pixel, p.in_field_of_view)) return policy_.out_of_view_value;
  double ds_du = 0.0, ds_dv = 0.0;
  const double value = interpolate(p.pixel.u, p.pixel.v, gradient ? &ds_du : nullptr, gradient ? &ds_dv : nullptr);
  if (gradient) *gradient = {ds_du * p.du_dx + ds_dv * p.dv_dx, ds_du * p.du_dy + ds_dv * p.dv_dy};
  return value;
}

void TsmScoreField::score(const Point2* points, std::size_t count, double* scores) const {
  // The hot path of every refiner, in blocks and without branches: project the block, then
  // interpolate it. Same values as evaluate(point, nullptr).
  constexpr std::size_t kBlock = 64;
  double u[kBlock], v[kBlock];
  unsigned char result[kBlock];
  const double w = width_, h = height_;
  const double u_max = w - 1.0, v_max = h - 1.0;
  const int u_last = std::max(width_ - 2, 0), v_last = std::max(height_ - 2, 0);
  const int u_step = width_ > 1 ? 1 : 0;
  const std::size_t v_step = height_ > 1 ? stride_ : 0;
  const bool below_reads = policy_.below_view_reads_bottom_row;
  const double out_value = policy_.out_of_view_value;
  for (std::size_t start = 0; start < count; start += kBlock) {
    const std::size_t n = std::min(kBlock, count - start);
    const Point2* p = points + start;
    projector_.project_batch(p, n, u, v, result);
    for (std::size_t i = 0; i < n; ++i) {
      const bool finite = std::isfinite(p[i].x) && std::isfinite(p[i].y);
      const double pu = u[i], pv = v[i];
      const bool columns = pu >= -0.5 && pu < w - 0.5;
      const bool inside = result[i] == 2 && columns && pv >= -0.5 && pv < h - 0.5;
      const bool below = below_reads && result[i] != 0 && pv >= h - 0.5;
      // NaN-safe clamps (a non-finite point gives NaN pixels; its score is decided below).
      const double uc = pu >= 0.0 ? (pu <= u_max ? pu : u_max) : 0.0;
      const double vc = pv >= 0.0 ? (pv <= v_max ? pv : v_max) : 0.0;
      const int u0 = std::min(static_cast<int>(uc), u_last), v0 = std::min(static_cast<int>(vc), v_last);
      const double a = uc - u0, b = vc - v0;
      const float* r0 = data_ + static_cast<std::size_t>(v0) * stride_ + u0;
      const float* r1 = r0 + v_step;
      const double top = r0[0] + a * (r0[u_step] - r0[0]);
      const double bottom = r1[0] + a * (r1[u_step] - r1[0]);
      const double value = top + b * (bottom - top);
      scores[start + i] = !finite ? 1.0 : (inside || below) ? value : out_value;
    }
  }
}

void TsmScoreField::score_with_gradient(const Point2* points, std::size_t count, double* scores,
                                        Point2* gradients) const {
  for (std::size_t i = 0; i < count; ++i) scores[i] = evaluate(points[i], &gradients[i]);
}

bool TsmScoreField::is_observed(Point2 point) const {
  if (!is_finite(point)) return false;
  const GroundProjection p = camera_.project_ground_with_jacobian(point);
  return p.in_front && p.in_field_of_view && p.in_image;
}

}  // namespace saferpath::tsm
