#pragma once
// The `mpc` tracker's parameters: schema, and the validated values combined with the robot's
// limits.

#include <string>

#include "mpc_solver.h"
#include "saferpath/parameters.h"
#include "saferpath/plugin_context.h"
#include "saferpath/robot_description.h"
#include "unicycle_shooting.h"

namespace saferpath::mpc {

// Which back end solves the MPC problem.
enum class Backend { kSlsqp, kIpoptExact, kIpoptLimitedMemory };

// Everything the tracker needs, in SI units, limits already intersected with the robot's.
// No defaults here: mpc_schema() holds the only ones and read_mpc_settings() sets every field.
struct MpcSettings {
  int horizon{};                      // K
  double dt{};                        // s
  MpcWeights weights;
  double max_v{}, min_v{};            // m/s, effective (the tighter of robot and parameter)
  double max_omega{};                 // rad/s, effective
  bool acceleration_bounds{};         // bound u_k by the measured velocity +- a (k+1) dt
  double max_linear_acceleration{};   // m/s^2, effective
  double max_angular_acceleration{};  // rad/s^2, effective
  double reference_speed{};           // m/s along the reference's arc length
  Backend backend = Backend::kSlsqp;
  SolverLimits limits;
  bool warm_start{};
  bool accept_limit_reached{};        // use the last iterate when a limit stops the solver

  // The robot limits the fallback command obeys (velocities and accelerations above).
  RobotDescription limits_as_robot(const RobotDescription& robot) const;
};

// The schema of the `mpc` tracker (every constant, with units, bounds and description).
ParameterSchema mpc_schema();

// Reads validated parameters and intersects the limits with `robot`'s. Throws ConfigError
// (via Parameters::fail) for combinations the schema cannot check (e.g. min_v > max_v).
// With TimeLimits::kBudgetsOnly the solver time limit is 0 (none): iterations alone end a solve.
MpcSettings read_mpc_settings(const Parameters& p, const RobotDescription& robot,
                              TimeLimits time_limits = TimeLimits::kEnforced);

// "slsqp", "ipopt-exact", "ipopt-lbfgs".
const char* to_string(Backend backend);

}  // namespace saferpath::mpc
