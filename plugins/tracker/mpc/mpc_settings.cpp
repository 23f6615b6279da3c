#include "mpc_settings.h"

#include <algorithm>

#include "saferpath/solve_time_limit.h"

namespace saferpath::mpc {
namespace {

template <std::size_t N>
std::array<double, N> to_array(const std::vector<double>& v) {
  std::array<double, N> a{};
  std::copy_n(v.begin(), N, a.begin());
  return a;
}

}  // namespace

ParameterSchema mpc_schema() {
  ParameterSchema s;
  s.add_enum("backend", "slsqp", {"slsqp", "ipopt"}, "Solver: NLopt SLSQP, or Ipopt (MUMPS) with analytic derivatives");
  s.add_enum("ipopt_hessian", "exact", {"exact", "limited-memory"},
             "Ipopt only: exact analytic Hessian, or limited-memory BFGS");
  s.add_int("horizon", 10, "Prediction horizon K (steps); the problem has 2K controls").range(1, 100);
  s.add_double("dt", 0.1, "Step of the unicycle model and of the reference resampling").unit("s").greater_than(0).at_most(2.0);
  s.add_doubles("q", {20.0, 40.0, 20.0}, "Stage state weight Q = diag(x, y, theta), robot frame at the current state")
      .unit("1/m^2, 1/m^2, 1/rad^2").at_least(0).length(3, 3);
  s.add_doubles("q_terminal", {20.0, 40.0, 20.0}, "Terminal state weight Q_f = diag(x, y, theta) on x_K")
      .unit("1/m^2, 1/m^2, 1/rad^2").at_least(0).length(3, 3);
  s.add_doubles("r", {2.0, 2.0}, "Control weight R = diag(v, omega)").unit("s^2/m^2, s^2/rad^2").at_least(0).length(2, 2);
  s.add_doubles("r_rate", {2.0, 2.0}, "Control-rate weight on u_k - u_(k-1), u_(-1) = measured velocity")
      .unit("s^2/m^2, s^2/rad^2").at_least(0).length(2, 2);
  s.add_optional(ParamType::kDouble, "max_linear_velocity", "Upper bound on v; the robot's if absent, never looser than the robot's")
      .unit("m/s").greater_than(0);
  s.add_optional(ParamType::kDouble, "min_linear_velocity", "Lower bound on v (< 0 allows reversing); the robot's if absent, never looser")
      .unit("m/s");
  s.add_optional(ParamType::kDouble, "max_angular_velocity", "Bound on |omega|; the robot's if absent, never looser")
      .unit("rad/s").greater_than(0);
  s.add_bool("acceleration_bounds", true,
             "Bound u_k within (k+1) dt times the acceleration limit of the measured velocity");
  s.add_optional(ParamType::kDouble, "max_linear_acceleration", "Linear acceleration limit; the robot's if absent, never looser")
      .unit("m/s^2").greater_than(0);
  s.add_optional(ParamType::kDouble, "max_angular_acceleration", "Angular acceleration limit; the robot's if absent, never looser")
      .unit("rad/s^2").greater_than(0);
  s.add_optional(ParamType::kDouble, "reference_speed", "Speed along the trajectory's arc length at which the reference is resampled; "
               "the effective max_linear_velocity if absent (capped by it)")
      .unit("m/s").greater_than(0);
  s.add_int("max_iterations", 100, "Solver iteration limit (SLSQP: cost evaluations; Ipopt: iterations)").at_least(1);
  add_solve_time_parameter(s, 0.05);
  s.add_double("tolerance", 1e-6, "SLSQP: relative cost tolerance; Ipopt: `tol` on the scaled NLP error").greater_than(0);
  s.add_bool("warm_start", true, "Start from the previous solution shifted by one step (reset() clears it)");
  s.add_bool("accept_limit_reached", true,
             "Use the last iterate when an iteration or time limit stops the solver (false: treat it as a failure)");
  return s;
}

MpcSettings read_mpc_settings(const Parameters& p, const RobotDescription& robot, TimeLimits time_limits) {
  MpcSettings s;
  s.horizon = static_cast<int>(p.get_int("horizon"));
  s.dt = p.get_double("dt");
  s.weights.q = to_array<3>(p.get_doubles("q"));
  s.weights.q_terminal = to_array<3>(p.get_doubles("q_terminal"));
  s.weights.r = to_array<2>(p.get_doubles("r"));
  s.weights.r_rate = to_array<2>(p.get_doubles("r_rate"));
  auto tighter_max = [&](const char* name, double robot_value) {
    return p.has(name) ? std::min(p.get_double(name), robot_value) : robot_value;
  };
  s.max_v = tighter_max("max_linear_velocity", robot.max_linear_velocity);
  s.min_v = p.has("min_linear_velocity") ? std::max(p.get_double("min_linear_velocity"), robot.min_linear_velocity)
                                         : robot.min_linear_velocity;
  if (s.min_v > s.max_v) p.fail("min_linear_velocity", "must not exceed the effective max_linear_velocity");
  s.max_omega = tighter_max("max_angular_velocity", robot.max_angular_velocity);
  s.acceleration_bounds = p.get_bool("acceleration_bounds");
  s.max_linear_acceleration = tighter_max("max_linear_acceleration", robot.max_linear_acceleration);
  s.max_angular_acceleration = tighter_max("max_angular_acceleration", robot.max_angular_acceleration);
  s.reference_speed = p.has("reference_speed") ? std::min(p.get_double("reference_speed"), s.max_v) : s.max_v;
  if (p.get_enum("backend") == "slsqp") {
    s.backend = Backend::kSlsqp;
  } else {
    s.backend = p.get_enum("ipopt_hessian") == "exact" ? Backend::kIpoptExact : Backend::kIpoptLimitedMemory;
  }
  s.limits.max_iterations = static_cast<int>(p.get_int("max_iterations"));
  s.limits.max_solve_time = solve_time_limit(p, time_limits);
  s.limits.tolerance = p.get_double("tolerance");
  s.warm_start = p.get_bool("warm_start");
  s.accept_limit_reached = p.get_bool("accept_limit_reached");
  return s;
}

RobotDescription MpcSettings::limits_as_robot(const RobotDescription& robot) const {
  RobotDescription r = robot;
  r.max_linear_velocity = max_v;
  r.min_linear_velocity = min_v;
  r.max_angular_velocity = max_omega;
  r.max_linear_acceleration = max_linear_acceleration;
  r.max_angular_acceleration = max_angular_acceleration;
  return r;
}

const char* to_string(Backend backend) {
  switch (backend) {
    case Backend::kSlsqp: return "slsqp";
    case Backend::kIpoptExact: return "ipopt-exact";
    case Backend::kIpoptLimitedMemory: return "ipopt-lbfgs";
  }
  return "unknown";
}

}  // namespace saferpath::mpc
