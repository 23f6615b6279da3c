#include "saferpath/trajectory.h"

#include <cmath>

namespace saferpath {

const char* to_string(Frame frame) { return frame == Frame::kRobot ? "robot" : "odom"; }

bool Trajectory::is_finite() const {
  if (!std::isfinite(dt) || dt <= 0.0 || !saferpath::is_finite(capture_pose)) return false;
  for (const Pose2& p : poses)
    if (!saferpath::is_finite(p)) return false;
  return true;
}

Trajectory Trajectory::to_odom() const {
  if (frame == Frame::kOdom) return *this;
  Trajectory out = *this;
  out.frame = Frame::kOdom;
  for (Pose2& p : out.poses) p = capture_pose.compose(p);
  return out;
}

Trajectory Trajectory::to_robot(const Pose2& robot_pose) const {
  Trajectory odom = to_odom();
  const Pose2 inverse = robot_pose.inverse();
  odom.frame = Frame::kRobot;
  odom.capture_pose = robot_pose;
  for (Pose2& p : odom.poses) p = inverse.compose(p);
  return odom;
}

double Trajectory::length() const {
  double total = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i)
    total += std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y);
  return total;
}

void set_headings_from_geometry(std::vector<Pose2>& poses) {
  const std::size_t n = poses.size();
  if (n < 2) return;
  double heading = poses[0].theta;
  bool moved = false;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double dx = poses[i + 1].x - poses[i].x, dy = poses[i + 1].y - poses[i].y;
    if (dx * dx + dy * dy > 1e-18) {
      heading = std::atan2(dy, dx);
      if (!moved)
        for (std::size_t j = 0; j < i; ++j) poses[j].theta = heading;  // leading zero-length segments
      moved = true;
    }
    poses[i].theta = heading;
  }
  poses[n - 1].theta = heading;
}

Trajectory Trajectory::from_points(const std::vector<Point2>& points, double dt, Frame frame,
                                   const Pose2& capture_pose) {
  Trajectory t;
  t.frame = frame;
  t.dt = dt;
  t.capture_pose = capture_pose;
  t.poses.reserve(points.size());
  for (const Point2& p : points) t.poses.push_back({p.x, p.y, 0.0});
  t.set_headings_from_geometry();
  return t;
}

}  // namespace saferpath
