// `nlopt` refiner: the MP-SVES objective J(W) over W = diag(w_x, w_y), solved by a selectable
// NLopt algorithm instead of the Stein variational ES — the same problem, another solver.
//
//   cobyla    local, derivative-free; the tube constraint max S(p) - delta <= 0 as a constraint
//   isres     global evolutionary; the same constraint (seeded: nlopt::srand before each solve)
//   direct_l  global deterministic; DIRECT takes no constraints, so J's penalty term carries them
//   sbplx     local Nelder-Mead variant; penalty only
// The answer is the lowest-cost feasible W seen during the solve (NLopt's final point may be
// infeasible under a penalty), accepted only if the independent dense tube check passes.
#include <cmath>
#include <limits>
#include <optional>

#include <nlopt.hpp>

#include "objective_parameters.h"
#include "saferpath/plugin.h"
#include "saferpath/refiner.h"
#include "saferpath/solve_time_limit.h"
#include "saferpath/tube.h"
#include "scaling_objective.h"
#include "scaling_verification.h"

namespace saferpath::refiner {
namespace {

struct SolveState {
  ScalingObjective* objective = nullptr;
  double threshold = 0.0;
  double last_x[2] = {std::nan(""), std::nan("")};
  ScalingEvaluation last;
  std::optional<std::pair<std::array<double, 2>, double>> best_feasible;
  int evaluations = 0;

  const ScalingEvaluation& at(const std::vector<double>& x) {
    if (x[0] != last_x[0] || x[1] != last_x[1]) {
      last = objective->evaluate(x[0], x[1]);
      last_x[0] = x[0];
      last_x[1] = x[1];
      ++evaluations;
      if (last.feasible && std::isfinite(last.cost) && (!best_feasible || last.cost < best_feasible->second))
        best_feasible = std::make_pair(std::array<double, 2>{x[0], x[1]}, last.cost);
    }
    return last;
  }
};

double objective_callback(const std::vector<double>& x, std::vector<double>&, void* data) {
  const double c = static_cast<SolveState*>(data)->at(x).cost;
  return std::isfinite(c) ? c : 1e30;
}

double constraint_callback(const std::vector<double>& x, std::vector<double>&, void* data) {
  auto* s = static_cast<SolveState*>(data);
  return s->at(x).max_score - s->threshold;
}

class NloptRefiner final : public Refiner {
 public:
  static ParameterSchema schema() {
    ParameterSchema s;
    s.add_enum("algorithm", "cobyla", {"cobyla", "isres", "direct_l", "sbplx"}, "NLopt algorithm");
    s.add_int("max_evaluations", 1000, "Objective evaluations per frame").range(1, 1000000);
    add_solve_time_parameter(s, 0.05);
    s.add_double("xtol_rel", 1e-4, "Relative tolerance on W").greater_than(0);
    s.add_double("initial_step", 0.2, "Initial step of the local algorithms").greater_than(0);
    s.add_bool("warm_start", true, "Start from the previous frame's solution");
    s.add_bool("verify", true, "Accept a solution only if an independent dense tube check passes");
    s.append(scaling_objective_parameters().schema());
    return s;
  }

  NloptRefiner(const Parameters& p, const PluginContext& context)
      : objective_(scaling_objective_settings(p, *context.robot)),
        algorithm_(p.get_enum("algorithm")),
        max_evaluations_(static_cast<int>(p.get_int("max_evaluations"))),
        max_time_(solve_time_limit(p, context.time_limits)),
        xtol_(p.get_double("xtol_rel")),
        step_(p.get_double("initial_step")),
        bounds_(p.get_doubles("scale_bounds")),
        warm_start_(p.get_bool("warm_start")),
        verify_(p.get_bool("verify")),
        seed_(context.seed) {}  // scale_bounds: checked by the objective's schema

  void reset() override {
    previous_.reset();
    frames_ = 0;  // a reset episode draws the same ISRES seeds again
  }

