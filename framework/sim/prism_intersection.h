#pragma once
// Internal: the first intersection of a 3-D ray with an obstacle extruded from z = 0 to its
// height.

#include <algorithm>
#include <cmath>

#include "saferpath/sim/obstacle.h"
#include "saferpath/sim/ray.h"

namespace saferpath::sim::detail {

// An obstacle's solid with its orientation's cosine and sine precomputed for fast ray tests.
struct Prism {
  Point2 centre;
  double cos_yaw = 1.0, sin_yaw = 0.0;
  double half_x = 0.0, half_y = 0.0;  // box
  double radius = 0.0;                // cylinder
  double height = 0.0;
  bool cylinder = false;

  static Prism of(const Obstacle& o);

  // 2-D signed distance from `p` to the outline (> 0 outside): Obstacle::signed_distance
  // without its trigonometry per call.
  double outline_distance(Point2 p) const {
    const double dx = p.x - centre.x, dy = p.y - centre.y;
    if (cylinder) return length(dx, dy) - radius;
    const double lx = std::abs(cos_yaw * dx + sin_yaw * dy) - half_x;
    const double ly = std::abs(-sin_yaw * dx + cos_yaw * dy) - half_y;
    return length(std::max(lx, 0.0), std::max(ly, 0.0)) + std::min(std::max(lx, ly), 0.0);
  }

 private:
  // |(x, y)|: the plain square root where it cannot overflow (any distance in a world of
  // metres), std::hypot's careful one beyond.
  static double length(double x, double y) {
    constexpr double kSafe = 1e150;
    if (std::abs(x) < kSafe && std::abs(y) < kSafe) return std::sqrt(x * x + y * y);
    return std::hypot(x, y);
  }
};

// Intersects origin + t * direction (t >= 0) with the solid `prism`. On a hit
// writes the entry parameter `t` (0 when the origin is inside) and the outward unit normal
// at the entry, and returns true.
bool intersect_prism(const Prism& prism, const Vec3& origin, const Vec3& direction, double& t, Vec3& normal);

}  // namespace saferpath::sim::detail
