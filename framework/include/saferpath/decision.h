#pragma once
// What the safety supervisor decides the robot should do until the next frame.

#include <string>

#include "saferpath/trajectory.h"

namespace saferpath {

struct Decision {
  enum class Action {
    kTrack,   // follow `trajectory` with the tracker
    kRotate,  // rotate in place at `omega`, v = 0 (emergency)
    kStop,    // v = 0, omega = 0
  };

  Action action = Action::kStop;
  Trajectory trajectory;  // for kTrack: frame kRobot at capture (supervisor) or kOdom (pipeline)
  double omega = 0.0;     // rad/s, for kRotate
  bool emergency = false; // set when a safety mechanism (not the plan) chose this action
  std::string reason;     // why, for logs and results ("refinement infeasible", "goal reached")

  static Decision track(Trajectory trajectory, std::string reason = {});
  static Decision rotate(double omega, std::string reason);
  static Decision stop(std::string reason);
};

const char* to_string(Decision::Action action);

}  // namespace saferpath
