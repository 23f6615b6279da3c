#pragma once
// NoMaD's three networks as deployment runs them: the vision encoder (context + goal + goal
// mask -> conditioning vector), the distance head, and the noise-prediction U-Net driven by the
// DDPM sampler (docs/official-code.md §G.3, §G.5).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "ddpm.h"
#include "inference_session.h"

namespace saferpath::nomad {

// Shapes of the three graphs (upstream: 96x96 images, context 3, 8 waypoints, 8 samples).
struct NomadShape {
  cv::Size image{96, 96};
  std::size_t context = 3;
  std::size_t waypoints = 8;  // T, len_traj_pred
  std::size_t samples = 8;    // S, the U-Net's batch
};

// Loads <folder>/encoder.onnx, <folder>/unet.onnx and <folder>/dist.onnx and checks them:
//   encoder: obs_img [1, 3*(context+1), H, W], goal_img [1, 3, H, W], goal_mask [1]
//            -> obsgoal_cond [1, D] (D found in the file);
//   unet:    sample [S, T, 2], timestep [1], global_cond [S, D] -> noise_pred [S, T, 2];
//   dist:    obsgoal_cond [1, D] -> dist [1, 1].
// On the torch back end, the TorchScript twins encoder.torchscript, ... with the same interfaces.
// Throws std::runtime_error naming the file as the back end's session does.
// Thread-safety: one thread at a time.
class NomadModel {
 public:
  NomadModel(const std::string& folder, const NomadShape& shape, int diffusion_steps = 10,
             const models::BackendOptions& backend = {});

  // The conditioning vector (D values) of the context stack `observation` ([1, 3*(c+1), H, W])
  // with the goal image planes `goal` (goal mask 0), or with the goal masked (empty `goal`:
  // goal mask 1, the goal input zeros — ignored by the masked network).
  std::vector<float> encode(const cv::Mat& observation, const cv::Mat& goal);

  // The U-Net's noise prediction for `sample` (S x T x 2) at `timestep` with per-sample
  // conditioning `global_cond` (S x D, row-major): S x T x 2 values.
  std::vector<float> predict_noise(const std::vector<float>& sample, int timestep,
                                   const std::vector<float>& global_cond);

  // Temporal distance (steps) predicted from a conditioning vector.
  double distance(const std::vector<float>& condition);

  // S normalised action samples (S x T x 2, row-major) conditioned on `condition` (the same for
  // every sample), by the DDPM reverse process from `x_init` (S*T*2 values) with step noise
  // from `noise`. ddpm_sample() errors propagate.
  std::vector<float> sample(const std::vector<float>& condition, std::vector<float> x_init, GaussianSource& noise);
  // The same with x_init drawn from `noise` first (diffusers' order).
  std::vector<float> sample(const std::vector<float>& condition, GaussianSource& noise);

  std::size_t condition_size() const { return condition_size_; }
  const NomadShape& shape() const { return shape_; }
  const DdpmSchedule& schedule() const { return schedule_; }

 private:
  class UnetPredictor;

  NomadShape shape_;
  DdpmSchedule schedule_;
  std::unique_ptr<models::InferenceSession> encoder_, unet_, dist_;
  std::size_t condition_size_ = 0;
  cv::Mat zero_goal_;
};

}  // namespace saferpath::nomad
