// `ipopt` refiner: the conventional-solver baseline of the paper's ablation — the safety
// constraints inside a control-horizon NLP solved with Ipopt (see safety_nlp.h). Its output is
// feasible only if Ipopt converged and an independent dense tube check passes.
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>

#include <cmath>
#include <mutex>

#include "objective_parameters.h"
#include "safety_nlp.h"
#include "saferpath/ipopt_lock.h"
#include "saferpath/plugin.h"
#include "saferpath/refiner.h"

namespace saferpath::refiner {
namespace {

class IpoptRefiner final : public Refiner {
 public:
  static ParameterSchema schema() {
    ParameterSchema s;
    s.add_double("threshold", -0.08, "Safety threshold delta: S(p) <= delta at every tube point").range(-1.0, 1.0);
    s.add_doubles("tracking_weights", {100.0, 100.0, 50.0}, "Q = diag(q_x, q_y, q_theta)").length(3, 3).at_least(0);
    s.add_double("safety_weight", 50.0, "lambda_s: weight of the summed tube scores").at_least(0);
    s.add_double("control_weight", 0.01, "Weight of |u|^2 (keeps the problem well posed)").at_least(0);
    s.add_int("max_iterations", 100, "Ipopt iteration limit per frame").range(1, 100000);
    s.add_double("max_cpu_time", 1.0, "Ipopt CPU-time limit per frame (when it binds, the answer depends on the machine's speed; ignored where the run's TimeLimits are budgets only)").unit("s").greater_than(0);
    s.add_double("tolerance", 1e-4, "Ipopt convergence tolerance").greater_than(0);
    s.add_bool("warm_start", true, "Start from the previous solution shifted by one step");
    add_tube_parameters(s);
    return s;
  }

  IpoptRefiner(const Parameters& p, const PluginContext& context)
      : robot_(*context.robot), logger_(context.logger), app_(IpoptApplicationFactory()) {
    const std::vector<double>& q = p.get_doubles("tracking_weights");
    settings_.q_x = q[0];
    settings_.q_y = q[1];
    settings_.q_theta = q[2];
    settings_.safety_weight = p.get_double("safety_weight");
    settings_.control_weight = p.get_double("control_weight");
    settings_.threshold = p.get_double("threshold");
    settings_.tube = tube_spec(p, robot_);
    settings_.v_min = robot_.min_linear_velocity;
    settings_.v_max = robot_.max_linear_velocity;
    settings_.w_max = robot_.max_angular_velocity;
    warm_start_ = p.get_bool("warm_start");
    Ipopt::OptionsList& o = *app_->Options();
    o.SetStringValue("sb", "yes");  // no banner on stdout
    o.SetIntegerValue("print_level", 0);
    o.SetStringValue("linear_solver", "mumps");
    o.SetStringValue("hessian_approximation", "limited-memory");
    o.SetIntegerValue("max_iter", static_cast<int>(p.get_int("max_iterations")));
    if (context.time_limits == TimeLimits::kEnforced) o.SetNumericValue("max_cpu_time", p.get_double("max_cpu_time"));
    o.SetNumericValue("tol", p.get_double("tolerance"));
    o.SetStringValue("mu_strategy", "adaptive");
    o.SetNumericValue("acceptable_tol", 1e-2);  // the score field is only piecewise smooth
    o.SetIntegerValue("acceptable_iter", 10);
    if (app_->Initialize("") != Ipopt::Solve_Succeeded)  // "": never read ./ipopt.opt
      throw std::runtime_error("Ipopt failed to initialise");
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
    const std::vector<double> start = initial_controls(guidance, horizon);
    Ipopt::SmartPtr<SafetyNlp> nlp = new SafetyNlp(guidance, request.field, settings_, start);
    Ipopt::ApplicationReturnStatus status;
    {
      const std::lock_guard<std::mutex> lock(ipopt_mutex());  // MUMPS is not thread-safe
      status = app_->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(nlp)));
    }
    out.evaluations = nlp->lookups();
    if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app_->Statistics(); Ipopt::IsValid(stats)) {
      out.iterations = stats->IterationCount();
      out.cost = stats->FinalObjective();
    }
    const bool converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
    // A limit stopped it: its last iterate counts only if it satisfies every constraint (and,
    // like any answer, the independent check below).
    const bool limited = status == Ipopt::Maximum_Iterations_Exceeded || status == Ipopt::Maximum_CpuTime_Exceeded;
    out.message = "ipopt status " + std::to_string(static_cast<int>(status));
    if (nlp->solution().size() != 2 * horizon) {
      previous_.clear();
      return out;
    }
    const std::vector<double>& u = nlp->solution();
    Trajectory solved = rollout_trajectory(guidance, u, horizon);
    out.parameters = u;
    const bool usable = converged || (limited && nlp->max_constraint() <= settings_.threshold);
    if (usable && solved.is_finite()) {
      const TubeCheck check = check_tube(solved, request.field, settings_.tube.width, settings_.threshold, 0.02, 5,
                                         settings_.tube.first_pose);
      out.evaluations += static_cast<std::int64_t>(check.points);
      if (check.safe) {
        out.trajectory = std::move(solved);
        out.feasible = true;
        out.status = "feasible";
        if (!converged) out.message += " (iteration or time limit; the last iterate is safe but not optimal)";
      } else {
        out.message += "; failed the independent tube check (max score " + std::to_string(check.max_score) + ")";
      }
    }
    if (!std::isfinite(out.cost)) out.cost = 0.0;
    previous_ = out.feasible ? u : std::vector<double>{};
    return out;
  }

 private:
  // Warm start (previous solution shifted by one step) or the controls that would reproduce the
  // guidance's own geometry, clamped to the bounds.
  std::vector<double> initial_controls(const Trajectory& g, std::size_t horizon) const {
    std::vector<double> u(2 * horizon);
    if (warm_start_ && previous_.size() >= 2) {
      for (std::size_t k = 0; k < horizon; ++k) {
        const std::size_t from = std::min(k + 1, previous_.size() / 2 - 1);
        u[2 * k] = previous_[2 * from];
        u[2 * k + 1] = previous_[2 * from + 1];
      }
    } else {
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
    }
    for (std::size_t k = 0; k < horizon; ++k) {
      u[2 * k] = std::clamp(u[2 * k], settings_.v_min, settings_.v_max);
      u[2 * k + 1] = std::clamp(u[2 * k + 1], -settings_.w_max, settings_.w_max);
    }
    return u;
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
  bool warm_start_ = true;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  std::vector<double> previous_;
};

}  // namespace
}  // namespace saferpath::refiner

SAFERPATH_REGISTER_PLUGIN(saferpath::refiner::IpoptRefiner, "ipopt",
                          "Baseline: the safety constraints in a control-horizon NLP solved with Ipopt (paper's ablation)")
