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
// Headings of X_opt come from its own geometry (direction of travel), not from the reference;
// the heading error's atan2 is simd::lane_atan2 (within 1e-15 of libm's). The per-sample
// arithmetic runs on 8 or 4 samples side by side where the CPU can (scaling_kernels.h), with
// the same bits as one at a time.

#include <cstdint>
#include <vector>

#include "saferpath/score_field.h"
#include "saferpath/trajectory.h"
#include "saferpath/tube.h"
#include "scaling_kernels.h"

namespace saferpath::refiner {

// What the objective computes with. No defaults here: the schema's are the only ones
// (objective_parameters.h: scaling_objective_parameters(); scaling_objective_defaults() gives
// them); a value-initialised struct is all zeros.
struct ScalingObjectiveSettings {
  double q_x{}, q_y{}, q_theta{};  // tracking weights
  double safety_weight{};          // λ_s
  double regularization_weight{};  // λ_r
  double smoothness_weight{};
  double penalty_weight{};
  double threshold{};              // δ (what the independent check demands)
  double search_margin{};          // the search demands S <= δ - margin
  // Feasible also demands that the scaled trajectory reach this far forward (robot frame, m):
  // w_x * max_k x_k >= min(min_forward_length, max_k x_k) — a refinement may not shrink below
  // it, or below the guidance's own reach when that is shorter. 0 = no such demand.
  double min_forward_length{};
  TubeSpec tube;
};

// Buffers of a ScalingObjective, which its owner can keep between objectives (one per solve)
// so that repeated solves do not allocate and clear them again. Used by one objective at a time.
struct ScalingWorkspace {
  std::vector<double> scratch;
  std::vector<Point2> points;  // tube points of the samples of the last call (scaling_kernels.h)
  std::vector<double> scores, tracking, smooth, cost, max_score;
  std::vector<unsigned char> feasible;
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
  // `guidance` in the robot frame at capture (>= 1 pose); `field` must outlive the object, and
  // so must `workspace` when given (otherwise the object has its own).
  ScalingObjective(const Trajectory& guidance, const ScoreField& field, const ScalingObjectiveSettings& settings,
                   ScalingWorkspace* workspace = nullptr);
  ScalingObjective(const ScalingObjective&) = delete;  // shape_ points into its own members
  ScalingObjective& operator=(const ScalingObjective&) = delete;

  ScalingEvaluation evaluate(double w_x, double w_y);

  // evaluate() for `count` decision values w = (w_x, w_y) at once (w holds 2 count values,
  // out count results): the same results, with one batch look-up of all their tube points.
  void evaluate(const double* w, std::size_t count, ScalingEvaluation* out);

  // The smallest w_x whose scaled trajectory meets min_forward_length (0 when there is no demand,
  // or the guidance never goes forward).
  double min_w_x() const { return min_w_x_; }

  // The scaled trajectory X_opt for W (headings from geometry), same frame and dt as the guidance.
  Trajectory trajectory(double w_x, double w_y) const;

  // The tube-point scores of sample `sample` of the last evaluate() call, points_per_sample()
  // values into `out`, in the order of last_tube_points() (the call's buffers interleave the
  // samples of each lane group, scaling_kernels.h; this reads them back in order).
  void last_sample_scores(std::size_t sample, double* out) const;
  std::size_t points_per_sample() const { return shape_.point_count; }

  // Score look-ups made so far.
  std::int64_t lookups() const { return lookups_; }

  // The tube points of the last one-sample evaluate() call: the same points, in the same order,
  // as append_tube_points() gives for trajectory(w_x, w_y) (computed without trigonometry).
  std::vector<Point2> last_tube_points() const;

  const ScalingObjectiveSettings& settings() const { return settings_; }

  // What the per-sample arithmetic reads (scaling_kernels.h); valid while the object lives.
  const ScalingShape& shape() const { return shape_; }

 private:
  void scale_into(double w_x, double w_y, std::vector<Pose2>& poses) const;

  const Trajectory& guidance_;
  const ScoreField& field_;
  ScalingObjectiveSettings settings_;
  std::vector<double> gx_, gy_, qx_, qy_;  // guidance positions and unit heading vectors
  std::vector<double> lateral_;            // offsets across the tube
  ScalingShape shape_;                     // points into the vectors above
  ScalingWorkspace own_workspace_;
  ScalingWorkspace& ws_;   // own_workspace_ or the owner's
  std::size_t last_count_ = 0;  // samples of the last evaluate() call
  std::size_t last_wide_ = 0, last_narrow_ = 0;  // how many of them the 8- and 4-lane versions took
  double min_w_x_ = 0.0;
  std::int64_t lookups_ = 0;
};

}  // namespace saferpath::refiner
