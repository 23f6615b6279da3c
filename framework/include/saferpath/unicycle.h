#pragma once
// Exact motion of a unicycle robot under a velocity command, with the robot's limits.

#include "saferpath/command.h"
#include "saferpath/robot_description.h"

namespace saferpath {

// The command the robot actually executes over the next `dt` seconds when `command` is
// requested at `state`: clamped to the velocity limits, and changed from the current
// velocities by at most max acceleration × dt.
Command limit_command(const RobotState& state, const Command& command, const RobotDescription& robot, double dt);

// Integrates the unicycle exactly (arc of constant v and omega) over `dt` > 0 seconds with the
// limited command; returns the new state (time advanced by dt, v/omega = executed command).
RobotState step_unicycle(const RobotState& state, const Command& command, const RobotDescription& robot, double dt);

// Exact unicycle pose after moving with constant (v, omega) for `dt` seconds from `pose`.
Pose2 integrate_unicycle(const Pose2& pose, double v, double omega, double dt);

}  // namespace saferpath
