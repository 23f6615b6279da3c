#pragma once
// Schemas of the framework's own configuration sections.

#include "saferpath/parameters.h"

namespace saferpath {

// `camera:` — intrinsics, distortion and mounting (see CameraModel).
ParameterSchema camera_schema();
// `robot:` — name, footprint, width, limits and a `camera:` section (see RobotDescription).
ParameterSchema robot_schema();
// `pipeline:` — one plugin block per stage plus the pipeline's own safety settings.
ParameterSchema pipeline_schema();
// `ros:` — the ROS node's topics, rates and timeouts (saferpath_ros, docs/ros.md). Optional in
// a pipeline file; the node's private ROS parameters of the same names override it.
ParameterSchema ros_node_schema();
// A pipeline file: plugin_paths, seed, log_level, robot, pipeline, and the optional ros.
ParameterSchema pipeline_document_schema();

// The camera described by a validated `camera:` section. Throws ConfigError.
class CameraModel;
CameraModel camera_from_parameters(const Parameters& camera);

}  // namespace saferpath
