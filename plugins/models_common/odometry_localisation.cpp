#include "odometry_localisation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace saferpath::models {

OdometryNavigator::OdometryNavigator(std::vector<Pose2> node_poses, OdometryNavigatorSettings settings)
    : nodes_(std::move(node_poses)), settings_(settings) {
  if (nodes_.empty()) throw std::invalid_argument("odometry localisation needs the nodes' recorded poses");
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (!is_finite(nodes_[i]))
      throw std::invalid_argument("odometry localisation: node " + std::to_string(i) + " has a non-finite pose");
  goal_ = resolve_goal_node(settings_.goal_node, nodes_.size());
  if (!std::isfinite(settings_.lookahead) || settings_.lookahead < 0.0)
    throw std::invalid_argument("odometry localisation: the subgoal lookahead must be finite and >= 0");
  if (!std::isfinite(settings_.metres_per_step) || !(settings_.metres_per_step > 0.0))
    throw std::invalid_argument("odometry localisation: metres per step must be finite and > 0");
  arc_.assign(nodes_.size(), 0.0);
  for (std::size_t i = 1; i < nodes_.size(); ++i)
    arc_[i] = arc_[i - 1] + norm(nodes_[i].position() - nodes_[i - 1].position());
}

void OdometryNavigator::anchor(const Pose2& odom_pose) {
  if (!is_finite(odom_pose)) throw std::invalid_argument("odometry localisation: non-finite anchor pose");
  map_from_odom_ = nodes_.front().compose(odom_pose.inverse());
  anchored_ = true;
}

void OdometryNavigator::reset() {
  anchored_ = false;
  closest_ = 0;
  progress_ = 0.0;
}

TopomapStep OdometryNavigator::step(const Pose2& odom_pose) {
  if (!anchored_) throw std::logic_error("odometry localisation: step() before anchor()");
  if (!is_finite(odom_pose)) throw std::invalid_argument("odometry localisation: non-finite odometry pose");
  const Point2 p = map_from_odom_.transform(odom_pose.position());
  const std::size_t r = settings_.radius;
  TopomapStep s;
  s.first = closest_ > r ? closest_ - r : 0;
  s.last = std::min(closest_ + r + 1, goal_);
  // Segments (j, j + 1) for j in [first, last - 1]; none when the window is one node.
  double best = INFINITY, progress = arc_[s.first];
  std::size_t closest = s.first;
  for (std::size_t j = s.first; j < s.last; ++j) {
    const Point2 a = nodes_[j].position(), b = nodes_[j + 1].position();
    const Point2 ab = b - a;
    const double length2 = ab.x * ab.x + ab.y * ab.y;
    const Point2 ap = p - a;
    const double t = length2 > 0.0 ? std::clamp((ap.x * ab.x + ap.y * ab.y) / length2, 0.0, 1.0) : 0.0;
    const double d = norm(p - (a + t * ab));
    if (d < best) {
      best = d;
      progress = arc_[j] + t * (arc_[j + 1] - arc_[j]);
      closest = t < 0.5 ? j : j + 1;
    }
  }
  for (std::size_t i = s.first; i <= s.last; ++i)
    s.distances.push_back(norm(nodes_[i].position() - p) / settings_.metres_per_step);
  s.nearest = closest;
  s.closest = closest;
  s.subgoal = goal_;
  for (std::size_t i = closest; i <= goal_; ++i)
    if (arc_[i] >= progress + settings_.lookahead) {
      s.subgoal = i;
      break;
    }
  s.goal_reached = settings_.goal_distance < 0.0 ? closest == goal_
                                                 : norm(nodes_[goal_].position() - p) <= settings_.goal_distance;
  closest_ = closest;
  position_ = p;
  progress_ = progress;
  return s;
}

}  // namespace saferpath::models
