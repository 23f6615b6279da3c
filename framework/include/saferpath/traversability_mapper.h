#pragma once
#include <memory>

#include "saferpath/interface_kind.h"
#include "saferpath/observation.h"
#include "saferpath/score_field.h"

namespace saferpath {

// Turns a camera frame into a signed traversability score field.
//
// map():
//   In:  the observation.
//   Out: a non-null, immutable ScoreField over ground points in the robot frame at capture
//        (values in [-1, 1], negative = free). The field may be kept after the next call.
//   Errors: throws std::exception on failure; the pipeline stops the robot.
// Thread-safety: one thread at a time per object; the returned field is thread-safe.
class TraversabilityMapper : public Stage {
 public:
  static constexpr InterfaceKind kKind = InterfaceKind::kMapper;
  ~TraversabilityMapper() override;
  virtual std::shared_ptr<const ScoreField> map(const Observation& observation) = 0;
};

}  // namespace saferpath
