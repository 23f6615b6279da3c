#pragma once
// The ROS node's own settings (the `ros:` section of a pipeline file; docs/ros.md). Plain data:
// the node itself is built only where ROS 1 is installed (framework/ros), but every build
// validates and documents the section.

#include <string>

#include "saferpath/parameter_binding.h"

namespace saferpath {

enum class ImageTransport { kRaw, kCompressed };

// No defaults here: ros_node_parameters() fills every field from the schema.
struct RosNodeSettings {
  std::string image_topic;
  ImageTransport image_transport;
  std::string odom_topic;
  std::string depth_topic;         // empty: no depth
  double depth_sync_tolerance;     // s
  std::string cmd_vel_topic;
  std::string reached_goal_topic;  // empty: not published
  std::string score_map_topic;     // empty: not published
  int score_map_cells;
  double score_map_resolution;     // m
  double control_rate;             // Hz
  double max_plan_rate;            // Hz; 0: every frame
  double input_timeout;            // s
  std::string odom_frame;          // empty: the odometry's frame_id
  bool publish_overlay;
};

// The `ros:` keys bound to RosNodeSettings (defaults: visualnav-transformer's deployment topics).
const BoundParameters<RosNodeSettings>& ros_node_parameters();

}  // namespace saferpath
