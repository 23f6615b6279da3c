// `ipopt` refiner: the conventional-solver baseline of the paper's ablation — the safety
// constraints inside a control-horizon NLP solved with Ipopt (see safety_nlp.h). Its output is
// feasible only if Ipopt converged and an independent dense tube check passes.

#include <cmath>
#include <optional>
#include <sstream>

#include "objective_parameters.h"
#include "ipopt_parameters.h"
#include "quiet_ipopt.h"
#include "safety_nlp.h"
#include "smoothed_score_field.h"
#include "saferpath/plugin.h"
#include "saferpath/refiner.h"
#include "saferpath/solve_time_limit.h"

namespace saferpath::refiner {
namespace {

class IpoptRefiner final : public Refiner {
 public:
  static ParameterSchema schema() { return ipopt_parameters().schema(); }

  IpoptRefiner(const Parameters& p, const PluginContext& context)
      : robot_(*context.robot), logger_(context.logger), settings_(safety_nlp_settings(p, *context.robot)) {
    smoothing_ = p.get_double("field_smoothing");
    min_forward_ = minimum_forward_length(p, robot_);
    const std::string& start = p.get_enum("start");
    start_guidance_ = start != "stop";
    start_stop_ = start != "guidance";
    warm_start_ = p.get_bool("warm_start");
    ipopt::Setup setup;
    setup.max_iterations = static_cast<int>(p.get_int("max_iterations"));
    setup.tolerance = p.get_double("tolerance");
    setup.max_solve_time = solve_time_limit(p, context.time_limits);
    setup.adaptive_barrier = true;
    setup.acceptable_tolerance = 1e-2;  // the score field is only piecewise smooth
    setup.acceptable_iterations = 10;
    app_.emplace(setup);
  }

  void reset() override { previous_.clear(); }

  Refinement refine(const RefinementRequest& request) override {
    const Trajectory& guidance = request.guidance;
    Refinement out;
    out.trajectory = guidance;
    out.status = "infeasible";
    if (guidance.size() < 2) {
      out.message = "guidance has fewer than 2 poses";
      return out;
    }
    const std::size_t horizon = guidance.size() - 1;
    // The forward reach demanded: min_forward_length, or the guidance's own when that is less.
    double reach = 0.0;
    for (const Pose2& q : guidance.poses) reach = std::max(reach, q.x);
    SafetyNlpSettings settings = settings_;
    settings.min_forward = min_forward_ > 0.0 ? std::min(min_forward_, reach) : 0.0;
    // Starting points, tried in turn until one gives a verified answer.
    std::vector<std::vector<double>> starts;
    if (warm_start_ && previous_.size() >= 2) starts.push_back(shifted_previous(horizon));
    if (start_guidance_) starts.push_back(guidance_controls(guidance, horizon));
    if (start_stop_) starts.push_back(std::vector<double>(2 * horizon, 0.0));
    out.message = "";
    for (const std::vector<double>& start : starts) {
      if (solve_from(request, settings, start, horizon, out)) break;
    }
    if (!std::isfinite(out.cost)) out.cost = 0.0;
    if (!out.feasible) {
      // The answer is the guidance, which no control sequence here stands for (refinement.h):
      // the last solve's objective goes into the message, not into `cost`.
      std::ostringstream m;
      m << "; last objective " << out.cost;
      out.message += m.str();
      out.cost = 0.0;
      out.parameters.clear();
      previous_.clear();
    }
    return out;
  }

