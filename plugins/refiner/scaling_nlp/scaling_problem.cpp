#include "scaling_problem.h"

#include <algorithm>
#include <cmath>

namespace saferpath::refiner {

ScalingProblem::ScalingProblem(ScalingObjective& objective, double step, int keep)
    : objective_(objective),
      step_(step),
      keep_(keep),
      limit_(objective.settings().threshold - objective.settings().search_margin) {}

void ScalingProblem::consider(const double* w, const ScalingEvaluation& e) {
  // The objective's own feasibility (every tube point <= limit and the forward reach), so a
  // candidate here is exactly what MP-SVES would accept before its independent check.
  if (!e.feasible || !std::isfinite(e.cost)) return;
  const auto at = std::lower_bound(candidates_.begin(), candidates_.end(), e.cost,
                                   [](const ScalingCandidate& c, double cost) { return c.cost < cost; });
  if (at - candidates_.begin() >= keep_) return;
  candidates_.insert(at, {{w[0], w[1]}, e.cost});
  if (static_cast<int>(candidates_.size()) > keep_) candidates_.pop_back();
}

void ScalingProblem::evaluate_at(const double* w) {
  if (cached_ && cached_w_[0] == w[0] && cached_w_[1] == w[1]) return;
  ScalingEvaluation e;
  objective_.evaluate(w, 1, &e);
  ++evaluations_;
  cached_scores_.resize(constraints());
  objective_.last_sample_scores(0, cached_scores_.data());
  cached_w_ = {w[0], w[1]};
  cached_cost_ = e.cost;
  cached_ = true;
  consider(w, e);
}

double ScalingProblem::cost(const double* w) {
  evaluate_at(w);
  return cached_cost_;
}

void ScalingProblem::scores(const double* w, double* g) {
  evaluate_at(w);
  std::copy(cached_scores_.begin(), cached_scores_.end(), g);
}

void ScalingProblem::derivatives(const double* w, double* gradient, double* jacobian) {
  // w + h e_x, w - h e_x, w + h e_y, w - h e_y in one batch.
  const double h = step_;
  const double points[8] = {w[0] + h, w[1], w[0] - h, w[1], w[0], w[1] + h, w[0], w[1] - h};
  ScalingEvaluation e[4];
  objective_.evaluate(points, 4, e);
  evaluations_ += 4;
  const std::size_t m = constraints();
  for (int k = 0; k < 4; ++k) consider(points + 2 * k, e[k]);
  for (int j = 0; j < 2; ++j) gradient[j] = (e[2 * j].cost - e[2 * j + 1].cost) / (2 * h);
  if (jacobian == nullptr) return;
  difference_scores_.resize(4 * m);
  for (std::size_t k = 0; k < 4; ++k) objective_.last_sample_scores(k, difference_scores_.data() + k * m);
  const double* s = difference_scores_.data();
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = 0; j < 2; ++j)
      jacobian[2 * i + j] = (s[(2 * j) * m + i] - s[(2 * j + 1) * m + i]) / (2 * h);
}

}  // namespace saferpath::refiner
