#pragma once
#include "saferpath/guidance.h"
#include "saferpath/interface_kind.h"
#include "saferpath/observation.h"

namespace saferpath {

// Proposes a guidance trajectory for each camera frame (a learned model, a route, ...).
//
// propose(): called once per frame, in frame order.
//   In:  the observation (RGB in RGB order, history oldest first, optional metric depth,
//        robot state at capture).
//   Out: Guidance with `trajectory` in the robot frame at capture (frame kRobot, metres,
//        capture_pose = observation.state.pose, dt > 0), or status kNoGuidance / kFailed
//        with a message. Set goal_reached when the source knows the goal is reached.
//   Errors: may throw std::exception; the pipeline turns that (and any non-finite
//        trajectory) into a stop with a logged reason.
// Thread-safety: one thread at a time per object.
class GuidanceSource : public Stage {
 public:
  static constexpr InterfaceKind kKind = InterfaceKind::kGuidance;
  ~GuidanceSource() override;
  virtual Guidance propose(const Observation& observation) = 0;
};

}  // namespace saferpath
