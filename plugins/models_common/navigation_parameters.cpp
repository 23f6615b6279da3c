#include "navigation_parameters.h"

namespace saferpath::models {

void add_input_parameters(ParameterSchema& s, const ModelDefaults& d) {
  s.add_int("image_width", d.image_width, "Width W of the network's input images (the graph's input shape)")
      .unit("px")
      .range(1, 4096);
  s.add_int("image_height", d.image_height, "Height H of the network's input images").unit("px").range(1, 4096);
  s.add_int("context_size", d.context_size,
            "Past frames stacked with the current one, oldest first (obs_img has 3 * (context_size + 1) channels)")
      .range(0, 64);
  s.add_int("context_stride", 1,
            "Camera frames between consecutive context frames: 1 = consecutive (upstream deployment); k for a model "
            "trained with waypoint_spacing k on data recorded at the pipeline's frame rate (the sim-trained models: 2)")
      .range(1, 64);
  s.add_int("waypoints", d.waypoints, "Waypoints the network predicts (len_traj_pred)").range(1, 256);
}

cv::Size input_size(const Parameters& p) {
  return {static_cast<int>(p.get_int("image_width")), static_cast<int>(p.get_int("image_height"))};
}

void add_topomap_parameters(ParameterSchema& s) {
  s.add_optional(ParamType::kPath, "topomap",
             "Folder of the topological map's goal images 0.png ... N.png (node order); not set = the "
             "topomap the experiment recorded for the trial (its `topomap:` section)")
      ;
  s.add_enum("localisation", "visual", {"visual", "odometry"},
             "How the closest node is found: visual = the network's predicted temporal distance to each node of the "
             "window (upstream); odometry = the metric distance from the robot's odometry to the pose each node was "
             "recorded at (the topomap's odom.csv): progress along the route the nodes trace, the subgoal "
             "subgoal_lookahead ahead; the robot starts at node 0; one network pass per frame instead of one per "
             "window node");
  s.add_double("subgoal_lookahead", 1.0,
               "localisation odometry: metres of route from the robot's progress to the subgoal (the first node at "
               "least this far along the route)")
      .unit("m")
      .range(0.0, 100.0);
  s.add_int("radius", 4, "r: nodes searched around the closest node, [closest - r, closest + r + 1]").range(0, 1000);
  s.add_double("close_threshold", 3.0,
               "A node this near is reached, aim at the next (temporal steps; NoMaD: d < threshold, GNM/ViNT: d <= "
               "threshold, as upstream)")
      .at_least(0.0);
  s.add_int("goal_node", -1, "Goal node index; -1 = the last node").at_least(-1);
  s.add_double("goal_threshold", -1.0,
               "-1 = upstream: the goal counts as reached when the node before it is reached (closest node = goal "
               "node); >= 0: only when the goal node's own predicted distance is at most this")
      .range(-1.0, 1000.0);
}

std::string topomap_folder(const Parameters& p, const MissionContext* mission) {
  if (p.has("topomap")) return p.get_path("topomap");
  if (mission != nullptr && !mission->topomap.empty()) return mission->topomap;
  return "";
}

TopomapSettings topomap_settings(const Parameters& p) {
  TopomapSettings t;
  t.radius = static_cast<std::size_t>(p.get_int("radius"));
  t.close_threshold = p.get_double("close_threshold");
  t.goal_node = p.get_int("goal_node");
  t.goal_threshold = p.get_double("goal_threshold");
  return t;
}

std::unique_ptr<OdometryNavigator> odometry_navigator(const Parameters& p, const TopologicalMap& map,
                                                      double metres_per_step) {
  if (p.get_enum("localisation") != "odometry") return nullptr;
  if (map.poses().empty())
    p.fail("localisation", "odometry needs the nodes' recorded poses, and the topomap " + map.folder() +
                               " has no odom.csv (saferpath topomap record writes one)");
  OdometryNavigatorSettings o;
  o.radius = static_cast<std::size_t>(p.get_int("radius"));
  o.goal_node = p.get_int("goal_node");
  o.lookahead = p.get_double("subgoal_lookahead");
  const double goal_threshold = p.get_double("goal_threshold");
  o.goal_distance = goal_threshold < 0.0 ? -1.0 : goal_threshold * metres_per_step;
  o.metres_per_step = metres_per_step;
  try {
    return std::make_unique<OdometryNavigator>(map.poses(), o);
  } catch (const std::invalid_argument& e) {
    p.fail("goal_node", std::string(e.what()) + " (topomap " + map.folder() + ")");
  }
}

void add_metric_parameters(ParameterSchema& s) {
  s.add_double("metric_scale", 0.5,
               "Metres per model unit (one training waypoint step). 0.5 = the official SaferPath factor, which "
               "puts the horizon inside the camera's ground view (docs/models.md, \"Metric scale\")")
      .unit("m")
      .greater_than(0.0);
  s.add_double("nominal_speed", 0.0,
               "Time between waypoints dt = metric_scale / nominal_speed (0 = the robot's max linear velocity)")
      .unit("m/s")
      .at_least(0.0);
}

MetricSettings metric_settings(const Parameters& p, const RobotDescription& robot) {
  MetricSettings m;
  m.scale = p.get_double("metric_scale");
  const double speed = p.get_double("nominal_speed") > 0.0 ? p.get_double("nominal_speed") : robot.max_linear_velocity;
  if (!(speed > 0.0)) p.fail("nominal_speed", "must be > 0 when the robot's max_linear_velocity is 0");
  m.dt = m.scale / speed;
  return m;
}

}  // namespace saferpath::models
