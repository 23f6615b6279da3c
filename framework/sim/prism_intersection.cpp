#include "prism_intersection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace saferpath::sim::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTiny = 1e-15;

// The 2-D interval [t0, t1] of the ray inside the outline and the outline normal at t0.
bool outline_interval(const Prism& o, const Vec3& p, const Vec3& d, double& t0, double& t1, Point2& n) {
  const double rx = p.x - o.centre.x, ry = p.y - o.centre.y;
  if (o.cylinder) {
    const double a = d.x * d.x + d.y * d.y;
    const double c = rx * rx + ry * ry - o.radius * o.radius;
    if (a < kTiny) {  // vertical ray
      if (c > 0.0) return false;
      t0 = -kInf, t1 = kInf, n = {1.0, 0.0};
      return true;
    }
    const double b = rx * d.x + ry * d.y;
    const double disc = b * b - a * c;
    if (disc < 0.0) return false;
    const double sq = std::sqrt(disc);
    t0 = (-b - sq) / a;
    t1 = (-b + sq) / a;
    n = {(rx + t0 * d.x) / o.radius, (ry + t0 * d.y) / o.radius};
    return true;
  }
  const double c = o.cos_yaw, s = o.sin_yaw;
  const double lp[2] = {c * rx + s * ry, -s * rx + c * ry};
  const double ld[2] = {c * d.x + s * d.y, -s * d.x + c * d.y};
  const double half[2] = {o.half_x, o.half_y};
  t0 = -kInf, t1 = kInf;
  int axis = 0;
  double sign = 1.0;
  for (int k = 0; k < 2; ++k) {
    if (std::abs(ld[k]) < kTiny) {
      if (std::abs(lp[k]) > half[k]) return false;
      continue;
    }
    double a = (-half[k] - lp[k]) / ld[k], b = (half[k] - lp[k]) / ld[k];
    if (a > b) std::swap(a, b);
    if (a > t0) t0 = a, axis = k, sign = ld[k] > 0.0 ? -1.0 : 1.0;
    t1 = std::min(t1, b);
  }
  if (t0 > t1) return false;
  const double nl[2] = {axis == 0 ? sign : 0.0, axis == 1 ? sign : 0.0};
  n = {c * nl[0] - s * nl[1], s * nl[0] + c * nl[1]};
  return true;
}

}  // namespace

Prism Prism::of(const Obstacle& o) {
  Prism p;
  p.centre = o.centre;
  p.cos_yaw = std::cos(o.yaw);
  p.sin_yaw = std::sin(o.yaw);
  p.half_x = o.half_x;
  p.half_y = o.half_y;
  p.radius = o.radius;
  p.height = o.height;
  p.cylinder = o.shape == Obstacle::Shape::kCylinder;
  return p;
}

bool intersect_prism(const Prism& o, const Vec3& p, const Vec3& d, double& t, Vec3& normal) {
  double t0 = 0.0, t1 = 0.0;
  Point2 n2;
  if (!outline_interval(o, p, d, t0, t1, n2)) return false;
  double z0 = -kInf, z1 = kInf;
  if (std::abs(d.z) < kTiny) {
    if (p.z < 0.0 || p.z > o.height) return false;
  } else {
    z0 = -p.z / d.z;
    z1 = (o.height - p.z) / d.z;
    if (z0 > z1) std::swap(z0, z1);
  }
  const double enter = std::max(t0, z0), exit = std::min(t1, z1);
  if (enter > exit || exit < 0.0) return false;
  if (enter < 0.0) {  // the origin is inside the prism
    t = 0.0;
    const double len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    normal = {-d.x / len, -d.y / len, -d.z / len};
    return true;
  }
  t = enter;
  if (t0 >= z0) {
    normal = {n2.x, n2.y, 0.0};
  } else {
    normal = {0.0, 0.0, d.z < 0.0 ? 1.0 : -1.0};
  }
  return true;
}

}  // namespace saferpath::sim::detail
