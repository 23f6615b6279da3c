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

  // How the pipeline chooses the trajectory it refines among `samples`.
  enum class SampleChoice {
    kAsProposed,  // `trajectory` as proposed
    kSafest,      // once the frame's score field exists and before refinement, the pipeline
                  // replaces `trajectory` by the sample whose safety tube scores lowest on it
                  // (safest_trajectory() in tube.h, the robot's width) and sets chosen_sample
    kSafestFeasible,  // as kSafest, and when the refinement of that sample is infeasible the
                      // pipeline refines the others, safest first (rank_by_safety()), and follows
                      // the first with a feasible refinement; none: the safest sample's refinement
  };

  Status status = Status::kOk;
  Trajectory trajectory;            // frame kRobot, first pose at (or near) the origin
  std::vector<Trajectory> samples;  // optional alternatives (e.g. NoMaD samples), same frame
  SampleChoice sample_choice = SampleChoice::kAsProposed;
  int chosen_sample = -1;           // index in `samples` of `trajectory`; -1 = none of them
  bool goal_reached = false;        // the source believes the goal has been reached
  bool perturbed = false;           // a deliberate imperfection episode (route's detours and turns
                                    // away, for training data) shaped this proposal: it is not the
                                    // source's best guess, and dataset writers mark the frame so that
                                    // the motion it causes is not taught as an action label
  std::string source;               // plugin name, filled by the pipeline
  std::string message;              // human-readable detail
};

const char* to_string(Guidance::Status status);
const char* to_string(Guidance::SampleChoice choice);  // "as_proposed", "safest", "safest_feasible"

}  // namespace saferpath
