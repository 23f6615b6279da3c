#pragma once
// Planar geometry value types shared by every stage.
// Conventions (docs/architecture.md): SI units, angles in radians, CCW positive.
// Robot frame: x forward, y left. Odom frame: fixed world frame of odometry.

#include <cmath>

namespace saferpath {

// Wraps an angle to [-pi, pi). Non-finite input is returned unchanged.
double wrap_angle(double angle);

// A point in a plane, metres; the frame is given by context.
struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

inline Point2 operator+(Point2 a, Point2 b) { return {a.x + b.x, a.y + b.y}; }
inline Point2 operator-(Point2 a, Point2 b) { return {a.x - b.x, a.y - b.y}; }
inline Point2 operator*(double s, Point2 a) { return {s * a.x, s * a.y}; }
inline double norm(Point2 a) { return std::hypot(a.x, a.y); }
inline bool is_finite(Point2 a) { return std::isfinite(a.x) && std::isfinite(a.y); }

// A planar pose: position (metres) and heading theta (radians, CCW from the frame's x axis).
// As a transform, Pose2 P maps points of its own (child) frame into its parent frame.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Point2 position() const { return {x, y}; }

  // Pose composition: (this ∘ child) expresses `child`, given in this pose's frame, in the
  // parent frame. Heading is wrapped to [-pi, pi).
  Pose2 compose(const Pose2& child) const;

  // Inverse transform: inverse().compose(*this) is the identity.
  Pose2 inverse() const;

  // Maps a point of this pose's frame into the parent frame.
  Point2 transform(Point2 p) const;

  // Maps a point of the parent frame into this pose's frame.
  Point2 inverse_transform(Point2 p) const;
};

// An axis-aligned rectangle, metres. Empty when min > max.
struct Bounds2 {
  Point2 min{1.0, 1.0};
  Point2 max{-1.0, -1.0};

  bool empty() const { return min.x > max.x || min.y > max.y; }
  bool contains(Point2 p) const { return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y; }
  // The smallest rectangle containing this one and `other`.
  Bounds2 united(const Bounds2& other) const;
};

inline bool is_finite(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

}  // namespace saferpath
