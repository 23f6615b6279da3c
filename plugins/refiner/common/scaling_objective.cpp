#include "scaling_objective.h"

#include <algorithm>
#include <cmath>

#include "cpu_features.h"

namespace saferpath::refiner {

ScalingObjective::ScalingObjective(const Trajectory& guidance, const ScoreField& field,
                                   const ScalingObjectiveSettings& settings)
    : guidance_(guidance), field_(field), settings_(settings) {
  const std::size_t n = guidance.size();
  for (const Pose2& p : guidance.poses) {
    gx_.push_back(p.x);
    gy_.push_back(p.y);
    qx_.push_back(std::cos(p.theta));
    qy_.push_back(std::sin(p.theta));
  }
  const int lateral = std::max(1, settings.tube.lateral_points);
  for (int j = 0; j < lateral; ++j)
    lateral_.push_back(lateral == 1 ? 0.0 : settings.tube.width * (static_cast<double>(j) / (lateral - 1) - 0.5));
  scratch_.resize(scaling_scratch_size(n));
  shape_.poses = n;
  shape_.gx = gx_.data();
  shape_.gy = gy_.data();
  shape_.qx = qx_.data();
  shape_.qy = qy_.data();
  shape_.lateral = lateral_.data();
  shape_.lateral_count = lateral_.size();
  shape_.interpolation = std::max(0, settings.tube.interpolation);
  shape_.first_pose = settings.tube.first_pose;
  shape_.point_count = tube_point_count(n, settings.tube);
  shape_.q_x = settings.q_x;
  shape_.q_y = settings.q_y;
  shape_.q_theta = settings.q_theta;
  shape_.limit = settings.threshold - settings.search_margin;
  shape_.safety_weight = settings.safety_weight;
  shape_.regularization_weight = settings.regularization_weight;
  shape_.smoothness_weight = settings.smoothness_weight;
  shape_.penalty_weight = settings.penalty_weight;
}

void ScalingObjective::scale_into(double w_x, double w_y, std::vector<Pose2>& poses) const {
  poses.resize(guidance_.size());
  for (std::size_t k = 0; k < guidance_.size(); ++k)
    poses[k] = {w_x * guidance_.poses[k].x, w_y * guidance_.poses[k].y, guidance_.poses[k].theta};
  set_headings_from_geometry(poses);
}

ScalingEvaluation ScalingObjective::evaluate(double w_x, double w_y) {
  const double w[2] = {w_x, w_y};
  ScalingEvaluation e;
  evaluate(w, 1, &e);
  return e;
}

void ScalingObjective::evaluate(const double* w, std::size_t count, ScalingEvaluation* out) {
  // Every sample's tube points into one buffer, one batch look-up, then each sample's J:
  // groups of 8 (AVX-512) or 4 (AVX2) samples side by side where the CPU can, the rest one by
  // one; the same bits either way (scaling_kernels.h).
  const std::size_t P = shape_.point_count;
  points_.resize(P * count);
  scores_.resize(P * count);
  tracking_.assign(count, 0.0);
  smooth_.assign(count, 0.0);
  cost_.resize(count);
  max_score_.resize(count);
  feasible_.resize(count);
  double* const xy = points_.empty() ? nullptr : &points_[0].x;
  // How many samples each version takes: the same split for the geometry and the finish.
  std::size_t wide = 0, narrow = 0;
#if defined(__x86_64__) || defined(__i386__)
  const int lanes = simd::widest_lanes();
  wide = lanes == 8 ? count - count % 8 : 0;
  narrow = lanes >= 4 ? (count - wide) - (count - wide) % 4 : 0;
#endif
  const std::size_t rest = wide + narrow;
  if (shape_.poses > 0) {
    double* const scratch = scratch_.data();
#if defined(__x86_64__) || defined(__i386__)
    if (wide > 0) scaling_geometry_avx512(shape_, w, wide, scratch, xy, tracking_.data(), smooth_.data());
    if (narrow > 0)
      scaling_geometry_avx2(shape_, w + 2 * wide, narrow, scratch, xy + 2 * wide * P, tracking_.data() + wide,
                            smooth_.data() + wide);
#endif
    scaling_geometry_portable(shape_, w + 2 * rest, count - rest, scratch, xy + 2 * rest * P, tracking_.data() + rest,
                              smooth_.data() + rest);
  }
  field_.score(points_.data(), points_.size(), scores_.data());
  lookups_ += static_cast<std::int64_t>(points_.size());
  const double* const scores = scores_.data();
#if defined(__x86_64__) || defined(__i386__)
  if (wide > 0)
    scaling_finish_avx512(shape_, w, wide, scores, tracking_.data(), smooth_.data(), cost_.data(), max_score_.data(),
                          feasible_.data());
  if (narrow > 0)
    scaling_finish_avx2(shape_, w + 2 * wide, narrow, scores + wide * P, tracking_.data() + wide,
                        smooth_.data() + wide, cost_.data() + wide, max_score_.data() + wide, feasible_.data() + wide);
#endif
  scaling_finish_portable(shape_, w + 2 * rest, count - rest, scores + rest * P, tracking_.data() + rest,
                          smooth_.data() + rest, cost_.data() + rest, max_score_.data() + rest,
                          feasible_.data() + rest);
  for (std::size_t i = 0; i < count; ++i) out[i] = {cost_[i], feasible_[i] != 0, max_score_[i]};
}

Trajectory ScalingObjective::trajectory(double w_x, double w_y) const {
  Trajectory out = guidance_;
  scale_into(w_x, w_y, out.poses);
  return out;
}

}  // namespace saferpath::refiner
