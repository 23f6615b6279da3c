#pragma once
// Velocity command and robot state of a unicycle robot.

#include <cmath>
#include <string>

#include "saferpath/geometry.h"

namespace saferpath {

// A unicycle velocity command: v forward (m/s), omega yaw rate (rad/s, CCW positive).
struct Command {
  double v = 0.0;
  double omega = 0.0;

  bool is_finite() const { return std::isfinite(v) && std::isfinite(omega); }
  static Command stop() { return {0.0, 0.0}; }
};

// What the robot knows about itself at `time` (seconds, monotonic): odom pose and measured
// velocities.
struct RobotState {
  Pose2 pose;          // odom frame
  double v = 0.0;      // m/s
  double omega = 0.0;  // rad/s
  double time = 0.0;   // s

  bool is_finite() const {
    return saferpath::is_finite(pose) && std::isfinite(v) && std::isfinite(omega) &&
           std::isfinite(time);
  }
};

}  // namespace saferpath
