#pragma once
// Small fixtures shared by the simulator tests, made by code.

#include <string>

#include "saferpath/camera_model.h"
#include "saferpath/config_node.h"
#include "saferpath/config_validation.h"
#include "saferpath/robot_description.h"
#include "saferpath/sim/world.h"
#include "saferpath/sim/world_schema.h"

namespace saferpath::sim::testing {

// 96×96 pinhole camera without distortion, level, 0.5 m high, 0.1 m forward.
inline CameraModel level_camera() {
  CameraModel::Intrinsics k{50.0, 50.0, 48.0, 48.0, {0, 0, 0, 0, 0}, 96, 96};
  return CameraModel(k, CameraModel::Mount{0.5, 0.1, 0.0, 0.0});
}

// The Go2 camera of the data config: distorted, pitched 10° down, principal point on a pixel.
inline CameraModel pitched_distorted_camera() {
  CameraModel::Intrinsics k{58.3434, 58.3434, 48.0, 47.0, {-0.043, 0.042, 0.0007, -0.0016, 0.0}, 96, 96};
  return CameraModel(k, CameraModel::Mount{0.40, 0.08, 0.03, 0.1745});
}

inline RobotDescription circle_robot(double radius = 0.15) {
  RobotDescription r;
  r.name = "test";
  r.footprint.shape = Footprint::Shape::kCircle;
  r.footprint.radius = radius;
  r.max_linear_velocity = 0.5;
  r.min_linear_velocity = -0.3;
  r.max_angular_velocity = 1.5;
  r.max_linear_acceleration = 1.0;
  r.max_angular_acceleration = 3.0;
  return r;
}

inline RobotDescription rectangle_robot(double length, double width) {
  RobotDescription r = circle_robot();
  r.footprint.shape = Footprint::Shape::kRectangle;
  r.footprint.length = length;
  r.footprint.width = width;
  return r;
}

// Validates YAML text as the world file `name` and builds the world from `seed`.
inline World world_from_yaml(const std::string& yaml, std::uint64_t seed, const std::string& name = "scene.yaml") {
  const Parameters p =
      ParameterValidator(nullptr).validate_or_throw(ConfigLoader().load_string(yaml, name), world_schema());
  return World::from_parameters(p, seed);
}

}  // namespace saferpath::sim::testing
