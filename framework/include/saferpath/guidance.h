#pragma once
// What a guidance source proposes for one frame.

#include <string>
#include <vector>

#include "saferpath/trajectory.h"

namespace saferpath {

// A proposed trajectory in the robot frame at capture, in metres.
struct Guidance {
  enum class Status {
    kOk,          // `trajectory` is valid
    kNoGuidance,  // nothing to propose this frame (e.g. context queue still filling)
    kFailed,      // the source failed; `message` says why
  };

  Status status = Status::kOk;
  Trajectory trajectory;            // frame kRobot, first pose at (or near) the origin
  std::vector<Trajectory> samples;  // optional alternatives (e.g. NoMaD samples), same frame
  bool goal_reached = false;        // the source believes the goal has been reached
  std::string source;               // plugin name, filled by the pipeline
  std::string message;              // human-readable detail
};

const char* to_string(Guidance::Status status);

}  // namespace saferpath
