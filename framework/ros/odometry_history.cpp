#include "saferpath/ros/odometry_history.h"

#include <algorithm>

#include "saferpath/geometry.h"

namespace saferpath::ros1 {

bool odometry_at(const std::vector<RobotState>& odometry, double time, double max_extrapolation, RobotState& state) {
  if (odometry.empty() || time < odometry.front().time) return false;
  const auto after = std::upper_bound(odometry.begin(), odometry.end(), time,
                                      [](double t, const RobotState& s) { return t < s.time; });
  if (after == odometry.end()) {
    if (time - odometry.back().time > max_extrapolation) return false;
    state = odometry.back();
  } else {
    const RobotState& a = *(after - 1);
    const RobotState& b = *after;
    const double span = b.time - a.time;
    const double w = span > 0.0 ? (time - a.time) / span : 0.0;
    state = a;
    state.pose.x = a.pose.x + w * (b.pose.x - a.pose.x);
    state.pose.y = a.pose.y + w * (b.pose.y - a.pose.y);
    state.pose.theta = wrap_angle(a.pose.theta + w * wrap_angle(b.pose.theta - a.pose.theta));
    state.v = a.v + w * (b.v - a.v);
    state.omega = a.omega + w * (b.omega - a.omega);
  }
  state.time = time;
  return true;
}

void OdometryHistory::add(const RobotState& state) {
  if (!states_.empty() && state.time < states_.back().time) states_.clear();
  states_.push_back(state);
  const auto first_kept = std::find_if(states_.begin(), states_.end(),
                                       [&](const RobotState& s) { return s.time >= state.time - span_; });
  states_.erase(states_.begin(), first_kept);
}

bool OdometryHistory::at(double time, double max_extrapolation, RobotState& state) const {
  return odometry_at(states_, time, max_extrapolation, state);
}

}  // namespace saferpath::ros1
