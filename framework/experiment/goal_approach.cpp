#include "saferpath/experiment/goal_approach.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace saferpath::experiment {
namespace {

// Distance from p to the segment a-b (a point when a == b).
double distance_to_segment(const Point2& p, const Point2& a, const Point2& b) {
  const Point2 ab = b - a, ap = p - a;
  const double length2 = ab.x * ab.x + ab.y * ab.y;
  const double t = length2 > 0.0 ? std::clamp((ap.x * ab.x + ap.y * ab.y) / length2, 0.0, 1.0) : 0.0;
  return norm(ap - t * ab);
}

}  // namespace

double closest_approach(const std::vector<Point2>& path, const Point2& goal) {
  if (path.empty()) return std::numeric_limits<double>::infinity();
  double closest = norm(path.front() - goal);
  for (std::size_t i = 1; i < path.size(); ++i) closest = std::min(closest, distance_to_segment(goal, path[i - 1], path[i]));
  return closest;
}

}  // namespace saferpath::experiment
