#include "saferpath/unicycle.h"

#include <algorithm>
#include <cmath>

namespace saferpath {

Command limit_command(const RobotState& state, const Command& command, const RobotDescription& robot, double dt) {
  const double dv = robot.max_linear_acceleration * dt;
  const double dw = robot.max_angular_acceleration * dt;
  const double v_target = std::clamp(command.v, robot.min_linear_velocity, robot.max_linear_velocity);
  const double w_target = std::clamp(command.omega, -robot.max_angular_velocity, robot.max_angular_velocity);
  return {std::clamp(v_target, state.v - dv, state.v + dv), std::clamp(w_target, state.omega - dw, state.omega + dw)};
}

Pose2 integrate_unicycle(const Pose2& pose, double v, double omega, double dt) {
  const double dtheta = omega * dt;
  if (std::abs(dtheta) < 1e-9) {
    // Second-order expansion of the arc avoids dividing by a vanishing omega.
    const double mid = pose.theta + 0.5 * dtheta;
    return {pose.x + v * dt * std::cos(mid), pose.y + v * dt * std::sin(mid), wrap_angle(pose.theta + dtheta)};
  }
  const double r = v / omega;
  const double theta1 = pose.theta + dtheta;
  return {pose.x + r * (std::sin(theta1) - std::sin(pose.theta)),
          pose.y - r * (std::cos(theta1) - std::cos(pose.theta)), wrap_angle(theta1)};
}

RobotState step_unicycle(const RobotState& state, const Command& command, const RobotDescription& robot, double dt) {
  const Command executed = limit_command(state, command, robot, dt);
  RobotState next;
  next.pose = integrate_unicycle(state.pose, executed.v, executed.omega, dt);
  next.v = executed.v;
  next.omega = executed.omega;
  next.time = state.time + dt;
  return next;
}

}  // namespace saferpath
