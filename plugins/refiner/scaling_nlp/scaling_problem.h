#pragma once
// The MP-SVES problem in the form a gradient NLP solver takes: minimise J(W) over
// W = (w_x, w_y) in its box, subject to one constraint per tube point, S(p_i(W)) <= δ − margin,
// with first derivatives by central finite differences (J and the scores of W ± h e_j come
// from one batch evaluation of the shared objective, scaling_objective.h). Every point it
// evaluates that meets every constraint is a candidate; the best few are kept for the
// independent check.

#include <array>
#include <cstddef>
#include <vector>

#include "scaling_objective.h"

namespace saferpath::refiner {

// A decision value that met every constraint, and its cost.
struct ScalingCandidate {
  std::array<double, 2> w{};
  double cost = 0.0;
};

// Thread-compatible: one solve at a time. The objective must outlive the problem.
class ScalingProblem {
 public:
  // `step`: the finite-difference step h (in W); `keep`: candidates kept, best first.
  ScalingProblem(ScalingObjective& objective, double step, int keep);

  // Tube points (constraints) per decision value.
  std::size_t constraints() const { return objective_.points_per_sample(); }
  // δ − margin: the bound of every constraint.
  double limit() const { return limit_; }

  // J at w (cached: the same w twice costs one evaluation).
  double cost(const double* w);
  // The constraint values S(p_i(w)) into g (constraints() values).
  void scores(const double* w, double* g);
  // dJ/dw (2 values) and, when `jacobian` is not null, dS_i/dw row-major (constraints() x 2), by
  // central differences with step h (one batch of four evaluations).
  void derivatives(const double* w, double* gradient, double* jacobian);

  const std::vector<ScalingCandidate>& candidates() const { return candidates_; }
  int evaluations() const { return evaluations_; }

 private:
  // Evaluates w (2 values) unless it is the cached one.
  void evaluate_at(const double* w);
  void consider(const double* w, const ScalingEvaluation& e);

  ScalingObjective& objective_;
  double step_;
  int keep_;
  double limit_;
  std::array<double, 2> cached_w_{};
  bool cached_ = false;
  double cached_cost_ = 0.0;
  std::vector<double> cached_scores_;
  std::vector<double> difference_scores_;  // the four samples of derivatives(), in order
  std::vector<ScalingCandidate> candidates_;
  int evaluations_ = 0;
};

}  // namespace saferpath::refiner
