#include "scaling_objective.h"

#include <algorithm>
#include <cmath>

namespace saferpath::refiner {

ScalingObjective::ScalingObjective(const Trajectory& guidance, const ScoreField& field,
                                   const ScalingObjectiveSettings& settings)
    : guidance_(guidance), field_(field), settings_(settings) {
  const std::size_t n = guidance.size();
  reference_heading_.reserve(n);
  for (const Pose2& p : guidance.poses) reference_heading_.push_back({std::cos(p.theta), std::sin(p.theta)});
  const int lateral = std::max(1, settings.tube.lateral_points);
  for (int j = 0; j < lateral; ++j)
    lateral_.push_back(lateral == 1 ? 0.0 : settings.tube.width * (static_cast<double>(j) / (lateral - 1) - 0.5));
  positions_.resize(n);
  direction_.resize(n);
  segment_.resize(n > 1 ? n - 1 : 0);
  point_count_ = tube_point_count(n, settings.tube);
  points_.reserve(point_count_);
  scores_.resize(point_count_);
}

void ScalingObjective::scale_into(double w_x, double w_y, std::vector<Pose2>& poses) const {
  poses.resize(guidance_.size());
  for (std::size_t k = 0; k < guidance_.size(); ++k)
    poses[k] = {w_x * guidance_.poses[k].x, w_y * guidance_.poses[k].y, guidance_.poses[k].theta};
  set_headings_from_geometry(poses);
}

ScalingEvaluation ScalingObjective::evaluate(double w_x, double w_y) {
  const ScalingObjectiveSettings& s = settings_;
  const std::size_t n = guidance_.size();
  for (std::size_t k = 0; k < n; ++k) positions_[k] = {w_x * guidance_.poses[k].x, w_y * guidance_.poses[k].y};

  // Headings from the geometry as set_headings_from_geometry() defines them, as unit vectors:
  // a degenerate segment inherits the direction before it, leading ones the first real one, and
  // a trajectory that never moves keeps the first pose's heading.
  Point2 heading = reference_heading_.empty() ? Point2{1.0, 0.0} : reference_heading_[0];
  std::size_t first_real = segment_.size();
  for (std::size_t k = 0; k < segment_.size(); ++k) {
    const Point2 d = positions_[k + 1] - positions_[k];
    const double len2 = d.x * d.x + d.y * d.y;
    if (len2 > 1e-18) {
      const double inv = 1.0 / std::sqrt(len2);
      heading = {d.x * inv, d.y * inv};
      if (first_real == segment_.size()) first_real = k;
    }
    segment_[k] = heading;
  }
  for (std::size_t k = 0; k < first_real && first_real < segment_.size(); ++k) segment_[k] = segment_[first_real];
  for (std::size_t k = 0; k < n; ++k)
    direction_[k] = segment_.empty() ? heading : segment_[std::min(k, segment_.size() - 1)];

  double tracking = 0.0, smooth = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Pose2& r = guidance_.poses[k];
    const double dx = positions_[k].x - r.x, dy = positions_[k].y - r.y;
    const Point2 h = direction_[k], q = reference_heading_[k];
    const double dth = std::atan2(q.x * h.y - q.y * h.x, q.x * h.x + q.y * h.y);  // wrapped by construction
    tracking += s.q_x * dx * dx + s.q_y * dy * dy + s.q_theta * dth * dth;
    if (k + 1 < n) {
      const Point2 d = positions_[k + 1] - positions_[k];
      smooth += d.x * d.x + d.y * d.y;
    }
  }

  // Tube stations exactly as append_tube_points(): poses from first_pose on, and the
  // interpolated stations inside every segment that ends at or after first_pose.
  // Written in place (a no-op resize after the first call).
  points_.resize(point_count_);
  const int interp = std::max(0, s.tube.interpolation);
  Point2* out = points_.data();
  const auto station = [&](Point2 c, Point2 dir) {
    const Point2 normal{-dir.y, dir.x};
    for (double alpha : lateral_) *out++ = c + alpha * normal;
  };
  for (std::size_t k = 0; k < n; ++k) {
    if (k >= s.tube.first_pose) station(positions_[k], direction_[k]);
    if (k + 1 >= n || k + 1 < s.tube.first_pose || interp == 0) continue;
    const Point2 a = positions_[k], d = positions_[k + 1] - positions_[k];
    for (int j = 1; j <= interp; ++j) {
      const double t = static_cast<double>(j) / (interp + 1);
      station({a.x + t * d.x, a.y + t * d.y}, segment_[k]);
    }
  }
  field_.score(points_.data(), points_.size(), scores_.data());
  lookups_ += static_cast<std::int64_t>(points_.size());

  // Without data-dependent branches (the sums are taken in the same order; adding 0 to the
  // non-negative penalty leaves it unchanged).
  const double limit = s.threshold - s.search_margin;
  double safety = 0.0, penalty = 0.0, max_score = -1.0;
  bool feasible = !points_.empty();
  for (double v : scores_) {
    v = std::isnan(v) ? 1.0 : v;
    safety += v;
    max_score = std::max(max_score, v);
    const bool over = v > limit;
    feasible &= !over;
    penalty += over ? v - limit : 0.0;
  }
  const double reg = (w_x - 1.0) * (w_x - 1.0) + (w_y - 1.0) * (w_y - 1.0);
  ScalingEvaluation e;
  e.cost = tracking + s.safety_weight * safety + s.regularization_weight * reg + s.smoothness_weight * smooth +
           s.penalty_weight * penalty;
  e.feasible = feasible;
  e.max_score = max_score;
  return e;
}

Trajectory ScalingObjective::trajectory(double w_x, double w_y) const {
  Trajectory out = guidance_;
  scale_into(w_x, w_y, out.poses);
  return out;
}

}  // namespace saferpath::refiner