 private:
  // One Ipopt solve from `start`; true (and `out` filled as feasible) when its final point or
  // one of its kept feasible points passes the independent checks.
  bool solve_from(const RefinementRequest& request, const SafetyNlpSettings& settings, const std::vector<double>& start,
                  std::size_t horizon, Refinement& out) {
    const Trajectory& guidance = request.guidance;
    std::optional<SmoothedScoreField> smoothed;
    if (smoothing_ > 0) smoothed.emplace(request.field, smoothing_);
    const ScoreField& seen = smoothed ? static_cast<const ScoreField&>(*smoothed) : request.field;
    Ipopt::SmartPtr<SafetyNlp> nlp = new SafetyNlp(guidance, seen, settings, start);
    const ipopt::SolveResult solved_by = app_->solve(*nlp);
    out.evaluations += nlp->lookups();
    out.iterations += solved_by.iterations;
    if (solved_by.has_statistics) out.cost = solved_by.final_objective;
    const bool converged = solved_by.converged();
    if (!out.message.empty()) out.message += "; ";
    out.message += "ipopt status " + std::to_string(static_cast<int>(solved_by.status));
    if (solved_by.time_limit) out.message += " (time limit)";
    // Candidates in order: the final point when it converged (a limit's last iterate only if it
    // met every tube constraint), then the kept points.
    std::vector<std::vector<double>> candidates;
    const bool limited = solved_by.limit_reached();
    const bool final_usable =
        converged || (limited && nlp->max_constraint() <= settings.threshold - settings.search_margin);
    if (final_usable && nlp->solution().size() == 2 * horizon) candidates.push_back(nlp->solution());
    for (const SafetyNlpCandidate& c : nlp->feasible_candidates()) candidates.push_back(c.controls);
    int rejected = 0;
    for (const std::vector<double>& u : candidates) {
      Trajectory solved = rollout_trajectory(guidance, u, horizon);
      if (!solved.is_finite()) continue;
      if (settings.min_forward > 0 && solved.poses.back().x < settings.min_forward - 1e-9) {
        ++rejected;
        continue;
      }
      const TubeCheck check = verify_feasibility(
          solved, request.field, FeasibilityCheck{settings.threshold, settings.tube.width, settings.tube.first_pose});
      out.evaluations += static_cast<std::int64_t>(check.points);
      if (!check.safe) {
        ++rejected;
        continue;
      }
      out.trajectory = std::move(solved);
      out.parameters = u;
      out.feasible = true;
      out.status = "feasible";
      if (!converged) out.message += " (stopped at a limit; a safe evaluated point, not the optimum)";
      previous_ = u;
      return true;
    }
    if (rejected > 0) out.message += "; " + std::to_string(rejected) + " candidate(s) failed the independent checks";
    return false;
  }

  // The previous solution shifted by one step (its last control repeated), clamped.
  std::vector<double> shifted_previous(std::size_t horizon) const {
    std::vector<double> u(2 * horizon);
    for (std::size_t k = 0; k < horizon; ++k) {
      const std::size_t from = std::min(k + 1, previous_.size() / 2 - 1);
      u[2 * k] = previous_[2 * from];
      u[2 * k + 1] = previous_[2 * from + 1];
    }
    return clamped(u, horizon);
  }

  std::vector<double> clamped(std::vector<double> u, std::size_t horizon) const {
    for (std::size_t k = 0; k < horizon; ++k) {
      u[2 * k] = std::clamp(u[2 * k], settings_.v_min, settings_.v_max);
      u[2 * k + 1] = std::clamp(u[2 * k + 1], -settings_.w_max, settings_.w_max);
    }
    return u;
  }

  // The controls that would reproduce the guidance's own geometry, clamped to the bounds.
  std::vector<double> guidance_controls(const Trajectory& g, std::size_t horizon) const {
    std::vector<double> u(2 * horizon);
    // Euler unicycle: step k moves along heading theta_k, then turns by w_k dt. To follow
    // segment k, v_k = |segment k| / dt and w_k turns onto segment k+1 (the last one onto the
    // final reference heading).
    std::vector<double> direction(horizon);
    for (std::size_t k = 0; k < horizon; ++k) {
      const double dx = g.poses[k + 1].x - g.poses[k].x, dy = g.poses[k + 1].y - g.poses[k].y;
      direction[k] = std::hypot(dx, dy) > 1e-9 ? std::atan2(dy, dx) : (k ? direction[k - 1] : g.poses[0].theta);
      u[2 * k] = std::hypot(dx, dy) / g.dt;
    }
    for (std::size_t k = 0; k < horizon; ++k) {
      const double next = k + 1 < horizon ? direction[k + 1] : g.poses[horizon].theta;
      u[2 * k + 1] = wrap_angle(next - direction[k]) / g.dt;
    }
    return clamped(u, horizon);
  }

  static Trajectory rollout_trajectory(const Trajectory& g, const std::vector<double>& u, std::size_t horizon) {
    ControlRollout r;
    r.compute(g.poses[0], u.data(), horizon, g.dt);
    Trajectory t = g;
    for (std::size_t k = 0; k <= horizon; ++k) {
      t.poses[k] = r.state(k);
      t.poses[k].theta = wrap_angle(t.poses[k].theta);
    }
    return t;
  }

  RobotDescription robot_;
  Logger logger_;
  SafetyNlpSettings settings_;
  double min_forward_ = 0.0;
  double smoothing_ = 0.0;
  bool start_guidance_ = true, start_stop_ = true;
  bool warm_start_ = true;
  std::optional<ipopt::Application> app_;
  std::vector<double> previous_;
};

}  // namespace
}  // namespace saferpath::refiner

SAFERPATH_REGISTER_PLUGIN(saferpath::refiner::IpoptRefiner, "ipopt",
                          "Baseline: the safety constraints in a control-horizon NLP solved with Ipopt (paper's ablation)")
