// Each network's golden outputs (PyTorch, tests/fixtures/models) reproduced from the raw PNGs
// through our preprocessing on both inference back ends (OpenCV DNN on the ONNX graph, libtorch
// on its TorchScript twin): GNM, ViNT, NoMaD (encoder both masks, distance head, U-Net, a whole
// DDPM run with the golden noise) and Depth-Anything-V2.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "action_decoding.h"
#include "depth_anything_network.h"
#include "image_tensor.h"
#include "model_fixtures.h"
#include "nomad_model.h"
#include "waypoint_network.h"

namespace saferpath {
namespace {

using test::flat;
using test::golden;

double max_abs_difference(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    worst = std::max(worst, std::abs(static_cast<double>(a[i]) - b[i]));
  return worst;
}

cv::Mat context_stack(const nlohmann::json& frames, cv::Size size, const std::string& root = test::fixture_root()) {
  std::vector<cv::Mat> planes;
  for (const auto& f : frames) {
    const cv::Mat rgb = test::rgb_in(root, f.get<std::string>());
    EXPECT_FALSE(rgb.empty()) << f;
    planes.push_back(models::image_planes(rgb, size, models::Resize::kArea));
  }
  return models::stack_planes(planes);
}

// A golden model: its root folder (fixtures or the shipped sim-trained models), name and the
// back end that runs it.
struct GoldenModel {
  const char* set;  // "fixture" or "sim"
  const char* name;
  models::Backend backend = models::Backend::kOpenCv;
  std::string root() const { return std::string(set) == "sim" ? test::sim_model_root() : test::fixture_root(); }
  models::BackendOptions options() const { return {backend, 1}; }
};

std::string golden_name(const ::testing::TestParamInfo<GoldenModel>& info) {
  return std::string(info.param.set) + "_" + info.param.name +
         (info.param.backend == models::Backend::kTorch ? "_torch" : "_opencv");
}

// True for the torch back end in a build without libtorch: its cases are skipped there (the
// opencv ones still run).
bool not_built(models::Backend backend) {
  return backend == models::Backend::kTorch && !models::torch_backend_available();
}

// True for a torch case of a shipped sim model whose twin has not been derived: models/sim's
// twins come from best.pt, which only a training run's folder has (docs/models.md, "Inference
// back ends"); the fixtures' twins are committed and always run.
bool no_sim_twin(const GoldenModel& m, const std::string& onnx) {
  return m.backend == models::Backend::kTorch && std::string(m.set) == "sim" &&
         !std::filesystem::exists(models::torchscript_path(onnx));
}

constexpr models::Backend kTorch = models::Backend::kTorch;

class WaypointGolden : public ::testing::TestWithParam<GoldenModel> {};

TEST_P(WaypointGolden, DistanceAndRawActionsMatch) {
  if (not_built(GetParam().backend)) GTEST_SKIP() << "this build has no libtorch back end";
  const std::string root = GetParam().root();
  if (no_sim_twin(GetParam(), root + GetParam().name + "/model.onnx"))
    GTEST_SKIP() << "no TorchScript twin of models/sim/" << GetParam().name
                 << " (tools/export_torchscript.py needs best.pt)";
  const nlohmann::json g = test::golden_in(root, GetParam().name);
  const cv::Size size(g["model"]["image_size"][0], g["model"]["image_size"][1]);
  const std::size_t context = g["model"]["context_size"], steps = g["model"]["len_traj_pred"];
  const double tolerance = g["tolerance"];
  models::WaypointNetwork net(root + GetParam().name + "/model.onnx", size, context, steps, GetParam().options());
  const cv::Mat goal = models::image_planes(test::rgb_in(root, g["inputs"]["goal"]), size, models::Resize::kArea);
  const models::WaypointNetwork::Prediction p = net.predict(context_stack(g["inputs"]["frames"], size, root), goal);
  EXPECT_NEAR(p.distance, g["dist"].get<double>(), tolerance);
  EXPECT_LE(max_abs_difference(p.action, flat(g["action_raw"])), tolerance);
  // The decoded waypoints: cumulative (dx, dy) and the normalised (cos, sin) of the golden.
  const std::vector<Pose2> poses = models::decode_gnm_vint(p.action.data(), steps, models::HeadingSource::kModel);
  for (std::size_t k = 0; k < steps; ++k) {
    const auto& w = g["waypoints"][k];
    EXPECT_NEAR(poses[k + 1].x, w[0].get<double>(), tolerance);
    EXPECT_NEAR(poses[k + 1].y, w[1].get<double>(), tolerance);
    EXPECT_NEAR(std::cos(poses[k + 1].theta), w[2].get<double>(), 10 * tolerance);
    EXPECT_NEAR(std::sin(poses[k + 1].theta), w[3].get<double>(), 10 * tolerance);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, WaypointGolden,
                         ::testing::Values(GoldenModel{"fixture", "gnm"}, GoldenModel{"fixture", "vint"},
                                           GoldenModel{"sim", "gnm"}, GoldenModel{"sim", "vint"},
                                           GoldenModel{"fixture", "gnm", kTorch}, GoldenModel{"fixture", "vint", kTorch},
                                           GoldenModel{"sim", "gnm", kTorch}, GoldenModel{"sim", "vint", kTorch}),
                         golden_name);

// The step noise of the golden run, t = 9 ... 1 in order.
class GoldenNoise final : public nomad::GaussianSource {
 public:
  explicit GoldenNoise(const nlohmann::json& z) : z_(z) {}
  void fill(std::vector<float>& out) override { out = flat(z_.at(next_++)); }
  std::size_t used() const { return next_; }

 private:
  const nlohmann::json& z_;
  std::size_t next_ = 0;
};

class NomadGolden : public ::testing::TestWithParam<GoldenModel> {};

TEST_P(NomadGolden, EncoderDistanceUnetAndAWholeDdpmRunMatch) {
  if (not_built(GetParam().backend)) GTEST_SKIP() << "this build has no libtorch back end";
  const std::string root = GetParam().root();
  if (no_sim_twin(GetParam(), root + GetParam().name + "/encoder.onnx"))
    GTEST_SKIP() << "no TorchScript twin of models/sim/" << GetParam().name
                 << " (tools/export_torchscript.py needs best.pt)";
  const nlohmann::json g = test::golden_in(root, GetParam().name);
  const nlohmann::json& m = g["model"];
  nomad::NomadShape shape;
  shape.image = cv::Size(m["image_size"][0], m["image_size"][1]);
  shape.context = m["context_size"];
  shape.waypoints = m["len_traj_pred"];
  shape.samples = m["num_samples"];
  nomad::NomadModel model(root + GetParam().name, shape, m["num_diffusion_iters"], GetParam().options());
  EXPECT_EQ(model.condition_size(), m["encoding_size"].get<std::size_t>());
  const nlohmann::json& tol = g["tolerance"];

  const cv::Mat stack = context_stack(g["inputs"]["frames"], shape.image, root);
  const cv::Mat goal =
      models::image_planes(test::rgb_in(root, g["inputs"]["goal"]), shape.image, models::Resize::kArea);
  const std::vector<float> cond = model.encode(stack, goal);
  EXPECT_LE(max_abs_difference(cond, flat(g["obsgoal_cond_mask0"])), tol["encoder"].get<double>());
  EXPECT_LE(max_abs_difference(model.encode(stack, cv::Mat()), flat(g["obsgoal_cond_mask1"])),
            tol["encoder"].get<double>());
  EXPECT_NEAR(model.distance(cond), g["dist_mask0"].get<double>(), tol["dist"].get<double>());

  const nlohmann::json& u = g["unet_check"];
  EXPECT_LE(max_abs_difference(model.predict_noise(flat(u["sample"]), u["timestep"], flat(u["global_cond"])),
                               flat(u["noise_pred"])),
            tol["unet"].get<double>());

  const nlohmann::json& run = g["ddpm"];
  ASSERT_EQ(run["goal_mask"], 0);
  GoldenNoise noise(run["z"]);
  const std::vector<float> naction = model.sample(cond, flat(run["x_init"]), noise);
  EXPECT_EQ(noise.used(), 9u);
  EXPECT_LE(max_abs_difference(naction, flat(run["naction"])), tol["ddpm"].get<double>());
  std::vector<float> waypoints;
  for (std::size_t k = 0; k < shape.samples; ++k) {
    const std::vector<Pose2> p = models::decode_nomad(naction.data() + 2 * shape.waypoints * k, shape.waypoints, {});
    for (std::size_t i = 1; i < p.size(); ++i) {
      waypoints.push_back(static_cast<float>(p[i].x));
      waypoints.push_back(static_cast<float>(p[i].y));
    }
  }
  EXPECT_LE(max_abs_difference(waypoints, flat(run["waypoints"])), tol["ddpm"].get<double>());
}

INSTANTIATE_TEST_SUITE_P(Models, NomadGolden,
                         ::testing::Values(GoldenModel{"fixture", "nomad"}, GoldenModel{"sim", "nomad"},
                                           GoldenModel{"fixture", "nomad", kTorch},
                                           GoldenModel{"sim", "nomad", kTorch}),
                         golden_name);

class DepthAnythingGolden : public ::testing::TestWithParam<models::Backend> {};

TEST_P(DepthAnythingGolden, RawAndNormalisedDepthMatch) {
  if (not_built(GetParam())) GTEST_SKIP() << "this build has no libtorch back end";
  const nlohmann::json g = golden("depth_anything_v2");
  depth::DepthAnythingNetwork net(test::model_fixture("depth_anything_v2/model.onnx"), {GetParam(), 1});
  EXPECT_EQ(net.input_size(), cv::Size(g["network_input_hw"][1], g["network_input_hw"][0]));
  const cv::Mat rgb = test::fixture_rgb(g["inputs"]["image"]);
  ASSERT_EQ(rgb.size(), cv::Size(84, 64));
  const cv::Mat raw = net.infer_raw(rgb);
  EXPECT_LE(max_abs_difference(std::vector<float>(raw.begin<float>(), raw.end<float>()), flat(g["depth_raw"])),
            g["tolerance"]["depth_raw"].get<double>());
  const cv::Mat d = net.estimate(rgb);
  ASSERT_EQ(d.size(), rgb.size());
  ASSERT_EQ(d.type(), CV_32FC1);
  EXPECT_LE(max_abs_difference(std::vector<float>(d.begin<float>(), d.end<float>()), flat(g["depth_normalized"])),
            g["tolerance"]["depth_normalized"].get<double>());
  double lo, hi;
  cv::minMaxLoc(d, &lo, &hi);
  EXPECT_FLOAT_EQ(static_cast<float>(lo), 0.0f);
  EXPECT_FLOAT_EQ(static_cast<float>(hi), 1.0f);
}

INSTANTIATE_TEST_SUITE_P(Models, DepthAnythingGolden, ::testing::Values(models::Backend::kOpenCv, kTorch),
                         [](const ::testing::TestParamInfo<models::Backend>& info) {
                           return info.param == kTorch ? std::string("torch") : std::string("opencv");
                         });

}  // namespace
}  // namespace saferpath
