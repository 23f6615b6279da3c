#include "nomad_model.h"

#include <algorithm>
#include <filesystem>

#include "image_tensor.h"

namespace saferpath::nomad {

using models::ModelSpec;
using models::OnnxSession;

// epsilon(x_t, t) by the U-Net, the same conditioning for every sample.
class NomadModel::UnetPredictor final : public NoisePredictor {
 public:
  UnetPredictor(OnnxSession& unet, const NomadShape& shape, const std::vector<float>& condition) : unet_(unet) {
    const int s = static_cast<int>(shape.samples), d = static_cast<int>(condition.size());
    global_cond_.create(s, d, CV_32F);
    for (int i = 0; i < s; ++i) std::copy(condition.begin(), condition.end(), global_cond_.ptr<float>(i));
    const int dims[3] = {s, static_cast<int>(shape.waypoints), 2};
    sample_.create(3, dims, CV_32F);
  }

  void predict(const std::vector<float>& sample, int timestep, std::vector<float>& noise) override {
    std::copy(sample.begin(), sample.end(), sample_.ptr<float>());
    const cv::Mat t(1, 1, CV_32F, cv::Scalar(static_cast<float>(timestep)));
    unet_.set_input(0, sample_);
    unet_.set_input(1, t);
    unet_.set_input(2, global_cond_);
    const cv::Mat& out = unet_.forward()[0];
    const float* p = out.ptr<float>();
    noise.assign(p, p + out.total());
  }

 private:
  OnnxSession& unet_;
  cv::Mat global_cond_, sample_;
};

NomadModel::NomadModel(const std::string& folder, const NomadShape& shape, int diffusion_steps)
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
  encoder_ = std::make_unique<OnnxSession>(file("encoder.onnx"), encoder);
  condition_size_ = static_cast<std::size_t>(encoder_->output_shape(0)[1]);
  const auto d = static_cast<std::int64_t>(condition_size_);
  ModelSpec unet;
  unet.inputs = {{"sample", {s, t, 2}}, {"timestep", {1}}, {"global_cond", {s, d}}};
  unet.outputs = {{"noise_pred", {s, t, 2}}};
  unet_ = std::make_unique<OnnxSession>(file("unet.onnx"), unet);
  ModelSpec dist;
  dist.inputs = {{"obsgoal_cond", {1, d}}};
  dist.outputs = {{"dist", {1, 1}}};
  dist_ = std::make_unique<OnnxSession>(file("dist.onnx"), dist);
  zero_goal_ = models::zero_blob({1, 3, h, w});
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
  UnetPredictor predictor(*unet_, shape_, condition);
  return ddpm_sample(schedule_, predictor, std::move(x_init), noise);
}

std::vector<float> NomadModel::sample(const std::vector<float>& condition, GaussianSource& noise) {
  std::vector<float> x(shape_.samples * shape_.waypoints * 2);
  noise.fill(x);
  return sample(condition, std::move(x), noise);
}

}  // namespace saferpath::nomad
