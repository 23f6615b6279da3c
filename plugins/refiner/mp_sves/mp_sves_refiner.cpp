// `mp_sves` refiner: the paper's MP-SVES (Algorithm 1) over the anisotropic scaling
// W = diag(w_x, w_y) of the guidance in the robot frame at capture. See docs/algorithms.md.
#include <cmath>
#include <vector>

#include "objective_parameters.h"
#include "saferpath/plugin.h"
#include "saferpath/refiner.h"
#include "saferpath/tube.h"
#include "scaling_objective.h"
#include "scaling_verification.h"
#include "sves_optimizer.h"

namespace saferpath::refiner {
namespace {

class MpSvesRefiner final : public Refiner {
 public:
  static ParameterSchema schema() {
    ParameterSchema s;
    s.add_int("particles", 4, "P: search distributions (particles)").range(1, 64);
    s.add_int("samples", 32, "m: samples per particle per iteration").range(2, 10000);
    s.add_int("iterations", 10, "N: iterations per frame").range(1, 1000);
    s.add_double("step", 0.7, "eta: step size of the mean and covariance updates").greater_than(0).at_most(2);
    s.add_double("kernel_weight", 0.2, "gamma: weight of the Stein (RBF kernel) repulsion between particle means").at_least(0);
    s.add_double("bandwidth", 0.0, "sigma of the RBF kernel; 0 = median heuristic").at_least(0);
    s.add_enum("temperature", "adaptive", {"adaptive", "fixed"},
               "Softmax temperature: adaptive = max(min_temperature, range(J) / temperature_divisor), or fixed");
    s.add_double("temperature_value", 1.0, "The fixed temperature (paper: 1)").greater_than(0);
    s.add_double("min_temperature", 0.02, "Lower bound of the adaptive temperature").greater_than(0);
    s.add_double("temperature_divisor", 10.0, "Divisor of the cost range in the adaptive temperature").greater_than(0);
    s.add_double("initial_std", 0.2, "Initial standard deviation of w_x and w_y (official SIGMA_XY)").greater_than(0);
    s.add_double("initial_spread", 0.3, "Distance of particles 2..P from the start on a circle").at_least(0);
    s.add_double("min_variance", 1e-6, "Lower bound of the covariance eigenvalues").greater_than(0);
    s.add_double("max_variance", 1.0, "Upper bound of the covariance eigenvalues").greater_than(0);
    s.add_enum("best_over", "all_iterations", {"all_iterations", "last_iteration"},
               "Which samples the best feasible one is chosen from (official: last_iteration)");
    s.add_bool("evaluate_means", true, "Also evaluate each particle's starting mean (W = I when not warm-started)");
    s.add_bool("warm_start", true, "Start from the previous frame's solution (official: false)");
    s.add_bool("verify", true, "Accept a solution only if an independent dense tube check passes");
    s.add_int("verify_candidates", 8, "Best feasible candidates tried in order by the check").range(1, 1000);
    add_scaling_objective_parameters(s);
    s.add_check([](const Parameters& p) {
      if (p.get_double("min_variance") >= p.get_double("max_variance"))
        p.fail("min_variance", "must be below max_variance");
    });
    return s;
  }

  MpSvesRefiner(const Parameters& p, const PluginContext& context)
      : objective_(scaling_objective_settings(p, *context.robot)),
        optimizer_(settings_from(p), context.seed),
        seed_(context.seed),
        warm_start_(p.get_bool("warm_start")),
        verify_(p.get_bool("verify")),
        logger_(context.logger) {
  }

  void reset() override {
    previous_.reset();
    optimizer_.reseed(seed_);
  }

