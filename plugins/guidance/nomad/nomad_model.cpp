#include "nomad_model.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "image_tensor.h"

namespace saferpath::nomad {

using models::ModelSpec;

// epsilon(x_t, t) by the U-Net, the same conditioning for every sample.
class NomadModel::UnetPredictor final : public NoisePredictor {
 public:
  UnetPredictor(NomadModel& model, const std::vector<float>& condition) : model_(model) {
    for (std::size_t i = 0; i < model.shape_.samples; ++i)
      global_cond_.insert(global_cond_.end(), condition.begin(), condition.end());
  }
  void predict(const std::vector<float>& sample, int timestep, std::vector<float>& noise) override {
    noise = model_.predict_noise(sample, timestep, global_cond_);
  }

 private:
  NomadModel& model_;
  std::vector<float> global_cond_;
};

NomadModel::NomadModel(const std::string& folder, const NomadShape& shape, int diffusion_steps,
                       const models::BackendOptions& backend)
    : shape_(shape), schedule_(diffusion_steps) {
  namespace fs = std::filesystem;
  const auto file = [&](const char* name) { return (fs::path(folder) / name).string(); };
  const std::int64_t h = shape.image.height, w = shape.image.width;
  const auto s = static_cast<std::int64_t>(shape.samples), t = static_cast<std::int64_t>(shape.waypoints);
  ModelSpec encoder;
  encoder.inputs = {{"obs_img", {1, 3 * static_cast<std::int64_t>(shape.context + 1), h, w}},
                    {"goal_img", {1, 3, h, w}},
                    {"goal_mask", {1}}};
  encoder.outputs = {{"obsgoal_cond", {1, -1}}};
  encoder_ = models::open_session(file("encoder.onnx"), encoder, backend);
  condition_size_ = static_cast<std::size_t>(encoder_->output_shape(0)[1]);
  const auto d = static_cast<std::int64_t>(condition_size_);
  ModelSpec unet;
  unet.inputs = {{"sample", {s, t, 2}}, {"timestep", {1}}, {"global_cond", {s, d}}};
  unet.outputs = {{"noise_pred", {s, t, 2}}};
  unet_ = models::open_session(file("unet.onnx"), unet, backend);
  ModelSpec dist;
  dist.inputs = {{"obsgoal_cond", {1, d}}};
  dist.outputs = {{"dist", {1, 1}}};
  dist_ = models::open_session(file("dist.onnx"), dist, backend);
  zero_goal_ = models::zero_blob({1, 3, h, w});
}

std::vector<float> NomadModel::predict_noise(const std::vector<float>& sample, int timestep,
                                             const std::vector<float>& global_cond) {
  const int s = static_cast<int>(shape_.samples), d = static_cast<int>(condition_size_);
  const int dims[3] = {s, static_cast<int>(shape_.waypoints), 2};
  if (sample.size() != static_cast<std::size_t>(dims[0] * dims[1] * 2) ||
      global_cond.size() != static_cast<std::size_t>(s * d))
    throw std::invalid_argument("NoMaD U-Net: sample or global_cond of the wrong size");
  // Views of the caller's data: OpenCV copies inputs at setInput.
  unet_->set_input(0, cv::Mat(3, dims, CV_32F, const_cast<float*>(sample.data())));
  unet_->set_input(1, cv::Mat(1, 1, CV_32F, cv::Scalar(static_cast<float>(timestep))));
  unet_->set_input(2, cv::Mat(s, d, CV_32F, const_cast<float*>(global_cond.data())));
  const cv::Mat& out = unet_->forward()[0];
  const float* p = out.ptr<float>();
  return std::vector<float>(p, p + out.total());
}

std::vector<float> NomadModel::encode(const cv::Mat& observation, const cv::Mat& goal) {
  encoder_->set_input(0, observation);
  encoder_->set_input(1, goal.empty() ? zero_goal_ : models::stack_planes({goal}));
  encoder_->set_input(2, cv::Mat(1, 1, CV_32F, cv::Scalar(goal.empty() ? 1.0f : 0.0f)));
  const cv::Mat& out = encoder_->forward()[0];
  const float* p = out.ptr<float>();
  return std::vector<float>(p, p + out.total());
}

double NomadModel::distance(const std::vector<float>& condition) {
  cv::Mat c(1, static_cast<int>(condition.size()), CV_32F);
  std::copy(condition.begin(), condition.end(), c.ptr<float>());
  dist_->set_input(0, c);
  return static_cast<double>(dist_->forward()[0].ptr<float>()[0]);
}

std::vector<float> NomadModel::sample(const std::vector<float>& condition, std::vector<float> x_init,
                                      GaussianSource& noise) {
  UnetPredictor predictor(*this, condition);
  return ddpm_sample(schedule_, predictor, std::move(x_init), noise);
}

std::vector<float> NomadModel::sample(const std::vector<float>& condition, GaussianSource& noise) {
  std::vector<float> x(shape_.samples * shape_.waypoints * 2);
  noise.fill(x);
  return sample(condition, std::move(x), noise);
}

}  // namespace saferpath::nomad
