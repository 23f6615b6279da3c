#include "waypoint_guidance.h"

#include <sstream>
#include <stdexcept>

#include "image_tensor.h"

namespace saferpath::models {

ParameterSchema WaypointGuidance::schema(const ModelDefaults& defaults) {
  ParameterSchema s;
  s.add_path("model", "",
             "ONNX file of the network (tools/export_onnx.py; docs/models.md); the torch back end "
             "reads its TorchScript twin beside it")
      .required();
  add_backend_parameters(s);
  add_input_parameters(s, defaults);
  add_topomap_parameters(s);
  add_metric_parameters(s);
  s.add_enum("heading", "geometry", {"geometry", "model"},
             "Waypoint headings: geometry = direction of travel (official SaferPath); model = the network's "
             "normalised (cos, sin)");
  return s;
}

WaypointGuidance::WaypointGuidance(const Parameters& p, const PluginContext& context)
    : queue_(
          static_cast<std::size_t>(p.get_int("context_size")),
          [size = input_size(p)](const cv::Mat& rgb) { return image_planes(rgb, size, Resize::kArea); },
          static_cast<std::size_t>(p.get_int("context_stride"))),
      metric_(metric_settings(p, *context.robot)),
      heading_(p.get_enum("heading") == "model" ? HeadingSource::kModel : HeadingSource::kGeometry),
      logger_(context.logger) {
  const cv::Size size = input_size(p);
  network_ =
      std::make_unique<WaypointNetwork>(p.get_path("model"), size, static_cast<std::size_t>(p.get_int("context_size")),
                                        static_cast<std::size_t>(p.get_int("waypoints")), backend_options(p));
  const std::string folder = topomap_folder(p, context.mission);
  if (folder.empty())
    p.fail("topomap",
           "is required: name a topomap folder, or run in an experiment whose `topomap:` section "
           "records one per trial");
  topomap_ = std::make_unique<TopologicalMap>(folder);
  for (std::size_t i = 0; i < topomap_->size(); ++i)
    node_planes_.push_back(image_planes(topomap_->node(i), size, Resize::kArea));
  try {
    navigator_ = std::make_unique<TopomapNavigator>(topomap_->size(), topomap_settings(p), SubgoalRule::kGnmVint);
  } catch (const std::invalid_argument& e) {
    p.fail("goal_node", std::string(e.what()) + " (topomap " + topomap_->folder() + ")");
  }
  odometry_ = odometry_navigator(p, *topomap_, metric_.scale);
  logger_.info("model ", network_->path(), "; topomap ", topomap_->folder(), " with ", topomap_->size(),
               " nodes, goal node ", navigator_->goal_node(), ", ", odometry_ ? "odometry" : "visual", " localisation");
}

void WaypointGuidance::reset() {
  queue_.clear();
  navigator_->reset();
  if (odometry_) odometry_->reset();
}

Guidance WaypointGuidance::propose(const Observation& observation) {
  Guidance g;
  if (odometry_ && !odometry_->anchored()) odometry_->anchor(observation.state.pose);
  queue_.push(observation);
  if (!queue_.ready()) {
    g.status = Guidance::Status::kNoGuidance;
    g.message = "context queue filling (" + std::to_string(queue_.size()) + " of " + std::to_string(queue_.capacity()) +
                " frames)";
    return g;
  }
  const cv::Mat stack = stack_planes(queue_.frames());
  RecordingWindow<WaypointNetwork::Prediction> window(
      [&](std::size_t node) { return network_->predict(stack, node_planes_.at(node)); },
      [](const WaypointNetwork::Prediction& p) { return p.distance; });
  const TopomapStep step = odometry_ ? odometry_->step(observation.state.pose) : navigator_->step(window);
  const WaypointNetwork::Prediction& chosen = window.output_for(step.subgoal);
  g.trajectory =
      to_metric(decode_gnm_vint(chosen.action.data(), network_->waypoints(), heading_), metric_.scale, metric_.dt);
  g.trajectory.capture_pose = observation.state.pose;
  g.goal_reached = step.goal_reached;
  std::ostringstream m;
  m << "closest node " << step.closest << " of " << navigator_->goal_node() << ", subgoal " << step.subgoal
    << ", distance " << step.distances[step.nearest - step.first];
  g.message = m.str();
  if (logger_.enabled(LogLevel::kDebug)) logger_.debug("frame ", observation.sequence, ": ", g.message);
  return g;
}

}  // namespace saferpath::models
