#pragma once
// A simulated unicycle robot that moves through a world, stops at obstacles and counts
// collisions.

#include <vector>

#include "saferpath/command.h"
#include "saferpath/robot_description.h"
#include "saferpath/sim/world.h"

namespace saferpath::sim {

// Physics and contact settings of SimRobot.
struct SimRobotOptions {
  double physics_step = 0.01;           // seconds per step(), > 0
  double contact_distance = 1e-3;       // metres: footprint clearance at or below this is contact
  double release_distance = 0.01;       // metres, >= contact_distance: contact ends above this
  double collision_resolution = 0.005;  // metres: largest footprint motion between checks, > 0
  LayerSet layers = LayerSet::all();    // obstacles the robot can touch (the real world: all)
};

// One contact episode: where and when the robot first touched an obstacle.
struct CollisionEvent {
  double time = 0.0;  // seconds (robot clock)
  Pose2 pose;         // world frame
  int obstacle = -1;  // index into World::obstacles()
};

// Unicycle robot at a fixed physics step: each step() executes the command for one step
// through step_unicycle() (velocity and acceleration limits of the RobotDescription).
//
// Collisions: the footprint never overlaps an obstacle. The motion of a step is checked at
// sub-steps no farther apart than collision_resolution (so nothing thinner can be tunnelled
// through); when a sub-step would overlap, the robot stops at the last overlap-free pose
// (bisection along the step to ~1e-9 of the step) and its velocities become 0. Contact is
// footprint clearance <= contact_distance; a contact episode starts a CollisionEvent and
// ends only when the clearance exceeds release_distance, so pushing into or sliding along a
// wall counts once.
//
// Thread-safety: not thread-safe (one robot per trial); the World is shared read-only.
class SimRobot {
 public:
  // Throws std::invalid_argument for unusable options, a non-finite start, or a start pose
  // whose footprint overlaps an obstacle.
  SimRobot(World world, RobotDescription robot, RobotState start, SimRobotOptions options = {});

  // Advances the robot by one physics step with `command` (clamped to the limits; a
  // non-finite command is treated as a stop).
  void step(const Command& command);

  const RobotState& state() const { return state_; }
  const RobotDescription& description() const { return robot_; }
  const SimRobotOptions& options() const { return options_; }
  const World& world() const { return world_; }

  // Footprint clearance (metres) now; +inf in an empty world.
  double clearance() const { return clearance_; }
  // The smallest footprint clearance seen at the start pose and after every step, metres.
  double min_clearance() const { return min_clearance_; }
  // Distance travelled by the robot origin, metres (sum of the sub-step chords).
  double path_length() const { return path_length_; }
  bool in_contact() const { return in_contact_; }
  // True when the last step() was cut short by an obstacle.
  bool blocked() const { return blocked_; }
  // Contact episodes so far, in time order.
  const std::vector<CollisionEvent>& collisions() const { return collisions_; }
  int collision_count() const { return static_cast<int>(collisions_.size()); }

 private:
  World world_;
  RobotDescription robot_;
  SimRobotOptions options_;
  RobotState state_;
  double clearance_ = 0.0;
  double min_clearance_ = 0.0;
  double path_length_ = 0.0;
  bool in_contact_ = false;
  bool blocked_ = false;
  std::vector<CollisionEvent> collisions_;
};

}  // namespace saferpath::sim
