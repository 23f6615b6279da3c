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
  // Every sample's tube points into one buffer, one batch look-up, then each sample's sums.
  // Groups of kGroup samples interleave their points (point i of sample k of a group at
  // i * kGroup + k), so that their sums can be taken side by side; the rest follow one by one.
  points_.resize(point_count_ * count);
  scores_.resize(point_count_ * count);
  terms_.resize(count);
  const std::size_t grouped = count - count % kGroup;
  for (std::size_t i = 0; i < count; ++i) {
    const bool in_group = i < grouped;
    Point2* first = points_.data() + (in_group ? (i - i % kGroup) * point_count_ + i % kGroup : i * point_count_);
    terms_[i] = tube_points(w[2 * i], w[2 * i + 1], first, in_group ? kGroup : 1);
  }
  field_.score(points_.data(), points_.size(), scores_.data());
  lookups_ += static_cast<std::int64_t>(points_.size());
  for (std::size_t i = 0; i < grouped; i += kGroup)
    finish<kGroup>(w + 2 * i, terms_.data() + i, scores_.data() + i * point_count_, out + i);
  for (std::size_t i = grouped; i < count; ++i)
    finish<1>(w + 2 * i, terms_.data() + i, scores_.data() + i * point_count_, out + i);
}

ScalingObjective::GeometryTerms ScalingObjective::tube_points(double w_x, double w_y, Point2* out,
                                                              std::size_t stride) {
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

  GeometryTerms terms;
  for (std::size_t k = 0; k < n; ++k) {
    const Pose2& r = guidance_.poses[k];
    const double dx = positions_[k].x - r.x, dy = positions_[k].y - r.y;
    const Point2 h = direction_[k], q = reference_heading_[k];
    const double dth = std::atan2(q.x * h.y - q.y * h.x, q.x * h.x + q.y * h.y);  // wrapped by construction
    terms.tracking += s.q_x * dx * dx + s.q_y * dy * dy + s.q_theta * dth * dth;
    if (k + 1 < n) {
      const Point2 d = positions_[k + 1] - positions_[k];
      terms.smooth += d.x * d.x + d.y * d.y;
    }
  }

  // Tube stations exactly as append_tube_points(): poses from first_pose on, and the
  // interpolated stations inside every segment that ends at or after first_pose.
  const int interp = std::max(0, s.tube.interpolation);
  const auto station = [&](Point2 c, Point2 dir) {
    const Point2 normal{-dir.y, dir.x};
    for (double alpha : lateral_) {
      *out = c + alpha * normal;
      out += stride;
    }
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
  return terms;
}

template <std::size_t kSamples>
void ScalingObjective::finish(const double* w, const GeometryTerms* terms, const double* scores,
                              ScalingEvaluation* out) const {
  const ScalingObjectiveSettings& s = settings_;
  // Each sample's sums in point order, kSamples samples side by side: the same additions in
  // the same order as one sample at a time. Every term is computed, then selected, so that the
  // compiler can use vector lanes: the excess v - limit is > 0 exactly when v > limit, and
  // adding 0 to the non-negative penalty leaves it unchanged.
  const double limit = s.threshold - s.search_margin;
  double safety[kSamples], penalty[kSamples], max_score[kSamples], overs[kSamples];
  for (std::size_t k = 0; k < kSamples; ++k) {
    safety[k] = 0.0;
    penalty[k] = 0.0;
    max_score[k] = -1.0;
    overs[k] = 0.0;  // tube points over the limit
  }
  for (std::size_t i = 0; i < point_count_; ++i) {
    const double* row = scores + i * kSamples;
    for (std::size_t k = 0; k < kSamples; ++k) {
      const double v = row[k] == row[k] ? row[k] : 1.0;  // NaN scores 1
      const double excess = v - limit;
      safety[k] += v;
      max_score[k] = max_score[k] < v ? v : max_score[k];  // std::max(max_score, v)
      overs[k] += excess > 0.0 ? 1.0 : 0.0;
      penalty[k] += excess > 0.0 ? excess : 0.0;
    }
  }
  for (std::size_t k = 0; k < kSamples; ++k) {
    const double w_x = w[2 * k], w_y = w[2 * k + 1];
    const double reg = (w_x - 1.0) * (w_x - 1.0) + (w_y - 1.0) * (w_y - 1.0);
    out[k].cost = terms[k].tracking + s.safety_weight * safety[k] + s.regularization_weight * reg +
                  s.smoothness_weight * terms[k].smooth + s.penalty_weight * penalty[k];
    out[k].feasible = point_count_ > 0 && overs[k] == 0.0;
    out[k].max_score = max_score[k];
  }
}

Trajectory ScalingObjective::trajectory(double w_x, double w_y) const {
  Trajectory out = guidance_;
  scale_into(w_x, w_y, out.poses);
  return out;
}

}  // namespace saferpath::refiner
