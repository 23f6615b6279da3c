#pragma once
// The paper's MP-SVES objective over the anisotropic scaling W = diag(w_x, w_y) of a guidance
// trajectory, shared by the `mp_sves` and `nlopt` refiners.
//
//   X_opt^k = W · X_ref^k                       (robot frame at capture: x forward, y left)
//   J(W) = Σ_k q_x Δx_k² + q_y Δy_k² + q_θ wrap(Δθ_k)²       tracking ‖X_opt − X_ref‖²_Q
//        + λ_s Σ_{p ∈ tube} S(p)                             safety
//        + λ_r ‖W − I‖²                                       regularisation
//        + w_smooth Σ_k ‖X_opt^{k+1} − X_opt^k‖²                optional smoothness
//        + w_pen Σ_{p ∈ tube} max(0, S(p) − δ)                  optional constraint penalty
//   feasible  ⇔  S(p) ≤ δ for every tube point p
//
// Headings of X_opt come from its own geometry (direction of travel), not from the reference.

#include <cstdint>
#include <vector>

#include "saferpath/score_field.h"
#include "saferpath/trajectory.h"
#include "saferpath/tube.h"

namespace saferpath::refiner {

struct ScalingObjectiveSettings {
  double q_x = 100.0, q_y = 100.0, q_theta = 50.0;  // tracking weights
  double safety_weight = 50.0;                      // λ_s
  double regularization_weight = 0.0;               // λ_r
  double smoothness_weight = 0.0;
  double penalty_weight = 100.0;
  double threshold = -0.08;                         // δ (what the independent check demands)
  double search_margin = 0.0;                       // the search demands S <= δ - margin
  TubeSpec tube;
};

// One evaluation of J.
struct ScalingEvaluation {
  double cost = 0.0;
  bool feasible = false;
  double max_score = 0.0;  // largest tube score
};

// Evaluates J(W) for one guidance trajectory and field. Keeps scratch buffers, so one object
// is used by one thread at a time.
class ScalingObjective {
 public:
  // `guidance` in the robot frame at capture (>= 1 pose); `field` must outlive the object.
  ScalingObjective(const Trajectory& guidance, const ScoreField& field, const ScalingObjectiveSettings& settings);

  ScalingEvaluation evaluate(double w_x, double w_y);

  // evaluate() for `count` decision values w = (w_x, w_y) at once (w holds 2 count values,
  // out count results): the same results, with one batch look-up of all their tube points.
  void evaluate(const double* w, std::size_t count, ScalingEvaluation* out);

  // The scaled trajectory X_opt for W (headings from geometry), same frame and dt as the guidance.
  Trajectory trajectory(double w_x, double w_y) const;

  // Score look-ups made so far.
  std::int64_t lookups() const { return lookups_; }

  // The tube points of the last one-sample evaluate() call: the same points, in the same order,
  // as append_tube_points() gives for trajectory(w_x, w_y) (computed without trigonometry).
  const std::vector<Point2>& last_tube_points() const { return points_; }

  const ScalingObjectiveSettings& settings() const { return settings_; }

 private:
  // The tracking and smoothness sums of one sample.
  struct GeometryTerms {
    double tracking = 0.0, smooth = 0.0;
  };
  void scale_into(double w_x, double w_y, std::vector<Pose2>& poses) const;
  // Writes the tube points of W = diag(w_x, w_y) to out[0], out[stride], ... (point_count_
  // of them) and returns the sample's tracking and smoothness sums.
  GeometryTerms tube_points(double w_x, double w_y, Point2* out, std::size_t stride);
  // J and feasibility of kSamples consecutive samples (w: their (w_x, w_y) pairs) from their
  // sums and the scores of their tube points, interleaved: point i of sample k at
  // scores[i * kSamples + k].
  template <std::size_t kSamples>
  void finish(const double* w, const GeometryTerms* terms, const double* scores, ScalingEvaluation* out) const;
  static constexpr std::size_t kGroup = 4;  // samples finished side by side

  const Trajectory& guidance_;
  const ScoreField& field_;
  ScalingObjectiveSettings settings_;
  std::vector<Point2> reference_heading_;  // unit vectors of the guidance headings
  std::vector<double> lateral_;            // offsets across the tube
  std::vector<Point2> positions_;
  std::vector<Point2> direction_;          // unit heading of each pose of X_opt
  std::vector<Point2> segment_;            // unit direction of each segment (inherited when degenerate)
  std::size_t point_count_ = 0;  // tube_point_count() of the guidance
  std::vector<Point2> points_;      // tube points of the samples of the last call (see evaluate)
  std::vector<double> scores_;
  std::vector<GeometryTerms> terms_;
  std::int64_t lookups_ = 0;
};

}  // namespace saferpath::refiner
