#include "tsm_score_field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace saferpath::tsm {

TsmScoreField::TsmScoreField(cv::Mat score, const CameraModel& camera, const ViewPolicy& policy,
                             std::string description)
    : score_(std::move(score)), camera_(camera), policy_(policy), description_(std::move(description)) {
  if (score_.type() != CV_32FC1 || score_.empty())
    throw std::invalid_argument("tsm score field: the score image must be a non-empty CV_32FC1");
  if (score_.cols != camera_.width() || score_.rows != camera_.height())
    throw std::invalid_argument("tsm score field: camera size differs from the score image size");
  data_ = score_.ptr<float>(0);
  width_ = score_.cols;
  height_ = score_.rows;
  stride_ = score_.step1();
}

double TsmScoreField::evaluate(Point2 point, Point2* gradient) const {
  if (gradient) *gradient = {0.0, 0.0};
  if (!is_finite(point)) return 1.0;
  const GroundProjection p = camera_.project_ground_with_jacobian(point);
  if (!p.in_front) return policy_.out_of_view_value;
  const double u = p.pixel.u, v = p.pixel.v;
  const bool inside = p.in_image && p.in_field_of_view;
  const bool below = !inside && policy_.below_view_reads_bottom_row && v >= height_ - 0.5 && u >= -0.5 &&
                     u < width_ - 0.5;
  if (!inside && !below) return policy_.out_of_view_value;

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
  const double value = top + b * (bottom - top);
  if (gradient) {
    const double ds_du = uc == u ? (1.0 - b) * (s10 - s00) + b * (s11 - s01) : 0.0;
    const double ds_dv = vc == v ? bottom - top : 0.0;
    *gradient = {ds_du * p.du_dx + ds_dv * p.dv_dx, ds_du * p.du_dy + ds_dv * p.dv_dy};
  }
  return value;
}

void TsmScoreField::score(const Point2* points, std::size_t count, double* scores) const {
  for (std::size_t i = 0; i < count; ++i) scores[i] = evaluate(points[i], nullptr);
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
