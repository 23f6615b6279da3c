#include "saferpath/geometry.h"

#include <algorithm>
#include <cmath>

namespace saferpath {

double wrap_angle(double angle) {
  if (!std::isfinite(angle)) return angle;
  double wrapped = std::fmod(angle + M_PI, 2.0 * M_PI);
  if (wrapped < 0.0) wrapped += 2.0 * M_PI;
  wrapped -= M_PI;
  // fmod can land exactly on +pi after the shift because of rounding.
  return wrapped >= M_PI ? wrapped - 2.0 * M_PI : wrapped;
}

Pose2 Pose2::compose(const Pose2& child) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {x + c * child.x - s * child.y, y + s * child.x + c * child.y,
          wrap_angle(theta + child.theta)};
}

Pose2 Pose2::inverse() const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {-c * x - s * y, s * x - c * y, wrap_angle(-theta)};
}

Point2 Pose2::transform(Point2 p) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {x + c * p.x - s * p.y, y + s * p.x + c * p.y};
}

Point2 Pose2::inverse_transform(Point2 p) const {
  const double c = std::cos(theta), s = std::sin(theta);
  const double dx = p.x - x, dy = p.y - y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

Bounds2 Bounds2::united(const Bounds2& other) const {
  if (empty()) return other;
  if (other.empty()) return *this;
  return {{std::min(min.x, other.min.x), std::min(min.y, other.min.y)},
          {std::max(max.x, other.max.x), std::max(max.y, other.max.y)}};
}

}  // namespace saferpath
