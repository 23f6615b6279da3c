#pragma once
// Reference answers for the scaling refiners' tests, computed independently of the refiners'
// objective code: the tracking cost of W = diag(w_x, w_y), and the feasible scaling nearest to
// the guidance by brute force over a grid with the dense independent tube check.

#include <vector>

#include "saferpath/score_field.h"
#include "saferpath/trajectory.h"
#include "saferpath/tube.h"

namespace saferpath::test {

// sum_k 100 dx^2 + 100 dy^2 + 50 dtheta^2 of the guidance scaled by (wx, wy) (headings from the
// scaled geometry); the scaled trajectory to *scaled when given.
inline double scaling_tracking_cost(const Trajectory& guidance, double wx, double wy, Trajectory* scaled = nullptr) {
  std::vector<Point2> p;
  for (const Pose2& q : guidance.poses) p.push_back({wx * q.x, wy * q.y});
  const Trajectory t = Trajectory::from_points(p, guidance.dt, Frame::kRobot);
  double c = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double dx = t.poses[k].x - guidance.poses[k].x, dy = t.poses[k].y - guidance.poses[k].y;
    const double dth = wrap_angle(t.poses[k].theta - guidance.poses[k].theta);
    c += 100 * dx * dx + 100 * dy * dy + 50 * dth * dth;
  }
  if (scaled) *scaled = t;
  return c;
}

// The lowest tracking cost over w_x in [0.5, 1.5] (step 0.01) and w_y in [0, 0.3] (step 0.002)
// whose scaled guidance passes check_tube(width 0.3, delta -0.08); 1e18 when none does. The
// trajectory to *nearest when given.
inline double nearest_feasible_scaling(const Trajectory& guidance, const ScoreField& field,
                                       Trajectory* nearest = nullptr) {
  double best = 1e18;
  for (double wx = 0.5; wx <= 1.5; wx += 0.01)
    for (double wy = 0.0; wy <= 0.3; wy += 0.002) {
      Trajectory t;
      const double c = scaling_tracking_cost(guidance, wx, wy, &t);
      if (c < best && check_tube(t, field, 0.3, -0.08).safe) {
        best = c;
        if (nearest) *nearest = t;
      }
    }
  return best;
}

}  // namespace saferpath::test
