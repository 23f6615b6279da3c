#pragma once
// A GNM or ViNT network: the context stack and a goal image in, the temporal distance to the
// goal and the raw waypoint predictions out.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "inference_session.h"

namespace saferpath::models {

// Loads the network (the ONNX file, or its TorchScript twin on the torch back end) with inputs obs_img [1,
// 3*(context+1), H, W] and goal_img [1, 3, H, W] and outputs dist [1, 1] and action [1, waypoints, 4] (raw: before the
// cumulative sum and the (cos, sin) normalisation, which decode_gnm_vint() applies). Throws std::runtime_error as
// OnnxSession does when the file is missing or has another interface. Thread-safety: one thread at a time.
class WaypointNetwork {
 public:
  struct Prediction {
    double distance = 0.0;      // temporal steps to the goal
    std::vector<float> action;  // waypoints x 4 values (dx, dy, c, s), row-major
  };

  WaypointNetwork(const std::string& path, cv::Size image, std::size_t context, std::size_t waypoints,
                  const BackendOptions& backend = {});

  // `observation`: the [1, 3*(context+1), H, W] stack (stack_planes of the context queue);
  // `goal`: the goal's image_planes(). Throws std::runtime_error when inference fails.
  Prediction predict(const cv::Mat& observation, const cv::Mat& goal);

  std::size_t waypoints() const { return waypoints_; }
  const std::string& path() const { return session_->path(); }

 private:
  std::unique_ptr<InferenceSession> session_;
  std::size_t waypoints_;
};

}  // namespace saferpath::models
