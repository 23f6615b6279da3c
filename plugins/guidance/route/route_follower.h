#pragma once
// Follows a fixed route (a polyline in the odom frame): tracks the robot's progress along it
// (forward only) and picks waypoints ahead at a fixed spacing.

#include <cstddef>
#include <vector>

#include "saferpath/geometry.h"

namespace saferpath::route {

class RouteFollower {
 public:
  // `path`: at least one point, odom frame.
  explicit RouteFollower(std::vector<Point2> path);

  // Projects `position` onto the route at or after the current progress, within
  // `search_window` metres of arc length ahead of it, and advances the progress there (it
  // never moves back). Returns the new progress, metres of arc length from the start.
  double advance(Point2 position, double search_window);

  // Up to `count` points after `from` (odom): the first where the route, walked from the
  // current progress, is `spacing` away from `from` in a straight line, then each next one
  // `spacing` from the previous; the route's end closes the list when it comes first (it is
  // included unless it is within 1e-9 m of the previous point).
  std::vector<Point2> waypoints_ahead(Point2 from, std::size_t count, double spacing) const;

  double progress() const { return progress_; }
  double length() const { return cumulative_.back(); }
  const std::vector<Point2>& path() const { return path_; }
  Point2 point_at(double s) const;

 private:
  std::vector<Point2> path_;
  std::vector<double> cumulative_;  // arc length at each path point
  double progress_ = 0.0;
  std::size_t segment_ = 0;         // segment containing progress_
};

}  // namespace saferpath::route
