#pragma once
// The parameters the navigation-model plugins share (gnm, vint, nomad): input images and
// context, the topological map, and the metric conversion of their outputs.

#include <memory>
#include <string>

#include <opencv2/core/types.hpp>

#include "saferpath/mission.h"
#include "saferpath/parameters.h"
#include "saferpath/robot_description.h"
#include "odometry_localisation.h"
#include "topological_map.h"
#include "topomap_navigator.h"

namespace saferpath::models {

// Upstream defaults of one model (docs/official-code.md §G.1).
struct ModelDefaults {
  int image_width = 85;
  int image_height = 64;
  int context_size = 5;
  int waypoints = 5;
};

// image_width, image_height, context_size, waypoints.
void add_input_parameters(ParameterSchema& schema, const ModelDefaults& defaults);
cv::Size input_size(const Parameters& parameters);

// topomap (a folder; optional: without it the mission's topomap is used), localisation,
// radius, close_threshold, goal_node, goal_threshold.
void add_topomap_parameters(ParameterSchema& schema);
TopomapSettings topomap_settings(const Parameters& parameters);

// The `localisation` parameter's navigator for `map`: null for `visual` (the TopomapNavigator on
// the network's distances), an OdometryNavigator over the map's recorded node poses for
// `odometry` (radius, goal_node, subgoal_lookahead; goal_threshold and the reported distances in
// steps of `metres_per_step`). Fails on `localisation` (naming the folder) when the map has no
// odom.csv, on `goal_node` when it is not a node.
std::unique_ptr<OdometryNavigator> odometry_navigator(const Parameters& parameters, const TopologicalMap& map,
                                                      double metres_per_step);

// The topomap folder a plugin navigates on: its own `topomap` parameter when set, else the
// mission's recorded topomap (MissionContext::topomap) when there is one, else empty.
std::string topomap_folder(const Parameters& parameters, const MissionContext* mission);

// metric_scale and nominal_speed.
void add_metric_parameters(ParameterSchema& schema);

// How model units become a robot-frame trajectory.
// No defaults here: metric_settings() fills both from the schema (add_metric_parameters) and the robot.
struct MetricSettings {
  double scale{};  // metres per model unit (one training waypoint step)
  double dt{};     // seconds between waypoints: scale / nominal speed
};
// nominal_speed 0 means the robot's max_linear_velocity.
MetricSettings metric_settings(const Parameters& parameters, const RobotDescription& robot);

}  // namespace saferpath::models
