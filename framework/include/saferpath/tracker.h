#pragma once
#include <string>
#include <vector>

#include "saferpath/command.h"
#include "saferpath/interface_kind.h"
#include "saferpath/trajectory.h"

namespace saferpath {

// What a tracker returns for one control tick.
struct TrackerOutput {
  Command command;                  // to apply now; within the robot's limits
  std::vector<Pose2> predicted;     // predicted odom poses over the tracker's horizon (may be empty)
  bool ok = true;                   // false: the tracker failed and `command` is its safe fallback
  std::string status;               // "ok", "solver failed: ...", "reference exhausted", ...
};

// Turns a reference trajectory into a velocity command at control rate (MPC, PD).
//
// track():
//   In:  `reference` in the odom frame (frame kOdom, >= 1 pose, timed from its capture),
//        the current robot state (odom).
//   Out: TrackerOutput; on internal failure ok = false and a command that decelerates to stop.
//   Errors: may throw std::exception; the pipeline stops the robot.
// Thread-safety: one thread at a time per object (trackers keep warm starts).
class Tracker : public Stage {
 public:
  static constexpr InterfaceKind kKind = InterfaceKind::kTracker;
  ~Tracker() override;
  virtual TrackerOutput track(const Trajectory& reference, const RobotState& state) = 0;
};

}  // namespace saferpath
