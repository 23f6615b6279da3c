#include "waypoint_network.h"

#include <cstdint>

#include "image_tensor.h"

namespace saferpath::models {
namespace {

ModelSpec waypoint_spec(cv::Size image, std::size_t context, std::size_t waypoints) {
  const std::int64_t h = image.height, w = image.width;
  ModelSpec spec;
  spec.inputs = {{"obs_img", {1, 3 * static_cast<std::int64_t>(context + 1), h, w}}, {"goal_img", {1, 3, h, w}}};
  spec.outputs = {{"dist", {1, 1}}, {"action", {1, static_cast<std::int64_t>(waypoints), 4}}};
  return spec;
}

}  // namespace

WaypointNetwork::WaypointNetwork(const std::string& path, cv::Size image, std::size_t context, std::size_t waypoints,
                                 const BackendOptions& backend)
    : session_(open_session(path, waypoint_spec(image, context, waypoints), backend)), waypoints_(waypoints) {}

WaypointNetwork::Prediction WaypointNetwork::predict(const cv::Mat& observation, const cv::Mat& goal) {
  session_->set_input(0, observation);
  session_->set_input(1, stack_planes({goal}));
  const std::vector<cv::Mat>& out = session_->forward();
  Prediction p;
  p.distance = static_cast<double>(out[0].ptr<float>()[0]);
  const float* a = out[1].ptr<float>();
  p.action.assign(a, a + 4 * waypoints_);
  return p;
}

}  // namespace saferpath::models
