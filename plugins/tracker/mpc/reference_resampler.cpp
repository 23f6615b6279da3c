#include "reference_resampler.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace saferpath::mpc {
namespace {

Pose2 interpolate(const Pose2& a, const Pose2& b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), wrap_angle(a.theta + t * wrap_angle(b.theta - a.theta))};
}

}  // namespace

ResampledReference resample_from_nearest(const std::vector<Pose2>& path, Point2 origin, double spacing, int count) {
  ResampledReference out;
  out.poses.reserve(static_cast<std::size_t>(std::max(count, 0)));
  if (path.empty() || count < 1) return out;
  const std::size_t segments = path.size() - 1;

  // Cumulative arc length at every vertex.
  std::vector<double> arc(path.size(), 0.0);
  for (std::size_t i = 0; i < segments; ++i) {
    arc[i + 1] = arc[i] + std::hypot(path[i + 1].x - path[i].x, path[i + 1].y - path[i].y);
  }

  // Nearest point on the polyline (a single pose is its own nearest point).
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < std::max<std::size_t>(segments, 1); ++i) {
    const Pose2& a = path[i];
    const Pose2& b = segments == 0 ? path[i] : path[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    const double t = len2 > 0.0 ? std::clamp(((origin.x - a.x) * dx + (origin.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    const double d = std::hypot(a.x + t * dx - origin.x, a.y + t * dy - origin.y);
    if (d < best) {
      best = d;
      out.start_arc = arc[i] + t * (arc.size() > i + 1 ? arc[i + 1] - arc[i] : 0.0);
    }
  }

  // Walk forward at equal arc-length steps.
  std::size_t seg = 0;
  for (int k = 0; k < count; ++k) {
    const double s = out.start_arc + k * spacing;
    if (segments == 0 || s >= arc.back()) {
      out.poses.push_back(path.back());
      if (k > 0 && s > arc.back() + 1e-12) ++out.padded;
      continue;
    }
    while (seg + 1 < segments && arc[seg + 1] <= s) ++seg;
    const double len = arc[seg + 1] - arc[seg];
    const double t = len > 0.0 ? (s - arc[seg]) / len : 0.0;
    out.poses.push_back(interpolate(path[seg], path[seg + 1], std::clamp(t, 0.0, 1.0)));
  }
  return out;
}

}  // namespace saferpath::mpc
