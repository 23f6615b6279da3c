#include "saferpath/robot_description.h"

#include <cmath>

#include "saferpath/config_schemas.h"
#include "saferpath/parameters.h"

namespace saferpath {

double Footprint::circumscribed_radius() const {
  return shape == Shape::kCircle ? radius : 0.5 * std::hypot(length, width);
}

RobotDescription RobotDescription::from_parameters(const Parameters& robot) {
  RobotDescription r;
  r.name = robot.get_string("name");
  const Parameters& f = robot.get_section("footprint");
  r.footprint.shape = f.get_enum("shape") == "circle" ? Footprint::Shape::kCircle : Footprint::Shape::kRectangle;
  r.footprint.radius = f.get_double("radius");
  r.footprint.length = f.get_double("length");
  r.footprint.width = f.get_double("width");
  r.width = robot.get_double("width");
  r.max_linear_velocity = robot.get_double("max_linear_velocity");
  r.min_linear_velocity = robot.get_double("min_linear_velocity");
  r.max_angular_velocity = robot.get_double("max_angular_velocity");
  r.max_linear_acceleration = robot.get_double("max_linear_acceleration");
  r.max_angular_acceleration = robot.get_double("max_angular_acceleration");
  r.camera = camera_from_parameters(robot.get_section("camera"));
  return r;
}

}  // namespace saferpath
