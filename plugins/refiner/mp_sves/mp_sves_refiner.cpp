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
#include "sves_parameters.h"

namespace saferpath::refiner {
namespace {

class MpSvesRefiner final : public Refiner {
 public:
  static ParameterSchema schema() {
    ParameterSchema s = sves_parameters().schema();
    s.append(scaling_objective_parameters().schema());
    return s;
  }

  MpSvesRefiner(const Parameters& p, const PluginContext& context)
      : objective_(scaling_objective_settings(p, *context.robot)),
        optimizer_(sves_settings(p), context.seed),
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
      if (!verify_) {
        const ScalingObjectiveSettings& settings = objective.settings();
        out.unchecked_claim = FeasibilityCheck{settings.threshold, settings.tube.width, settings.tube.first_pose};
      }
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
