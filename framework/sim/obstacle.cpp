#include "saferpath/sim/obstacle.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace saferpath::sim {
namespace {

// Signed distance from `p` to an oriented rectangle (centre, yaw, half sizes): exact.
double rectangle_sdf(Point2 p, Point2 centre, double yaw, double hx, double hy) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double dx = p.x - centre.x, dy = p.y - centre.y;
  const double lx = std::abs(c * dx + s * dy) - hx;
  const double ly = std::abs(-s * dx + c * dy) - hy;
  const double outside = std::hypot(std::max(lx, 0.0), std::max(ly, 0.0));
  return outside + std::min(std::max(lx, ly), 0.0);
}

// A box with its axes precomputed: the distance between two boxes needs them many times.
struct OrientedBox {
  Point2 centre;
  Point2 ax, ay;  // unit axes
  double hx, hy;

  explicit OrientedBox(const Obstacle& b)
      : centre(b.centre),
        ax{std::cos(b.yaw), std::sin(b.yaw)},
        ay{-std::sin(b.yaw), std::cos(b.yaw)},
        hx(b.half_x),
        hy(b.half_y) {}

  // Half the projection of the box onto the unit axis n.
  double extent(Point2 n) const {
    return hx * std::abs(ax.x * n.x + ax.y * n.y) + hy * std::abs(ay.x * n.x + ay.y * n.y);
  }

  // Exact signed distance from p to the outline.
  double sdf(Point2 p) const {
    const Point2 d = p - centre;
    const double lx = std::abs(ax.x * d.x + ax.y * d.y) - hx, ly = std::abs(ay.x * d.x + ay.y * d.y) - hy;
    return std::hypot(std::max(lx, 0.0), std::max(ly, 0.0)) + std::min(std::max(lx, ly), 0.0);
  }

  std::array<Point2, 4> corners() const {
    const Point2 x = hx * ax, y = hy * ay;
    return {centre + x + y, centre - x + y, centre - x - y, centre + x - y};
  }
};

double box_box_distance(const Obstacle& first, const Obstacle& second) {
  const OrientedBox a(first), b(second);
  const Point2 d = b.centre - a.centre;
  double best = -std::numeric_limits<double>::infinity();
  for (const Point2& n : {a.ax, a.ay, b.ax, b.ay})
    best = std::max(best, std::abs(d.x * n.x + d.y * n.y) - a.extent(n) - b.extent(n));
  if (best <= 0.0) return best;  // overlapping: minus the penetration depth (separating axes)
  // Apart: the gap between convex polygons is attained at a vertex of one of them.
  double gap = std::numeric_limits<double>::infinity();
  for (const Point2& p : a.corners()) gap = std::min(gap, b.sdf(p));
  for (const Point2& p : b.corners()) gap = std::min(gap, a.sdf(p));
  return gap;
}

}  // namespace

const char* to_string(Layer layer) { return layer == Layer::kPrior ? "prior" : "unseen"; }


Obstacle Obstacle::box(Point2 centre, double size_x, double size_y, double yaw, double height, Colour colour,
                       Layer layer) {
  Obstacle o;
  o.shape = Shape::kBox;
  o.centre = centre;
  o.yaw = yaw;
  o.half_x = 0.5 * size_x;
  o.half_y = 0.5 * size_y;
  o.height = height;
  o.colour = colour;
  o.layer = layer;
  return o;
}

Obstacle Obstacle::cylinder(Point2 centre, double radius, double height, Colour colour, Layer layer) {
  Obstacle o;
  o.shape = Shape::kCylinder;
  o.centre = centre;
  o.radius = radius;
  o.height = height;
  o.colour = colour;
  o.layer = layer;
  return o;
}

double Obstacle::signed_distance(Point2 p) const {
  if (shape == Shape::kCylinder) return norm(p - centre) - radius;
  return rectangle_sdf(p, centre, yaw, half_x, half_y);
}

Bounds2 Obstacle::bounds() const {
  if (shape == Shape::kCylinder)
    return {{centre.x - radius, centre.y - radius}, {centre.x + radius, centre.y + radius}};
  const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
  const double ex = c * half_x + s * half_y, ey = s * half_x + c * half_y;
  return {{centre.x - ex, centre.y - ey}, {centre.x + ex, centre.y + ey}};
}

double outline_distance(const Obstacle& a, const Obstacle& b) {
  using Shape = Obstacle::Shape;
  if (a.shape == Shape::kCylinder && b.shape == Shape::kCylinder)
    return norm(a.centre - b.centre) - a.radius - b.radius;
  if (a.shape == Shape::kCylinder) return b.signed_distance(a.centre) - a.radius;
  if (b.shape == Shape::kCylinder) return a.signed_distance(b.centre) - b.radius;
  return box_box_distance(a, b);
}

}  // namespace saferpath::sim
