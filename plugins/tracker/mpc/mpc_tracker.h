#pragma once
// `mpc` tracker: the paper's model-predictive controller (unicycle, single shooting with
// analytic derivatives, NLopt SLSQP or Ipopt), see docs/algorithms.md "`mpc` tracker".

#include <memory>
#include <vector>

#include "mpc_settings.h"
#include "mpc_solver.h"
#include "saferpath/logger.h"
#include "saferpath/plugin_context.h"
#include "saferpath/tracker.h"

namespace saferpath::mpc {

// Each tick: expresses the reference in the robot frame at `state` (x0 = 0), resamples it at
// reference_speed * dt along its arc length from the point nearest the robot, solves the MPC
// from the shifted previous solution (warm start), and returns the first control and the
// predicted odom poses x_0..x_K. On any failure (non-finite input, solver error, non-finite
// result, exception) it returns ok = false, a command decelerating toward stop within the
// acceleration limits, and a status naming the cause; the warm start is then cleared.
// Thread-safety: one thread at a time (keeps the warm start and the solver).
class MpcTracker final : public Tracker {
 public:
  static ParameterSchema schema() { return mpc_schema(); }
  MpcTracker(const Parameters& parameters, const PluginContext& context);

  TrackerOutput track(const Trajectory& reference, const RobotState& state) override;
  // Forgets the warm start.
  void reset() override;

 private:
  TrackerOutput solve(const Trajectory& reference, const RobotState& state);
  TrackerOutput fail(const RobotState& state, const std::string& cause);

  MpcSettings settings_;
  RobotDescription limits_;
  Logger logger_;
  std::unique_ptr<MpcSolver> solver_;
  std::vector<double> previous_solution_;  // empty: cold start
  std::vector<Pose2> local_;               // scratch: the reference in the robot frame
};

}  // namespace saferpath::mpc
