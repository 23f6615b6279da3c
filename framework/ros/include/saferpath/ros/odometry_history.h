#pragma once
// Odometry over time: the robot state at a camera frame's stamp, interpolated between the
// odometry messages around it (bag replay, and the node's state at capture).

#include <deque>
#include <vector>

#include "saferpath/command.h"

namespace saferpath::ros1 {

// The robot state at `time` from `odometry` (sorted by time): linear interpolation between the
// two messages around it (the yaw along the shorter arc); the last message for up to
// `max_extrapolation` seconds after it. False when `time` is before the first message or too
// long after the last.
bool odometry_at(const std::vector<RobotState>& odometry, double time, double max_extrapolation, RobotState& state);

// The odometry of the last `span` seconds (by message time), for the state at a frame's stamp.
// Not thread-safe.
class OdometryHistory {
 public:
  explicit OdometryHistory(double span) : span_(span) {}
  // Adds a state stamped `state.time`; one older than the newest starts the history over (a
  // clock that jumped back: a bag looped, a simulation restarted).
  void add(const RobotState& state);
  // odometry_at() over the history.
  bool at(double time, double max_extrapolation, RobotState& state) const;
  bool empty() const { return states_.empty(); }

 private:
  double span_;
  std::vector<RobotState> states_;
};

}  // namespace saferpath::ros1
