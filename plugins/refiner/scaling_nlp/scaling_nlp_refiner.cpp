// `scaling_nlp` refiner: the MP-SVES problem — the same J(W), the same tube constraints
// S(p) <= δ − margin, the same forward reach, bounds and independent check — solved by a
// gradient NLP solver instead of the Stein variational ES: Ipopt (interior point) or NLopt's
// SLSQP (sequential quadratic programming), multi-started from MP-SVES's starting points (the
// warm start or W = I, and P − 1 points on a circle of radius start_spread around it). The
// direct "evolution strategy versus gradient NLP" comparison; derivatives by central finite
// differences (scaling_problem.h).
#include <algorithm>
#include <cmath>
#include <optional>

#include <nlopt.hpp>

#include "objective_parameters.h"
#include "quiet_ipopt.h"
#include "saferpath/plugin.h"
#include "saferpath/refiner.h"
#include "saferpath/solve_time_limit.h"
#include "saferpath/tube.h"
#include "scaling_objective.h"
#include "scaling_problem.h"
#include "scaling_tnlp.h"
#include "scaling_verification.h"
#include "smoothed_score_field.h"

namespace saferpath::refiner {
namespace {

double slsqp_objective(unsigned, const double* w, double* gradient, void* data) {
  auto* problem = static_cast<ScalingProblem*>(data);
  const double c = problem->cost(w);
  if (gradient != nullptr) problem->derivatives(w, gradient, nullptr);
  return std::isfinite(c) ? c : 1e30;
}

void slsqp_constraints(unsigned m, double* result, unsigned, const double* w, double* gradient, void* data) {
  auto* problem = static_cast<ScalingProblem*>(data);
  problem->scores(w, result);
  for (unsigned i = 0; i < m; ++i) result[i] -= problem->limit();
  if (gradient != nullptr) {
    double g[2];
    problem->derivatives(w, g, gradient);  // NLopt wants the m x n Jacobian row-major, as we give it
  }
}

class ScalingNlpRefiner final : public Refiner {
 public:
  static ParameterSchema schema() {
    ParameterSchema s;
    s.add_enum("solver", "ipopt", {"ipopt", "slsqp"}, "Gradient NLP solver: Ipopt (interior point) or NLopt SLSQP");
    s.add_int("starts", 4, "Starting points: the warm start or W = I, and starts - 1 on a circle around it "
                           "(MP-SVES's particle means)").range(1, 64);
    s.add_double("start_spread", 0.3, "Radius of the circle of the other starting points (MP-SVES initial_spread)")
        .greater_than(0);
    s.add_int("max_iterations", 50, "Iterations (Ipopt) or evaluations (SLSQP) per start").range(1, 100000);
    add_solve_time_parameter(s, 0.25);  // per start
    s.add_double("tolerance", 1e-4, "Convergence tolerance").greater_than(0);
    s.add_double("difference_step", 1e-4, "Finite-difference step h of the derivatives (in W)").greater_than(0);
    s.add_int("verify_candidates", 8,
              "Best evaluated points (over all starts) that met every constraint, checked in cost order by the "
              "independent tube check; the first that passes is the answer")
        .range(1, 1000);
    s.add_bool("warm_start", true, "Start from the previous frame's solution");
    add_field_smoothing_parameter(s);
    s.append(scaling_objective_parameters().schema());
    return s;
  }

  ScalingNlpRefiner(const Parameters& p, const PluginContext& context)
      : objective_(scaling_objective_settings(p, *context.robot)),
        ipopt_(p.get_enum("solver") == "ipopt"),
        starts_(static_cast<int>(p.get_int("starts"))),
        spread_(p.get_double("start_spread")),
        max_iterations_(static_cast<int>(p.get_int("max_iterations"))),
        max_time_(solve_time_limit(p, context.time_limits)),
        tolerance_(p.get_double("tolerance")),
        step_(p.get_double("difference_step")),
        keep_(static_cast<int>(p.get_int("verify_candidates"))),
        warm_start_(p.get_bool("warm_start")),
        smoothing_(p.get_double("field_smoothing")) {
    const std::vector<double>& b = p.get_doubles("scale_bounds");  // checked by the objective's schema
    bounds_ = {b[0], b[1], b[2], b[3]};
    if (ipopt_) {
      ipopt::Setup setup;
      setup.max_iterations = max_iterations_;
      setup.tolerance = tolerance_;
      setup.max_solve_time = max_time_;
      setup.adaptive_barrier = true;
      app_.emplace(setup);
    }
  }

  void reset() override { previous_.reset(); }

