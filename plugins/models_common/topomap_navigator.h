#pragma once
// Localisation on a topological map and the choice of the subgoal, as upstream navigate.py
// does it (docs/official-code.md §A.3 / §G.7; docs/algorithms.md, "Topological map").

#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace saferpath::models {

// The temporal distances a model predicts from the current observation context to nodes of
// the map. Implemented by each navigation model (and by scripted fakes in tests).
class NodeDistanceModel {
 public:
  virtual ~NodeDistanceModel();
  // Distances, in the model's temporal steps, from the current context to nodes first ... last
  // (inclusive), in node order: last - first + 1 values. May throw std::exception.
  virtual std::vector<double> distances(std::size_t first, std::size_t last) = 0;
};

// A NodeDistanceModel made of one network pass per node: `evaluate(i)` runs the network on the
// current context and node i, `distance_of(output)` reads its temporal distance. It keeps the
// outputs of the last window, so the chosen subgoal's output needs no second pass.
template <class Output>
class RecordingWindow final : public NodeDistanceModel {
 public:
  RecordingWindow(std::function<Output(std::size_t)> evaluate, std::function<double(const Output&)> distance_of)
      : evaluate_(std::move(evaluate)), distance_of_(std::move(distance_of)) {}

  std::vector<double> distances(std::size_t first, std::size_t last) override {
    outputs_.clear();
    first_ = first;
    std::vector<double> out;
    for (std::size_t i = first; i <= last; ++i) {
      outputs_.push_back(evaluate_(i));
      out.push_back(distance_of_(outputs_.back()));
    }
    return out;
  }
  // The output for `node`: the last distances() call's when it covered the node, else one new
  // network pass (the window was localised by another model, e.g. odometry).
  const Output& output_for(std::size_t node) {
    if (node >= first_ && node - first_ < outputs_.size()) return outputs_[node - first_];
    outputs_.clear();
    first_ = node;
    outputs_.push_back(evaluate_(node));
    return outputs_.back();
  }

 private:
  std::function<Output(std::size_t)> evaluate_;
  std::function<double(const Output&)> distance_of_;
  std::size_t first_ = 0;
  std::vector<Output> outputs_;
};

// Which upstream rule picks the subgoal from the window's distances.
enum class SubgoalRule {
  // NoMaD: closest = start + argmin; subgoal = the next node when d_min < close_threshold.
  kNomad,
  // GNM / ViNT: when d_min > close_threshold the closest node is the subgoal; otherwise the
  // next node is, and it also becomes the closest node.
  kGnmVint,
};

// No defaults here: topomap_settings() (navigation_parameters.h) fills every field from the schema.
struct TopomapSettings {
  std::size_t radius{};        // r: the window is [closest - r, closest + r + 1] within [0, goal]
  double close_threshold{};  // temporal steps
  std::int64_t goal_node{};   // -1 = the last node
  // < 0: the goal is reached when the closest node becomes the goal node (upstream: already when
  // the node before it is within close_threshold). >= 0: only when the goal node itself is in the
  // window with a predicted distance <= goal_threshold (temporal steps).
  double goal_threshold{};
};

// What one localisation step found (node indices are absolute).
struct TopomapStep {
  std::size_t first = 0, last = 0;  // the window searched, inclusive
  std::vector<double> distances;    // the model's distances to nodes first ... last
  std::size_t nearest = 0;          // first + argmin (first minimum)
  std::size_t subgoal = 0;          // the node whose prediction / conditioning is used
  std::size_t closest = 0;          // the closest node after the update
  bool goal_reached = false;        // closest == goal node
};

// The node `goal_node` names in a map of `node_count` nodes (-1 = the last), for every navigator.
// Throws std::invalid_argument when it is neither -1 nor in [0, node_count).
std::size_t resolve_goal_node(std::int64_t goal_node, std::size_t node_count);

// The upstream state machine: starts at node 0; each step searches the window around the
// closest node, updates it and picks the subgoal. Not thread-safe.
class TopomapNavigator {
 public:
  // Throws std::invalid_argument when node_count is 0 or goal_node is not -1 or in [0, node_count).
  TopomapNavigator(std::size_t node_count, TopomapSettings settings, SubgoalRule rule);

  // One localisation step with `model`. Throws what the model throws, or std::runtime_error
  // when it returns the wrong number of (or non-finite) distances; the state is then unchanged.
  TopomapStep step(NodeDistanceModel& model);

  std::size_t closest_node() const { return closest_; }
  std::size_t goal_node() const { return goal_; }
  std::size_t node_count() const { return node_count_; }
  void reset() { closest_ = 0; }

 private:
  std::size_t node_count_;
  TopomapSettings settings_;
  SubgoalRule rule_;
  std::size_t goal_;
  std::size_t closest_ = 0;
};

}  // namespace saferpath::models
