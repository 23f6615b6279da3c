#include "topomap_navigator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace saferpath::models {

NodeDistanceModel::~NodeDistanceModel() = default;

std::size_t resolve_goal_node(std::int64_t goal_node, std::size_t node_count) {
  const std::int64_t n = static_cast<std::int64_t>(node_count);
  if (goal_node < -1 || goal_node >= n)
    throw std::invalid_argument("goal_node " + std::to_string(goal_node) + " is not -1 or a node in [0, " +
                                std::to_string(n - 1) + "]");
  return goal_node == -1 ? node_count - 1 : static_cast<std::size_t>(goal_node);
}

TopomapNavigator::TopomapNavigator(std::size_t node_count, TopomapSettings settings, SubgoalRule rule)
    : node_count_(node_count), settings_(settings), rule_(rule) {
  if (node_count_ == 0) throw std::invalid_argument("the topological map has no nodes");
  goal_ = resolve_goal_node(settings_.goal_node, node_count_);
}

TopomapStep TopomapNavigator::step(NodeDistanceModel& model) {
  TopomapStep s;
  const std::size_t r = settings_.radius;
  s.first = closest_ > r ? closest_ - r : 0;
  s.last = std::min(closest_ + r + 1, goal_);
  // closest <= goal always holds, so first <= closest <= last.
  const std::size_t count = s.last - s.first + 1;
  s.distances = model.distances(s.first, s.last);
  if (s.distances.size() != count)
    throw std::runtime_error("topomap: the model returned " + std::to_string(s.distances.size()) + " distances for " +
                             std::to_string(count) + " nodes");
  for (double d : s.distances)
    if (!std::isfinite(d)) throw std::runtime_error("topomap: the model returned a non-finite distance");
  const std::size_t min_idx =
      static_cast<std::size_t>(std::min_element(s.distances.begin(), s.distances.end()) - s.distances.begin());
  const double d_min = s.distances[min_idx];
  s.nearest = s.first + min_idx;
  if (rule_ == SubgoalRule::kNomad) {
    s.closest = s.nearest;
    s.subgoal = s.first + std::min(min_idx + (d_min < settings_.close_threshold ? 1 : 0), count - 1);
  } else if (d_min > settings_.close_threshold) {
    s.closest = s.nearest;
    s.subgoal = s.nearest;
  } else {
    s.subgoal = s.first + std::min(min_idx + 1, count - 1);
    s.closest = std::min(s.nearest + 1, goal_);
  }
  closest_ = s.closest;
  if (settings_.goal_threshold < 0.0) {
    s.goal_reached = closest_ == goal_;
  } else {
    s.goal_reached = s.last == goal_ && s.distances.back() <= settings_.goal_threshold;
  }
  return s;
}

}  // namespace saferpath::models
