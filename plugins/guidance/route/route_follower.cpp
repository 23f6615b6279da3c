#include "route_follower.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace saferpath::route {

RouteFollower::RouteFollower(std::vector<Point2> path) : path_(std::move(path)) {
  if (path_.empty()) throw std::invalid_argument("RouteFollower: empty route");
  cumulative_.assign(path_.size(), 0.0);
  for (std::size_t i = 1; i < path_.size(); ++i) cumulative_[i] = cumulative_[i - 1] + norm(path_[i] - path_[i - 1]);
}

Point2 RouteFollower::point_at(double s) const {
  if (path_.size() == 1 || s <= 0.0) return path_.front();
  if (s >= length()) return path_.back();
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - cumulative_.begin()) - 1;
  const double seg = cumulative_[i + 1] - cumulative_[i];
  const double t = seg > 0.0 ? (s - cumulative_[i]) / seg : 0.0;
  return path_[i] + t * (path_[i + 1] - path_[i]);
}

double RouteFollower::advance(Point2 position, double search_window) {
  if (path_.size() == 1) return progress_;
  double best = std::numeric_limits<double>::infinity();
  double best_s = progress_;
  std::size_t best_segment = segment_;
  const double limit = progress_ + search_window;
  for (std::size_t i = segment_; i + 1 < path_.size() && cumulative_[i] <= limit; ++i) {
    const Point2 a = path_[i], d = path_[i + 1] - path_[i];
    const double seg2 = d.x * d.x + d.y * d.y;
    double t = seg2 > 0.0 ? ((position.x - a.x) * d.x + (position.y - a.y) * d.y) / seg2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    double s = cumulative_[i] + t * (cumulative_[i + 1] - cumulative_[i]);
    if (s < progress_) s = progress_;  // never behind the current progress
    if (s > limit) s = limit;
    const double dist = norm(point_at(s) - position);
    if (dist < best) {
      best = dist;
      best_s = s;
      best_segment = i;
    }
  }
  progress_ = best_s;
  segment_ = best_segment;
  return progress_;
}

std::vector<Point2> RouteFollower::waypoints_ahead(Point2 from, std::size_t count, double spacing) const {
  std::vector<Point2> out;
  Point2 previous = from;
  // Walk the route from the progress point: segment by segment, find where the distance to
  // `previous` first reaches `spacing` (distance along a segment is convex, so the first
  // crossing is the smaller root of a quadratic).
  Point2 a = point_at(progress_);
  std::size_t next = segment_ + 1;
  while (out.size() < count) {
    if (norm(a - previous) >= spacing) {  // already far enough (robot off the route)
      out.push_back(a);
      previous = a;
      continue;
    }
    bool found = false;
    while (next < path_.size()) {
      const Point2 b = path_[next];
      if (norm(b - previous) >= spacing) {
        // |a + t (b - a) - previous| = spacing, t in (0, 1]: the root where it crosses upward.
        const Point2 d = b - a, f = a - previous;
        const double qa = d.x * d.x + d.y * d.y;
        const double qb = 2.0 * (f.x * d.x + f.y * d.y);
        const double qc = f.x * f.x + f.y * f.y - spacing * spacing;  // < 0
        const double t = (-qb + std::sqrt(std::max(0.0, qb * qb - 4.0 * qa * qc))) / (2.0 * qa);
        a = a + std::clamp(t, 0.0, 1.0) * d;
        found = true;
        break;
      }
      a = b;
      ++next;
    }
    if (!found) {
      if (norm(path_.back() - previous) > 1e-9) out.push_back(path_.back());
      break;
    }
    out.push_back(a);
    previous = a;
  }
  return out;
}

}  // namespace saferpath::route
