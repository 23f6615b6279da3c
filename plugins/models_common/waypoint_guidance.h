#pragma once
// The GNM and ViNT guidance sources: the same tensor interface and the same upstream
// deployment logic, with each model's defaults (docs/algorithms.md, "Learned guidance").

#include <memory>
#include <string>
#include <vector>

#include "action_decoding.h"
#include "context_queue.h"
#include "navigation_parameters.h"
#include "saferpath/guidance_source.h"
#include "saferpath/parameters.h"
#include "saferpath/plugin_context.h"
#include "topological_map.h"
#include "topomap_navigator.h"
#include "waypoint_network.h"

namespace saferpath::models {

// propose(): pushes the frame into the context queue (kNoGuidance until context + 1 frames
// are queued); localises with the GNM/ViNT rule on the network's predicted distance to every
// topomap node of the navigator's window (one forward per node; `localisation: visual`) or on
// the odometry's distance to the nodes' recorded poses (`odometry`: one forward, for the
// subgoal); returns the subgoal's
// waypoints as a metric robot-frame trajectory (origin + `waypoints` poses), goal_reached when
// the closest node is the goal node.
// Construction loads and checks the model and the topomap; errors name the file or folder.
class WaypointGuidance : public GuidanceSource {
 public:
  static ParameterSchema schema(const ModelDefaults& defaults);
  WaypointGuidance(const Parameters& parameters, const PluginContext& context);

  Guidance propose(const Observation& observation) override;
  void reset() override;

 private:
  std::unique_ptr<WaypointNetwork> network_;
  std::unique_ptr<TopologicalMap> topomap_;
  std::vector<cv::Mat> node_planes_;  // preprocessed topomap images
  std::unique_ptr<TopomapNavigator> navigator_;
  std::unique_ptr<OdometryNavigator> odometry_;  // null: visual localisation
  ContextQueue queue_;
  MetricSettings metric_;
  HeadingSource heading_;
  Logger logger_;
};

}  // namespace saferpath::models
