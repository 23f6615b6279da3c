#include "scaling_objective.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "lane_dispatch.h"

namespace saferpath::refiner {

namespace {

// Grows `buffer` to at least `size` elements (never shrinks, so that a later larger call does
// not clear the elements again).
template <class T>
T* at_least(std::vector<T>& buffer, std::size_t size) {
  if (buffer.size() < size) buffer.resize(size);
  return buffer.data();
}

}  // namespace

ScalingObjective::ScalingObjective(const Trajectory& guidance, const ScoreField& field,
                                   const ScalingObjectiveSettings& settings, ScalingWorkspace* workspace)
    : guidance_(guidance), field_(field), settings_(settings), ws_(workspace ? *workspace : own_workspace_) {
  const std::size_t n = guidance.size();
  for (const Pose2& p : guidance.poses) {
    gx_.push_back(p.x);
    gy_.push_back(p.y);
    qx_.push_back(std::cos(p.theta));
    qy_.push_back(std::sin(p.theta));
  }
  double reach = 0.0;  // the guidance's farthest forward position
  for (const Pose2& p : guidance.poses) reach = std::max(reach, p.x);
  if (settings.min_forward_length > 0.0 && reach > 0.0) min_w_x_ = std::min(settings.min_forward_length, reach) / reach;
  const int lateral = std::max(1, settings.tube.lateral_points);
  for (int j = 0; j < lateral; ++j)
    lateral_.push_back(lateral == 1 ? 0.0 : settings.tube.width * (static_cast<double>(j) / (lateral - 1) - 0.5));
  at_least(ws_.scratch, scaling_scratch_size(n));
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
  Point2* const points = at_least(ws_.points, P * count);
  double* const scores = at_least(ws_.scores, P * count);
  double* const tracking = at_least(ws_.tracking, count);
  double* const smooth = at_least(ws_.smooth, count);
  double* const cost = at_least(ws_.cost, count);
  double* const max_score = at_least(ws_.max_score, count);
  unsigned char* const feasible = at_least(ws_.feasible, count);
  last_count_ = count;
  double* const xy = P * count == 0 ? nullptr : &points->x;
  // Which version takes which samples: decided once (simd::run_widest_first) by the geometry
  // pass, and kept by the finish pass, whose inputs are in that pass's layout. (The vector
  // versions are named only inside lambdas that run_* calls on x86-64 alone.)
  const auto finish_avx512 = [&](std::size_t first, std::size_t n) {
    return scaling_finish_avx512(shape_, w + 2 * first, n, scores + first * P, tracking + first, smooth + first,
                                 cost + first, max_score + first, feasible + first);
  };
  const auto finish_avx2 = [&](std::size_t first, std::size_t n) {
    return scaling_finish_avx2(shape_, w + 2 * first, n, scores + first * P, tracking + first, smooth + first,
                               cost + first, max_score + first, feasible + first);
  };
  const auto finish_portable = [&](std::size_t first, std::size_t n) {
    return scaling_finish_portable(shape_, w + 2 * first, n, scores + first * P, tracking + first, smooth + first,
                                   cost + first, max_score + first, feasible + first);
  };
  std::optional<simd::LaneSplit> split;
  if (shape_.poses == 0) {
    std::fill(tracking, tracking + count, 0.0);
    std::fill(smooth, smooth + count, 0.0);
  } else {
    double* const scratch = ws_.scratch.data();
    split = simd::run_widest_first(
        count,
        [&](std::size_t first, std::size_t n) {
          return scaling_geometry_avx512(shape_, w + 2 * first, n, scratch, xy + 2 * first * P, tracking + first,
                                         smooth + first);
        },
        [&](std::size_t first, std::size_t n) {
          return scaling_geometry_avx2(shape_, w + 2 * first, n, scratch, xy + 2 * first * P, tracking + first,
                                       smooth + first);
        },
        [&](std::size_t first, std::size_t n) {
          return scaling_geometry_portable(shape_, w + 2 * first, n, scratch, xy + 2 * first * P, tracking + first,
                                           smooth + first);
        });
  }
  field_.score(points, P * count, scores);
  lookups_ += static_cast<std::int64_t>(P * count);
  if (split) simd::run_split(*split, count, finish_avx512, finish_avx2, finish_portable);
  else split = simd::run_widest_first(count, finish_avx512, finish_avx2, finish_portable);
  last_wide_ = split->wide;
  last_narrow_ = split->narrow;
  for (std::size_t i = 0; i < count; ++i) out[i] = {cost[i], feasible[i] != 0 && w[2 * i] >= min_w_x_, max_score[i]};
}

void ScalingObjective::last_sample_scores(std::size_t sample, double* out) const {
  const std::size_t P = shape_.point_count;
  // Point i of lane s of group g of an L-lane version is element g L P + i L + s of its part.
  std::size_t base = 0, lanes = 1, index = sample;
  if (sample < last_wide_) {
    lanes = 8;
  } else if (sample < last_wide_ + last_narrow_) {
    base = last_wide_ * P;
    index = sample - last_wide_;
    lanes = 4;
  } else {
    base = (last_wide_ + last_narrow_) * P;
    index = sample - last_wide_ - last_narrow_;
  }
  const double* group = ws_.scores.data() + base + (index / lanes) * lanes * P;
  for (std::size_t i = 0; i < P; ++i) out[i] = group[i * lanes + index % lanes];
}

std::vector<Point2> ScalingObjective::last_tube_points() const {
  const std::size_t n = shape_.point_count * last_count_;
  return std::vector<Point2>(ws_.points.begin(), ws_.points.begin() + static_cast<std::ptrdiff_t>(n));
}

Trajectory ScalingObjective::trajectory(double w_x, double w_y) const {
  Trajectory out = guidance_;
  scale_into(w_x, w_y, out.poses);
  return out;
}

}  // namespace saferpath::refiner