  Refinement refine(const RefinementRequest& request) override {
    std::optional<SmoothedScoreField> smoothed;
    if (smoothing_ > 0) smoothed.emplace(request.field, smoothing_);
    const ScoreField& seen = smoothed ? static_cast<const ScoreField&>(*smoothed) : request.field;
    ScalingObjective objective(request.guidance, seen, objective_, &workspace_);
    ScalingProblem problem(objective, step_, keep_);
    // The forward reach as a bound on w_x, where the search can see it.
    std::array<double, 4> bounds = bounds_;
    bounds[0] = std::min(std::max(bounds[0], objective.min_w_x()), bounds[1]);
    Refinement out;
    out.trajectory = request.guidance;
    out.status = "infeasible";
    std::string solver_messages;
    for (const std::array<double, 2>& start : starting_points(bounds)) {
      const std::string message = ipopt_ ? solve_ipopt(problem, bounds, start, out) : solve_slsqp(problem, bounds, start);
      if (!solver_messages.empty()) solver_messages += ", ";
      solver_messages += message;
    }
    std::vector<ScalingChoice> choices;
    for (const ScalingCandidate& c : problem.candidates()) choices.push_back({c.w[0], c.w[1], c.cost});
    // Checked on the field as mapped, not the smoothed one the solver saw.
    VerifiedScaling verified = first_verified(objective, choices, request.field);
    const std::int64_t checked = verified.checked_points;
    const int rejected = verified.rejected;
    if (verified.found) {
      out.trajectory = std::move(verified.trajectory);
      out.feasible = true;
      out.status = "feasible";
      out.cost = verified.choice.cost;
      out.parameters = {verified.choice.w_x, verified.choice.w_y};
    }
    if (out.iterations == 0) out.iterations = problem.evaluations();
    out.message = std::string(ipopt_ ? "ipopt" : "slsqp") + " from " + std::to_string(starts_) +
                  " start(s): " + solver_messages;
    if (rejected > 0) out.message += "; " + std::to_string(rejected) + " candidate(s) failed the independent tube check";
    if (!out.feasible) answer_with_the_guidance(out, objective, request.guidance, nullptr);
    out.evaluations = objective.lookups() + checked;
    if (out.feasible && warm_start_)
      previous_ = std::array<double, 2>{out.parameters[0], out.parameters[1]};
    else
      previous_.reset();
    if (!std::isfinite(out.cost)) out.cost = 0.0;
    return out;
  }

 private:
  // MP-SVES's initial particle means: the centre, then starts - 1 on a circle, clamped.
  std::vector<std::array<double, 2>> starting_points(const std::array<double, 4>& b) const {
    std::array<double, 2> centre{1.0, 1.0};
    if (warm_start_ && previous_) centre = *previous_;
    std::vector<std::array<double, 2>> out;
    for (int p = 0; p < starts_; ++p) {
      std::array<double, 2> w = centre;
      if (p > 0) {
        const double angle = 2.0 * M_PI * (p - 1) / (starts_ - 1);
        w = {centre[0] + spread_ * std::cos(angle), centre[1] + spread_ * std::sin(angle)};
      }
      out.push_back({std::clamp(w[0], b[0], b[1]), std::clamp(w[1], b[2], b[3])});
    }
    return out;
  }

  std::string solve_ipopt(ScalingProblem& problem, const std::array<double, 4>& bounds,
                          const std::array<double, 2>& start, Refinement& out) {
    Ipopt::SmartPtr<ScalingTnlp> nlp = new ScalingTnlp(problem, bounds, start);
    const ipopt::SolveResult result = app_->solve(*nlp);
    out.iterations += result.iterations;
    return "status " + std::to_string(static_cast<int>(result.status)) + (result.time_limit ? " (time limit)" : "");
  }

  std::string solve_slsqp(ScalingProblem& problem, const std::array<double, 4>& bounds,
                          const std::array<double, 2>& start) const {
    nlopt::opt opt(nlopt::LD_SLSQP, 2);
    opt.set_lower_bounds({bounds[0], bounds[2]});
    opt.set_upper_bounds({bounds[1], bounds[3]});
    opt.set_min_objective(slsqp_objective, &problem);
    opt.add_inequality_mconstraint(slsqp_constraints, &problem,
                                   std::vector<double>(problem.constraints(), 1e-9));
    opt.set_maxeval(max_iterations_);
    if (max_time_ > 0) opt.set_maxtime(max_time_);
    opt.set_xtol_rel(tolerance_);
    std::vector<double> x{start[0], start[1]};
    double value = 0.0;
    try {
      return "result " + std::to_string(static_cast<int>(opt.optimize(x, value)));
    } catch (const std::exception& e) {
      return std::string("stopped: ") + e.what();  // roundoff, forced stop: the candidates stay
    }
  }

  ScalingObjectiveSettings objective_;
  ScalingWorkspace workspace_;
  bool ipopt_;
  int starts_;
  double spread_;
  int max_iterations_;
  double max_time_, tolerance_, step_;
  int keep_;
  bool warm_start_;
  double smoothing_;
  std::array<double, 4> bounds_{};
  std::optional<ipopt::Application> app_;
  std::optional<std::array<double, 2>> previous_;
};

}  // namespace
}  // namespace saferpath::refiner

SAFERPATH_REGISTER_PLUGIN(saferpath::refiner::ScalingNlpRefiner, "scaling_nlp",
                          "The MP-SVES objective J(W) and its tube constraints solved by a gradient NLP solver (Ipopt "
                          "or NLopt SLSQP), multi-started from MP-SVES's starting points")
