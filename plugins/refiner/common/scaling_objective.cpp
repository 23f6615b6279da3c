#include "scaling_objective.h"

#include <algorithm>
#include <cmath>

namespace saferpath::refiner {

ScalingObjective::ScalingObjective(const Trajectory& guidance, const ScoreField& field,
                                   const ScalingObjectiveSettings& settings)
    : guidance_(guidance), field_(field), settings_(settings) {
  poses_.reserve(guidance.size());
  points_.reserve(tube_point_count(guidance.size(), settings.tube));
}

void ScalingObjective::scale_into(double w_x, double w_y, std::vector<Pose2>& poses) const {
  poses.resize(guidance_.size());
  for (std::size_t k = 0; k < guidance_.size(); ++k)
    poses[k] = {w_x * guidance_.poses[k].x, w_y * guidance_.poses[k].y, guidance_.poses[k].theta};
  set_headings_from_geometry(poses);
}

ScalingEvaluation ScalingObjective::evaluate(double w_x, double w_y) {
  scale_into(w_x, w_y, poses_);
  const ScalingObjectiveSettings& s = settings_;
  double tracking = 0.0, smooth = 0.0;
  for (std::size_t k = 0; k < poses_.size(); ++k) {
    const Pose2& r = guidance_.poses[k];
    const double dx = poses_[k].x - r.x, dy = poses_[k].y - r.y, dth = wrap_angle(poses_[k].theta - r.theta);
    tracking += s.q_x * dx * dx + s.q_y * dy * dy + s.q_theta * dth * dth;
    if (k + 1 < poses_.size()) {
      const double sx = poses_[k + 1].x - poses_[k].x, sy = poses_[k + 1].y - poses_[k].y;
      smooth += sx * sx + sy * sy;
    }
  }
  points_.clear();
  append_tube_points(poses_, s.tube, points_);
  scores_.resize(points_.size());
  field_.score(points_.data(), points_.size(), scores_.data());
  lookups_ += static_cast<std::int64_t>(points_.size());

  double safety = 0.0, penalty = 0.0, max_score = -1.0;
  bool feasible = !points_.empty();
  for (double v : scores_) {
    if (std::isnan(v)) v = 1.0;
    safety += v;
    max_score = std::max(max_score, v);
    if (v > s.threshold) {
      feasible = false;
      penalty += v - s.threshold;
    }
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
