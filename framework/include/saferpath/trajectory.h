#pragma once
// Trajectory: a time-stamped sequence of poses tagged with the frame it is expressed in.

#include <string>
#include <vector>

#include "saferpath/geometry.h"

namespace saferpath {

// Which frame a trajectory's poses are expressed in.
enum class Frame {
  kRobot,  // robot frame at the capture pose (x forward, y left)
  kOdom,   // fixed odometry frame
};

const char* to_string(Frame frame);

// Replaces every heading by the direction of travel: theta_k = direction of segment k→k+1,
// the last pose keeps the previous segment's. Zero-length segments inherit the heading before
// them; leading ones take the first real direction; a trajectory that never moves keeps the
// first pose's heading everywhere.
void set_headings_from_geometry(std::vector<Pose2>& poses);

// Poses p_0..p_{n-1}, p_k reached at time k*dt after the capture time.
// A robot-frame trajectory is expressed in the robot frame at `capture_pose`, the odom pose
// at which the data it came from was captured. An odom-frame trajectory keeps `capture_pose`
// for reference (the robot's odom pose when it was produced). Plugins never guess frames:
// convert with to_odom()/to_robot().
struct Trajectory {
  Frame frame = Frame::kRobot;
  std::vector<Pose2> poses;
  double dt = 0.1;           // seconds between consecutive poses, > 0
  Pose2 capture_pose;        // odom pose of the robot at capture time

  bool empty() const { return poses.empty(); }
  std::size_t size() const { return poses.size(); }

  // True when every pose, dt and the capture pose are finite and dt > 0.
  bool is_finite() const;

  // The same trajectory expressed in the odom frame (a copy if already in odom).
  Trajectory to_odom() const;

  // The same trajectory expressed in the robot frame at odom pose `robot_pose`; the result's
  // capture_pose is `robot_pose`.
  Trajectory to_robot(const Pose2& robot_pose) const;

  // Path length along the positions, metres.
  double length() const;

  // See the free function set_headings_from_geometry().
  void set_headings_from_geometry() { saferpath::set_headings_from_geometry(poses); }

  // A trajectory of `points` (headings from geometry) in `frame`.
  static Trajectory from_points(const std::vector<Point2>& points, double dt, Frame frame,
                                const Pose2& capture_pose = {});
};

}  // namespace saferpath
