// `fixed` guidance: a trajectory written in configuration.
//
// frame: robot — the same robot-frame trajectory every frame (a source that always proposes
//                the same motion, e.g. "straight ahead").
// frame: odom  — a route fixed in the odom frame; each frame emits the part of it ahead of
//                the robot, in the robot frame at capture, starting at the robot, and reports
//                the goal reached within goal_tolerance of the last waypoint.
#include <cmath>
#include <limits>

#include "saferpath/guidance_source.h"
#include "saferpath/plugin.h"

namespace saferpath {
namespace {

class FixedGuidance final : public GuidanceSource {
 public:
  static ParameterSchema schema() {
    ParameterSchema s;
    s.add_points("waypoints", {}, "Trajectory positions, in the frame given by `frame`").unit("m").length(1, 100000).required();
    s.add_enum("frame", "robot", {"robot", "odom"},
               "robot: the same robot-frame trajectory every frame; odom: a fixed route in the odom frame");
    s.add_double("dt", 0.25, "Time between consecutive waypoints").unit("s").greater_than(0);
    s.add_bool("prepend_origin", true, "Start the trajectory at the robot (robot frame: if the first waypoint is not the origin)");
    s.add_double("goal_tolerance", 0.2, "odom frame: goal reached within this distance of the last waypoint").unit("m").greater_than(0);
    s.add_int("horizon", 0, "odom frame: emit at most this many waypoints ahead (0 = all)").at_least(0);
    return s;
  }

  FixedGuidance(const Parameters& p, const PluginContext&)
      : waypoints_(p.get_points("waypoints")),
        odom_(p.get_enum("frame") == "odom"),
        dt_(p.get_double("dt")),
        prepend_origin_(p.get_bool("prepend_origin")),
        goal_tolerance_(p.get_double("goal_tolerance")),
        horizon_(static_cast<std::size_t>(p.get_int("horizon"))) {}

  void reset() override { progress_ = 0; }

  Guidance propose(const Observation& observation) override {
    const Pose2& pose = observation.state.pose;
    std::vector<Point2> points;
    Guidance g;
    if (!odom_) {
      if (prepend_origin_ && norm(waypoints_.front()) > 1e-9) points.push_back({0.0, 0.0});
      points.insert(points.end(), waypoints_.begin(), waypoints_.end());
    } else {
      // Progress along the route only moves forward: the nearest waypoint from the last one on.
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = progress_; i < waypoints_.size(); ++i) {
        const double d = norm(waypoints_[i] - pose.position());
        if (d < best) {
          best = d;
          progress_ = i;
        }
      }
      g.goal_reached = norm(waypoints_.back() - pose.position()) <= goal_tolerance_;
      if (prepend_origin_) points.push_back({0.0, 0.0});
      std::size_t first = progress_;
      // Skip the nearest waypoint if the robot is already past it.
      if (first + 1 < waypoints_.size()) {
        const Point2 a = pose.inverse_transform(waypoints_[first]);
        if (a.x <= 0.0) ++first;
      }
      const std::size_t last = horizon_ == 0 ? waypoints_.size() : std::min(waypoints_.size(), first + horizon_);
      for (std::size_t i = first; i < last; ++i) points.push_back(pose.inverse_transform(waypoints_[i]));
    }
    g.trajectory = Trajectory::from_points(points, dt_, Frame::kRobot, pose);
    if (g.trajectory.size() == 1) g.trajectory.poses[0].theta = 0.0;
    return g;
  }

 private:
  std::vector<Point2> waypoints_;
  bool odom_;
  double dt_;
  bool prepend_origin_;
  double goal_tolerance_;
  std::size_t horizon_;
  std::size_t progress_ = 0;
};

}  // namespace
}  // namespace saferpath

SAFERPATH_REGISTER_PLUGIN(saferpath::FixedGuidance, "fixed",
                          "A trajectory given in configuration (robot frame, or a route in the odom frame)")
