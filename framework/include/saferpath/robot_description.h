#pragma once
// What a plugin may know about the robot: size, limits and camera.

#include <string>

#include "saferpath/camera_model.h"

namespace saferpath {

class Parameters;

// Footprint of the robot body, centred on the robot origin.
struct Footprint {
  enum class Shape { kCircle, kRectangle };
  Shape shape = Shape::kCircle;
  double radius = 0.15;  // metres (circle)
  double length = 0.3;   // metres along x (rectangle)
  double width = 0.3;    // metres along y (rectangle)

  // Radius of the smallest circle around the origin containing the footprint.
  double circumscribed_radius() const;
};

// Kinematic limits and sensing of a unicycle robot. Loaded from configs/robots/*.yaml.
// Immutable value; safe to share between threads.
struct RobotDescription {
  std::string name;
  Footprint footprint;
  double width = 0.3;                   // metres: the tube width d of the paper
  double max_linear_velocity = 0.2;     // m/s, > 0
  double min_linear_velocity = 0.0;     // m/s, <= 0 allows reversing
  double max_angular_velocity = 1.0;    // rad/s, > 0
  double max_linear_acceleration = 1.0;   // m/s^2, > 0
  double max_angular_acceleration = 3.0;  // rad/s^2, > 0
  CameraModel camera;

  // Builds the description from a validated `robot:` section (see robot_schema()).
  // Throws ConfigError (with the value's location) for inconsistent values.
  static RobotDescription from_parameters(const Parameters& robot);
};

}  // namespace saferpath
