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

  // Cumulative arc length at the vertices, extended only as far as it is read (the same sums
  // in the same order as a full pass, so the same values): the horizon usually needs a few
  // metres of a long path.
  std::vector<double> arc{0.0};
  arc.reserve(path.size());
  const auto arc_at = [&](std::size_t i) {
    while (arc.size() <= i) {
      const std::size_t j = arc.size() - 1;
      arc.push_back(arc[j] + std::hypot(path[j + 1].x - path[j].x, path[j + 1].y - path[j].y));
    }
    return arc[i];
  };
  // s >= total length, decided without summing the whole path when a vertex beyond s is known
  // (the arc length never decreases).
  const auto at_or_past_end = [&](double s) {
    for (std::size_t i = arc.size() - 1;; ++i) {
      const double a = arc_at(i);
      if (a > s) return false;
      if (i == segments) return s >= a;
    }
  };

  // Nearest point on the polyline (a single pose is its own nearest point).
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_segment = 0;
  double best_t = 0.0;
  for (std::size_t i = 0; i < std::max<std::size_t>(segments, 1); ++i) {
    const Pose2& a = path[i];
    const Pose2& b = segments == 0 ? path[i] : path[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    const double t = len2 > 0.0 ? std::clamp(((origin.x - a.x) * dx + (origin.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    const double d = std::hypot(a.x + t * dx - origin.x, a.y + t * dy - origin.y);
    if (d < best) {
      best = d;
      best_segment = i;
      best_t = t;
    }
  }
  out.start_arc =
      segments == 0 ? 0.0 : arc_at(best_segment) + best_t * (arc_at(best_segment + 1) - arc_at(best_segment));

  // Walk forward at equal arc-length steps.
  std::size_t seg = 0;
  for (int k = 0; k < count; ++k) {
    const double s = out.start_arc + k * spacing;
    if (segments == 0 || at_or_past_end(s)) {
      out.poses.push_back(path.back());
      if (k > 0 && s > arc.back() + 1e-12) ++out.padded;
      continue;
    }
    while (seg + 1 < segments && arc_at(seg + 1) <= s) ++seg;
    const double len = arc_at(seg + 1) - arc_at(seg);
    const double t = len > 0.0 ? (s - arc[seg]) / len : 0.0;
    out.poses.push_back(interpolate(path[seg], path[seg + 1], std::clamp(t, 0.0, 1.0)));
  }
  return out;
}

}  // namespace saferpath::mpc