  Refinement refine(const RefinementRequest& request) override {
    ScalingObjective objective(request.guidance, request.field, objective_);
    SolveState state;
    state.objective = &objective;
    state.threshold = objective_.threshold - objective_.search_margin;

    const bool constrained = algorithm_ == "cobyla" || algorithm_ == "isres";
    const nlopt::algorithm which = algorithm_ == "cobyla"  ? nlopt::LN_COBYLA
                                   : algorithm_ == "isres" ? nlopt::GN_ISRES
                                   : algorithm_ == "direct_l" ? nlopt::GN_DIRECT_L
                                                              : nlopt::LN_SBPLX;
    nlopt::opt opt(which, 2);
    opt.set_lower_bounds({bounds_[0], bounds_[2]});
    opt.set_upper_bounds({bounds_[1], bounds_[3]});
    opt.set_min_objective(objective_callback, &state);
    if (constrained) opt.add_inequality_constraint(constraint_callback, &state, 1e-9);
    opt.set_maxeval(max_evaluations_);
    if (max_time_ > 0) opt.set_maxtime(max_time_);
    opt.set_xtol_rel(xtol_);
    opt.set_initial_step(step_);
    if (algorithm_ == "isres") nlopt::srand(seed_ + frames_);  // NLopt's own generator, per solve

    std::vector<double> x{1.0, 1.0};
    if (warm_start_ && previous_) x = {(*previous_)[0], (*previous_)[1]};
    for (int i = 0; i < 2; ++i) x[i] = std::clamp(x[i], bounds_[2 * i], bounds_[2 * i + 1]);
    double value = 0.0;
    std::string solver_status = "ok";
    try {
      const nlopt::result r = opt.optimize(x, value);
      solver_status = "nlopt result " + std::to_string(static_cast<int>(r));
    } catch (const std::exception& e) {
      solver_status = std::string("nlopt stopped: ") + e.what();  // roundoff, forced stop: keep the best seen
    }
    ++frames_;

    Refinement out;
    out.trajectory = request.guidance;
    out.iterations = state.evaluations;
    out.cost = std::isfinite(value) ? value : 0.0;
    out.parameters = {x[0], x[1]};
    std::vector<ScalingChoice> choices;
    if (state.best_feasible) choices.push_back({state.best_feasible->first[0], state.best_feasible->first[1],
                                                state.best_feasible->second});
    VerifiedScaling verified = first_verified(objective, choices, request.field, verify_);
    const std::int64_t checked = verified.checked_points;
    if (verified.found) {
      out.trajectory = std::move(verified.trajectory);
      out.feasible = true;
      out.cost = verified.choice.cost;
      out.parameters = {verified.choice.w_x, verified.choice.w_y};
    }
    out.status = out.feasible ? "feasible" : "infeasible";
    out.message = algorithm_ + ": " + solver_status;
    if (!out.feasible) {
      const ScalingChoice best{x[0], x[1], std::isfinite(value) ? value : 0.0};
      answer_with_the_guidance(out, objective, request.guidance, &best);
    }
    out.evaluations = objective.lookups() + checked;
    if (out.feasible && warm_start_) previous_ = std::array<double, 2>{out.parameters[0], out.parameters[1]};
    if (!out.feasible) previous_.reset();
    return out;
  }

 private:
  ScalingObjectiveSettings objective_;
  std::string algorithm_;
  int max_evaluations_;
  double max_time_, xtol_, step_;
  std::vector<double> bounds_;
  bool warm_start_, verify_;
  std::uint64_t seed_;
  std::uint64_t frames_ = 0;
  std::optional<std::array<double, 2>> previous_;
};

}  // namespace
}  // namespace saferpath::refiner

SAFERPATH_REGISTER_PLUGIN(saferpath::refiner::NloptRefiner, "nlopt",
                          "The MP-SVES scaling objective solved by an NLopt algorithm (COBYLA, ISRES, DIRECT-L, Sbplx)")
