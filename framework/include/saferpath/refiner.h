#pragma once
#include "saferpath/command.h"
#include "saferpath/interface_kind.h"
#include "saferpath/refinement.h"
#include "saferpath/score_field.h"

namespace saferpath {

// The inputs of one refinement.
struct RefinementRequest {
  const Trajectory& guidance;  // frame kRobot at capture, metres, >= 1 pose
  const ScoreField& field;     // same frame as the guidance
  const RobotState& state;     // robot state at capture
};

// Deforms a guidance trajectory until it satisfies the safety constraints of a score field
// (MP-SVES, Ipopt, ...).
//
// refine():
//   Out: Refinement with `trajectory` in the guidance's frame. When no safe trajectory is
//        found: feasible = false and `trajectory` = the guidance unchanged, with a status.
//   Errors: may throw std::exception; the pipeline stops the robot.
// Thread-safety: one thread at a time per object.
class Refiner : public Stage {
 public:
  static constexpr InterfaceKind kKind = InterfaceKind::kRefiner;
  ~Refiner() override;
  virtual Refinement refine(const RefinementRequest& request) = 0;
};

}  // namespace saferpath
