#pragma once
// What a run tells its plugins about the task: where the robot starts, where it should go, and
// (in simulation or with a map) what was known about the environment beforehand.

#include <memory>
#include <optional>
#include <string>

#include "saferpath/geometry.h"

namespace saferpath {

// The map a guidance source may plan on: the *prior* knowledge of the environment (in the
// paper's experiment 1, the environment before the unseen obstacles were added).
// Thread-safety: implementations are immutable; all methods may be called concurrently.
class PriorMap {
 public:
  virtual ~PriorMap();
  // Signed distance (metres) from `point` (odom frame) to the nearest known obstacle: negative
  // inside one. +infinity when the map knows no obstacle.
  virtual double clearance(Point2 point) const = 0;
  // The region the map covers (planners sample inside it).
  virtual Bounds2 bounds() const = 0;
};

// The task of one run or trial. Plugins must not assume any field is present.
struct MissionContext {
  Pose2 start;                             // odom pose at the start
  std::optional<Point2> goal;              // goal position (odom), if the task has one
  double goal_tolerance = 0.3;             // metres
  std::shared_ptr<const PriorMap> prior;   // may be null (no prior knowledge)
  // Folder of a topological map recorded for this task (0.png ... N.png in node order, the
  // upstream convention); empty when the run has none. Learned guidance sources use it when
  // their own `topomap` parameter is not set (experiments with a `topomap:` section).
  std::string topomap;
};

}  // namespace saferpath