  Refinement refine(const RefinementRequest& request) override {
    ScalingObjective objective(request.guidance, request.field, objective_, &workspace_);
    const Eigen::Vector2d start = warm_start_ && previous_ ? *previous_ : Eigen::Vector2d(1.0, 1.0);
    static_assert(sizeof(Eigen::Vector2d) == 2 * sizeof(double), "decision values are read as (w_x, w_y) pairs");
    const SvesResult r = optimizer_.minimize_batch(
        [&](const Eigen::Vector2d* w, std::size_t count, SvesEvaluation* out) {
          if (evaluations_.size() < count) evaluations_.resize(count);
          objective.evaluate(w->data(), count, evaluations_.data());
          for (std::size_t i = 0; i < count; ++i) out[i] = {evaluations_[i].cost, evaluations_[i].feasible};
        },
        start);

    Refinement out;
    out.iterations = r.iterations;
    out.trajectory = request.guidance;
    out.parameters = {r.best.x(), r.best.y()};
    out.cost = r.cost;
    std::vector<ScalingChoice> choices;
    for (const SvesCandidate& c : r.feasible_candidates) choices.push_back({c.w.x(), c.w.y(), c.cost});
    VerifiedScaling verified = first_verified(objective, choices, request.field, verify_);
    const std::int64_t checked = verified.checked_points;
    const int rejected = verified.rejected;
    if (verified.found) {
      out.trajectory = std::move(verified.trajectory);
      out.feasible = true;
      out.cost = verified.choice.cost;
      out.parameters = {verified.choice.w_x, verified.choice.w_y};
    }
    if (out.feasible) {
      out.status = "feasible";
      if (warm_start_) previous_ = Eigen::Vector2d(out.parameters[0], out.parameters[1]);
    } else {
      out.status = "infeasible";
      out.message = r.feasible_candidates.empty()
                        ? "no sample satisfied the tube constraint"
                        : std::to_string(rejected) + " feasible sample(s) failed the independent tube check";
      const ScalingChoice best{r.best.x(), r.best.y(), r.cost};
      answer_with_the_guidance(out, objective, request.guidance, &best);
      previous_.reset();
    }
    out.evaluations = objective.lookups() + checked;
    if (rejected > 0) logger_.debug(rejected, " candidate(s) failed the independent tube check");
    return out;
  }

 private:
  static SvesSettings settings_from(const Parameters& p) {
    SvesSettings s;
    s.particles = static_cast<int>(p.get_int("particles"));
    s.samples = static_cast<int>(p.get_int("samples"));
    s.iterations = static_cast<int>(p.get_int("iterations"));
    s.step = p.get_double("step");
    s.kernel_weight = p.get_double("kernel_weight");
    s.bandwidth = p.get_double("bandwidth");
    s.adaptive_temperature = p.get_enum("temperature") == "adaptive";
    s.temperature = p.get_double("temperature_value");
    s.min_temperature = p.get_double("min_temperature");
    s.temperature_divisor = p.get_double("temperature_divisor");
    s.initial_std = p.get_double("initial_std");
    s.initial_spread = p.get_double("initial_spread");
    s.min_variance = p.get_double("min_variance");
    s.max_variance = p.get_double("max_variance");
    const std::vector<double>& b = p.get_doubles("scale_bounds");
    s.lower = {b[0], b[2]};
    s.upper = {b[1], b[3]};
    s.best_over_all_iterations = p.get_enum("best_over") == "all_iterations";
    s.evaluate_means = p.get_bool("evaluate_means");
    s.keep_feasible = static_cast<int>(p.get_int("verify_candidates"));
    return s;
  }

  ScalingObjectiveSettings objective_;
  ScalingWorkspace workspace_;  // the objective's buffers, kept between solves
  std::vector<ScalingEvaluation> evaluations_;
  SvesOptimizer optimizer_;
  std::uint64_t seed_;
  bool warm_start_;
  bool verify_;
  Logger logger_;
  std::optional<Eigen::Vector2d> previous_;
};

}  // namespace
}  // namespace saferpath::refiner

SAFERPATH_REGISTER_PLUGIN(saferpath::refiner::MpSvesRefiner, "mp_sves",
                          "MP-SVES: Stein variational ES over the anisotropic scaling of the guidance (paper Algorithm 1)")
