#pragma once
#include "saferpath/command.h"
#include "saferpath/decision.h"
#include "saferpath/guidance.h"
#include "saferpath/interface_kind.h"
#include "saferpath/refinement.h"
#include "saferpath/score_field.h"

namespace saferpath {

// The inputs of one supervision step. All trajectories in the robot frame at capture.
struct SupervisionRequest {
  const Refinement& refinement;
  const Guidance& guidance;
  const ScoreField& field;
  const RobotState& state;  // robot state at capture
};

// Decides what the robot does until the next frame: track the refined trajectory, rotate in
// place, or stop (the Emergency Indicator; `passthrough` for the "w/o Em" ablation).
//
// decide():
//   Out: a Decision; for kTrack the trajectory is in the robot frame at capture.
//   Errors: may throw std::exception; the pipeline stops the robot.
// Thread-safety: one thread at a time per object (supervisors may keep hysteresis state).
class SafetySupervisor : public Stage {
 public:
  static constexpr InterfaceKind kKind = InterfaceKind::kSupervisor;
  ~SafetySupervisor() override;
  virtual Decision decide(const SupervisionRequest& request) = 0;
};

}  // namespace saferpath
