// A program that loads the `tsm` mapper, the `mp_sves` refiner and the `mpc` tracker by name
// and runs them on a frame it made itself — no pipeline, no config file, the same validation.
// Usage: host_program ROBOT.yaml   (e.g. configs/robots/turtlebot3.yaml; its camera must have no
// distortion, as this example's synthetic depth assumes).
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>

#include <opencv2/core.hpp>

#include "saferpath/config_error.h"
#include "saferpath/config_schemas.h"
#include "saferpath/config_validation.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/refiner.h"
#include "saferpath/robot_description.h"
#include "saferpath/tracker.h"
#include "saferpath/traversability_mapper.h"

using namespace saferpath;

namespace {

// The robot from its YAML file, validated like a config's `robot:` section.
RobotDescription load_robot(const std::string& file) {
  const ConfigNode tree = ConfigLoader().load_file(file);
  return RobotDescription::from_parameters(ParameterValidator(nullptr).validate_or_throw(tree, robot_schema()));
}

// Metric depth of a flat floor with a wall across the way `wall_x` metres ahead, for a camera
// without distortion: each pixel's ray meets the floor or the wall, whichever comes first.
cv::Mat floor_and_wall_depth(const CameraModel& camera, double wall_x) {
  const auto& k = camera.intrinsics();
  const auto origin = camera.camera_to_robot(0.0, 0.0, 0.0);
  cv::Mat depth(camera.height(), camera.width(), CV_32FC1);
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const double X = (u - k.cx) / k.fx, Y = (v - k.cy) / k.fy;  // the ray at optical depth 1
      const auto p = camera.camera_to_robot(X, Y, 1.0);
      const double dx = p[0] - origin[0], dz = p[2] - origin[2];
      double t = 1e3;  // optical depth along the ray
      if (dz < 0.0) t = std::min(t, -origin[2] / dz);           // the floor z = 0
      if (dx > 0.0) t = std::min(t, (wall_x - origin[0]) / dx);  // the wall x = wall_x
      depth.at<float>(v, u) = static_cast<float>(t);
    }
  return depth;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s ROBOT.yaml\n", argv[0]);
    return 1;
  }
  try {
    PluginRegistry registry(Logger(LogLevel::kWarn));
    registry.load_directories(PluginRegistry::search_path());  // $SAFERPATH_PLUGIN_PATH and the installed plugins
    const RobotDescription robot = load_robot(argv[1]);
    PluginContext context;
    context.robot = &robot;
    context.seed = 7;

    // Each plugin by name, its parameters as YAML, validated as in a config file.
    auto mapper = registry.create<TraversabilityMapper>("tsm", "{depth: sim_depth}", context);
    auto refiner = registry.create<Refiner>("mp_sves", "{samples: 64, iterations: 10}", context);
    auto tracker = registry.create<Tracker>("mpc", "", context);

    Observation frame;
    frame.rgb = cv::Mat(robot.camera.height(), robot.camera.width(), CV_8UC3, cv::Scalar(128, 118, 105));
    frame.depth = floor_and_wall_depth(robot.camera, 1.2);
    const auto field = mapper->map(frame);

    // A straight guidance, 2 m through the wall, in the robot frame.
    std::vector<Point2> points;
    for (int i = 1; i <= 8; ++i) points.push_back({0.25 * i, 0.0});
    const Trajectory guidance = Trajectory::from_points(points, 1.0, Frame::kRobot);
    const Refinement refined = refiner->refine({guidance, *field, frame.state});
    std::printf("refinement: %s\n", refined.brief_report().c_str());

    Trajectory reference = refined.trajectory;
    reference.capture_pose = frame.state.pose;
    const TrackerOutput command = tracker->track(reference.to_odom(), frame.state);
    std::printf("command: v = %.3f m/s, omega = %.3f rad/s (%s)\n", command.command.v, command.command.omega,
                command.status.c_str());

    // A value out of bounds is refused with the rule, as `saferpath validate` would say it.
    try {
      registry.create<Refiner>("mp_sves", "{samples: 1}", context, "host_program");
    } catch (const ConfigError& e) {
      std::printf("refused as expected: %s\n", e.what());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "host_program: %s\n", e.what());
    return 1;
  }
}
