#include "saferpath/config_schemas.h"

#include <cmath>

#include "saferpath/camera_model.h"
#include "saferpath/ros_node_settings.h"

namespace saferpath {

ParameterSchema camera_schema() {
  ParameterSchema s;
  s.add_double("fx", 0, "Focal length along u").unit("px").greater_than(0).at_most(1e5).required();
  s.add_double("fy", 0, "Focal length along v").unit("px").greater_than(0).at_most(1e5).required();
  s.add_double("cx", 0, "Principal point u (pixel centres at integers)").unit("px").required();
  s.add_double("cy", 0, "Principal point v").unit("px").required();
  s.add_doubles("distortion", {0, 0, 0, 0, 0},
                "OpenCV distortion k1, k2, p1, p2, k3 (real lenses: |k| below ~10; larger ones only fold the image)")
      .length(5, 5)
      .range(-100.0, 100.0);
  s.add_int("image_width", 0, "Image width the intrinsics refer to").unit("px").range(1, 8192).required();
  s.add_int("image_height", 0, "Image height the intrinsics refer to").unit("px").range(1, 8192).required();
  s.add_double("mount_height", 0, "Height of the optical centre above the ground").unit("m").greater_than(0).required();
  s.add_double("x_offset", 0.0, "Optical centre forward of the robot origin").unit("m");
  s.add_double("y_offset", 0.0, "Optical centre left of the robot origin").unit("m");
  s.add_double("pitch", 0.0, "Downward tilt of the optical axis").unit("rad").greater_than(-M_PI / 2).less_than(M_PI / 2);
  return s;
}

ParameterSchema robot_schema() {
  ParameterSchema footprint;
  footprint.add_enum("shape", "circle", {"circle", "rectangle"}, "Footprint shape, centred on the robot origin");
  footprint.add_double("radius", 0.15, "Radius (circle)").unit("m").greater_than(0);
  footprint.add_double("length", 0.3, "Length along x (rectangle)").unit("m").greater_than(0);
  footprint.add_double("width", 0.3, "Width along y (rectangle)").unit("m").greater_than(0);

  ParameterSchema s;
  s.add_string("name", "", "Robot name").required();
  s.add_section("footprint", footprint, "Body outline used for collision checks");
  s.add_double("width", 0, "Robot width d: the width of the safety tube around a trajectory").unit("m").greater_than(0).required();
  s.add_double("max_linear_velocity", 0, "Largest forward speed").unit("m/s").greater_than(0).required();
  s.add_double("min_linear_velocity", 0.0, "Smallest linear speed (negative allows reversing)").unit("m/s").at_most(0);
  s.add_double("max_angular_velocity", 0, "Largest yaw rate magnitude").unit("rad/s").greater_than(0).required();
  s.add_double("max_linear_acceleration", 1.0, "Largest linear acceleration magnitude").unit("m/s^2").greater_than(0);
  s.add_double("max_angular_acceleration", 3.0, "Largest yaw acceleration magnitude").unit("rad/s^2").greater_than(0);
  s.add_section("camera", camera_schema(), "The forward camera").required();
  return s;
}

ParameterSchema pipeline_schema() {
  ParameterSchema s;
  s.add_plugin("guidance", InterfaceKind::kGuidance, "", "Proposes the guidance trajectory each frame");
  s.add_plugin("mapper", InterfaceKind::kMapper, "", "Builds the traversability score field each frame");
  s.add_plugin("refiner", InterfaceKind::kRefiner, "", "Makes the guidance safe on the score field");
  s.add_plugin("supervisor", InterfaceKind::kSupervisor, "", "Decides track / rotate / stop");
  s.add_plugin("tracker", InterfaceKind::kTracker, "", "Turns the decided trajectory into (v, omega) each control tick");
  s.add_double("decision_timeout", 1.0, "A decision older than this is replaced by a stop").unit("s").greater_than(0);
  s.add_bool("stop_on_goal", true, "Stop once the guidance reports the goal reached");
  s.add_bool("concurrent_mapper", false,
             "Run the mapper on a second thread while the guidance runs (both read only the frame): the frame costs "
             "the slower of the two instead of their sum; the mapper then also runs on frames without guidance");
  return s;
}

ParameterSchema ros_node_schema() { return ros_node_parameters().schema(); }

ParameterSchema pipeline_document_schema() {
  ParameterSchema s;
  s.add_strings("plugin_paths", {}, "Extra folders searched for plugin libraries (relative to this file)");
  s.add_int("seed", 0, "Run seed; every random stream derives from it").range(0, 9007199254740992.0);
  s.add_enum("log_level", "warn", {"debug", "info", "warn", "error", "off"}, "Least severe message logged");
  s.add_section("robot", robot_schema(), "The robot (usually `extends: ../robots/NAME.yaml`)").required();
  s.add_section("pipeline", pipeline_schema(), "One plugin per stage").required();
  s.add_section("ros", ros_node_schema(), "Topics and rates of the ROS node (saferpath_ros); unused elsewhere");
  return s;
}

CameraModel camera_from_parameters(const Parameters& c) {
  CameraModel::Intrinsics k;
  k.fx = c.get_double("fx");
  k.fy = c.get_double("fy");
  k.cx = c.get_double("cx");
  k.cy = c.get_double("cy");
  const std::vector<double>& d = c.get_doubles("distortion");
  for (std::size_t i = 0; i < 5; ++i) k.distortion[i] = d[i];
  k.width = static_cast<int>(c.get_int("image_width"));
  k.height = static_cast<int>(c.get_int("image_height"));
  CameraModel::Mount m;
  m.height = c.get_double("mount_height");
  m.x_offset = c.get_double("x_offset");
  m.y_offset = c.get_double("y_offset");
  m.pitch = c.get_double("pitch");
  try {
    return CameraModel(k, m);
  } catch (const std::invalid_argument& e) {
    c.fail("fx", e.what());
  }
}

}  // namespace saferpath
