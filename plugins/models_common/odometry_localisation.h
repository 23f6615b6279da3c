#pragma once
// Odometry-aided localisation on a topological map: the robot's odometry against the poses the
// map recorded its nodes at, instead of the network's predicted temporal distances
// (docs/models.md, "Localisation on the topomap").

#include <cstddef>
#include <cstdint>
#include <vector>

#include "saferpath/geometry.h"
#include "topomap_navigator.h"

namespace saferpath::models {

// No defaults here: odometry_navigator() (navigation_parameters.h) fills every field from the schema.
struct OdometryNavigatorSettings {
  std::size_t radius{};         // segments searched on each side of the closest node
  std::int64_t goal_node{};    // -1 = the last node
  double lookahead{};         // metres of route between the robot's progress and the subgoal
  // < 0: the goal is reached when the closest node is the goal node (the visual mode's upstream
  // rule); >= 0: when the robot is within this many metres of the goal node's position.
  double goal_distance{};
  double metres_per_step{};   // TopomapStep::distances are reported in these steps
};

// Localisation by odometry on the route the nodes' recorded poses trace.
//
// The map frame is node 0's recorded pose; the odometry is tied to it by an anchor, the
// odometry pose at which the robot stood at node 0 (the start of the run: upstream's visual
// navigator also starts at closest node 0). Each step projects the robot's position onto the
// route's segments within `radius` of the closest node (nearest segment; the first on ties),
// which gives its progress s along the route (metres). The closest node is the one nearest in
// progress; the subgoal is the first node at least `lookahead` metres of route past s (the goal
// node when none is). Unlike a nearest-node rule this never aims at a node behind the robot
// when it stands beside the route (an avoidance). Not thread-safe.
class OdometryNavigator {
 public:
  // Throws std::invalid_argument for no nodes, a non-finite pose, goal_node not -1 or a node,
  // lookahead or metres_per_step not finite and > 0 (lookahead >= 0).
  OdometryNavigator(std::vector<Pose2> node_poses, OdometryNavigatorSettings settings);

  // Ties the odometry to the map: `odom_pose` is the robot's pose at node 0.
  void anchor(const Pose2& odom_pose);
  bool anchored() const { return anchored_; }
  // A new run: no anchor, closest node 0.
  void reset();

  // One localisation step at odometry pose `odom_pose`. TopomapStep's window is the nodes of the
  // searched segments, its distances the robot's Euclidean distances to them in metres_per_step
  // steps, `nearest` the closest node. Throws std::logic_error before anchor() and
  // std::invalid_argument for a non-finite pose; the state is then unchanged.
  TopomapStep step(const Pose2& odom_pose);

  // The robot's position in the map frame and its progress along the route (metres) at the
  // last step.
  Point2 position_in_map() const { return position_; }
  double progress() const { return progress_; }
  std::size_t goal_node() const { return goal_; }

 private:
  std::vector<Pose2> nodes_;
  std::vector<double> arc_;  // route length from node 0 to each node
  OdometryNavigatorSettings settings_;
  std::size_t goal_ = 0;
  Pose2 map_from_odom_;
  bool anchored_ = false;
  std::size_t closest_ = 0;
  Point2 position_{};
  double progress_ = 0.0;
};

}  // namespace saferpath::models
