#include "mpc_tracker.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>

#include "control_bounds.h"
#include "reference_resampler.h"
#include "saferpath/plugin.h"
#include "saferpath/unicycle.h"

namespace saferpath::mpc {
namespace {

bool all_finite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double x) { return std::isfinite(x); });
}

// The previous solution shifted by one step (last control repeated), or the measured velocity
// held over the horizon when there is none; clamped into the bounds.
std::vector<double> initial_guess(const std::vector<double>& previous, const RobotState& state,
                                  const MpcProblem& problem) {
  const int K = problem.horizon;
  std::vector<double> u(static_cast<std::size_t>(2 * K));
  for (int k = 0; k < K; ++k) {
    if (previous.size() == u.size()) {
      const int from = std::min(k + 1, K - 1);
      u[2 * k] = previous[2 * from];
      u[2 * k + 1] = previous[2 * from + 1];
    } else {
      u[2 * k] = state.v;
      u[2 * k + 1] = state.omega;
    }
  }
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = std::clamp(u[i], problem.lower[i], problem.upper[i]);
  return u;
}

// reference.to_robot(robot_pose).poses into `out`. Pose2::compose() evaluates cos and sin of
// the same angle for every pose; here they are evaluated once, so the values are identical.
void to_robot_frame(const Trajectory& reference, const Pose2& robot_pose, std::vector<Pose2>& out) {
  const Pose2 inverse = robot_pose.inverse();
  const Pose2& capture = reference.capture_pose;
  const bool odom = reference.frame == Frame::kOdom;
  const double ci = std::cos(inverse.theta), si = std::sin(inverse.theta);
  const double cc = odom ? 1.0 : std::cos(capture.theta), sc = odom ? 0.0 : std::sin(capture.theta);
  out.resize(reference.poses.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Pose2& p = reference.poses[i];
    const Pose2 q = odom ? p
                         : Pose2{capture.x + cc * p.x - sc * p.y, capture.y + sc * p.x + cc * p.y,
                                 wrap_angle(capture.theta + p.theta)};
    out[i] = {inverse.x + ci * q.x - si * q.y, inverse.y + si * q.x + ci * q.y, wrap_angle(inverse.theta + q.theta)};
  }
}

std::unique_ptr<MpcSolver> make_solver(const MpcSettings& s) {
  switch (s.backend) {
    case Backend::kSlsqp: return make_slsqp_solver(s.limits);
    case Backend::kIpoptExact: return make_ipopt_solver(s.limits, true);
    case Backend::kIpoptLimitedMemory: return make_ipopt_solver(s.limits, false);
  }
  return make_slsqp_solver(s.limits);
}

}  // namespace

MpcTracker::MpcTracker(const Parameters& parameters, const PluginContext& context)
    : settings_(read_mpc_settings(parameters, *context.robot, context.time_limits)),
      limits_(settings_.limits_as_robot(*context.robot)),
      logger_(context.logger),
      solver_(make_solver(settings_)) {}

void MpcTracker::reset() { previous_solution_.clear(); }

TrackerOutput MpcTracker::track(const Trajectory& reference, const RobotState& state) {
  try {
    return solve(reference, state);
  } catch (const std::exception& e) {
    return fail(state, std::string("exception: ") + e.what());
  } catch (...) {
    return fail(state, "exception: unknown");
  }
}

TrackerOutput MpcTracker::solve(const Trajectory& reference, const RobotState& state) {
  if (!state.is_finite()) return fail(state, "non-finite robot state");
  if (reference.empty()) return fail(state, "empty reference");
  if (!reference.is_finite()) return fail(state, "non-finite reference");
  if (reference.frame != Frame::kOdom)
    return fail(state, std::string("reference in the ") + to_string(reference.frame) +
                           " frame: a tracker takes odom-frame references (tracker.h; Trajectory::to_odom())");

  // One frame: the robot frame at the current state, so x_0 = (0, 0, 0).
  to_robot_frame(reference, state.pose, local_);
  MpcProblem problem;
  problem.horizon = settings_.horizon;
  problem.dt = settings_.dt;
  problem.weights = settings_.weights;
  problem.previous_control = {state.v, state.omega};
  problem.reference =
      resample_from_nearest(local_, {0.0, 0.0}, settings_.reference_speed * settings_.dt, settings_.horizon + 1).poses;
  control_bounds(settings_, state.v, state.omega, problem.lower, problem.upper);
  if (!problem.is_consistent()) return fail(state, "inconsistent problem");

  std::vector<double> u =
      initial_guess(settings_.warm_start ? previous_solution_ : std::vector<double>{}, state, problem);
  const SolveReport report = solver_->solve(problem, u);
  if (report.outcome == SolveOutcome::kFailed) return fail(state, "solver failed: " + report.backend + ": " + report.message);
  if (report.outcome == SolveOutcome::kLimitReached && !settings_.accept_limit_reached) {
    return fail(state, "solver stopped: " + report.backend + ": " + report.message);
  }
  if (!all_finite(u) || !std::isfinite(report.cost)) return fail(state, "non-finite solution from " + report.backend);
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = std::clamp(u[i], problem.lower[i], problem.upper[i]);

  TrackerOutput out;
  out.command = {u[0], u[1]};
  const std::vector<Pose2> predicted = rollout(problem, u.data());
  out.predicted.reserve(predicted.size());
  for (const Pose2& x : predicted) out.predicted.push_back(state.pose.compose(x));
  std::ostringstream status;
  status << "ok (" << report.backend << ", " << report.message << ", " << report.iterations << " iterations)";
  out.status = status.str();
  previous_solution_ = std::move(u);
  return out;
}

TrackerOutput MpcTracker::fail(const RobotState& state, const std::string& cause) {
  previous_solution_.clear();
  TrackerOutput out;
  out.ok = false;
  out.status = cause;
  if (std::isfinite(state.v) && std::isfinite(state.omega)) {
    out.command = limit_command(state, Command::stop(), limits_, settings_.dt);
  }
  if (!out.command.is_finite()) out.command = Command::stop();
  logger_.warn("mpc: ", cause, "; decelerating to (", out.command.v, ", ", out.command.omega, ")");
  return out;
}

}  // namespace saferpath::mpc

SAFERPATH_REGISTER_PLUGIN(saferpath::mpc::MpcTracker, "mpc",
                          "Model-predictive unicycle tracker (single shooting, NLopt SLSQP or Ipopt)")
