// The gnm, vint, nomad and depth_anything_v2 plugins through the registry, from raw PNG frames
// to metric robot-frame waypoints / depth, against the fixtures' golden outputs; and every
// load error with its message.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "../support/plugin_factory.h"
#include "action_decoding.h"
#include "image_tensor.h"
#include "model_fixtures.h"
#include "nomad_model.h"
#include "saferpath/depth_estimator.h"
#include "saferpath/guidance_source.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/random.h"
#include "waypoint_network.h"

namespace saferpath {
namespace {

namespace fs = std::filesystem;
using test::model_fixture;

// Poses as (x, y, theta) triples, for exact comparisons.
std::vector<std::array<double, 3>> values(const Trajectory& t) {
  std::vector<std::array<double, 3>> out;
  for (const Pose2& p : t.poses) out.push_back({p.x, p.y, p.theta});
  return out;
}

class ModelPlugins : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new PluginRegistry(Logger(LogLevel::kOff));
    registry_->load_directories({SAFERPATH_BUILD_PLUGIN_DIR});
  }
  static void TearDownTestSuite() { delete registry_; }

  void SetUp() override {
    // A one-node topological map whose node is the fixtures' goal image: the window is that
    // node alone, so the guidance is the goal's prediction (and the goal is reached).
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');  // parameterised tests: "Name/0"
    goal_map_ = test::fresh_folder(name + "_goal_map");
    fs::copy_file(model_fixture("images/goal.png"), goal_map_ / "0.png");
  }
  void TearDown() override { fs::remove_all(goal_map_); }

  template <class T>
  std::unique_ptr<T> make(const std::string& yaml, std::uint64_t seed = 3) {
    return test::make_plugin<T>(*registry_, robot_, yaml, seed);
  }

  // The construction error of `yaml` (a PluginError or ConfigError message), "" if none.
  template <class T>
  std::string error_of(const std::string& yaml) {
    try {
      make<T>(yaml);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }

  static Observation frame(const std::string& image, std::uint64_t sequence) {
    Observation o;
    o.sequence = sequence;
    o.time = 0.5 * static_cast<double>(sequence);
    o.rgb = test::fixture_rgb(image);
    o.state.pose = {1.0, -2.0, 0.4};
    return o;
  }

  // Feeds the golden frames in order; returns the guidance of the last one.
  static Guidance run(GuidanceSource& g, const nlohmann::json& frames) {
    Guidance out;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      out = g.propose(frame(frames[i].get<std::string>(), i));
      if (i + 1 < frames.size()) {
        EXPECT_EQ(out.status, Guidance::Status::kNoGuidance) << i;
        EXPECT_NE(out.message.find("context queue filling (" + std::to_string(i + 1) + " of " +
                                   std::to_string(frames.size()) + " frames)"),
                  std::string::npos)
            << out.message;
      }
    }
    return out;
  }

  static PluginRegistry* registry_;
  RobotDescription robot_;
  fs::path goal_map_;
};
PluginRegistry* ModelPlugins::registry_ = nullptr;

class WaypointPlugins : public ModelPlugins, public ::testing::WithParamInterface<const char*> {};

TEST_P(WaypointPlugins, GoldenWaypointsBecomeAMetricRobotFrameTrajectory) {
  const nlohmann::json g = test::golden(GetParam());
  const double tol = g["tolerance"];
  std::vector<std::string> backends{"opencv"};
  if (models::torch_backend_available()) backends.push_back("torch");
  for (const std::string& backend : backends)
    for (const char* heading : {"model", "geometry"}) {
      SCOPED_TRACE(backend);
      auto source = make<GuidanceSource>(
          std::string("{plugin: ") + GetParam() + ", model: " + model_fixture(std::string(GetParam()) + "/model.onnx") +
          ", topomap: " + goal_map_.string() + ", metric_scale: 0.4, nominal_speed: 0.2, heading: " + heading +
          ", backend: " + backend + "}");
      const Guidance out = run(*source, g["inputs"]["frames"]);
      ASSERT_EQ(out.status, Guidance::Status::kOk) << out.message;
      const Trajectory& t = out.trajectory;
      ASSERT_EQ(t.size(), 6u);  // the origin and 5 waypoints
      EXPECT_EQ(t.frame, Frame::kRobot);
      EXPECT_DOUBLE_EQ(t.dt, 0.4 / 0.2);
      EXPECT_DOUBLE_EQ(t.capture_pose.theta, 0.4);
      EXPECT_EQ(t.poses[0].x, 0.0);
      EXPECT_EQ(t.poses[0].y, 0.0);
      for (std::size_t k = 0; k < 5; ++k) {
        const auto& w = g["waypoints"][k];
        EXPECT_NEAR(t.poses[k + 1].x, 0.4 * w[0].get<double>(), 0.4 * tol);
        EXPECT_NEAR(t.poses[k + 1].y, 0.4 * w[1].get<double>(), 0.4 * tol);
        if (std::string(heading) == "model") {
          EXPECT_NEAR(t.poses[k + 1].theta, std::atan2(w[3].get<double>(), w[2].get<double>()), 1e-3);
        }
      }
      if (std::string(heading) == "geometry") {
        EXPECT_NEAR(t.poses[1].theta, std::atan2(t.poses[2].y - t.poses[1].y, t.poses[2].x - t.poses[1].x), 1e-12);
      }
      EXPECT_TRUE(out.goal_reached);  // the one node is the goal
      EXPECT_NE(out.message.find("closest node 0 of 0"), std::string::npos) << out.message;
      EXPECT_TRUE(out.samples.empty());
    }
}

TEST_P(WaypointPlugins, OnTheFixtureTopomapTheSubgoalsPredictionIsReturnedAndResetForgets) {
  const nlohmann::json g = test::golden(GetParam());
  const std::string model = model_fixture(std::string(GetParam()) + "/model.onnx");
  auto source = make<GuidanceSource>(std::string("{plugin: ") + GetParam() + ", model: " + model +
                                     ", topomap: " + model_fixture("images/topomap") + ", metric_scale: 1.0}");
  const Guidance out = run(*source, g["inputs"]["frames"]);
  ASSERT_EQ(out.status, Guidance::Status::kOk) << out.message;
  const std::size_t at = out.message.find("subgoal ");
  ASSERT_NE(at, std::string::npos) << out.message;
  const std::size_t subgoal = std::stoul(out.message.substr(at + 8));
  ASSERT_LT(subgoal, 5u);
  // The network run by hand on the same context against that node.
  models::WaypointNetwork net(model, {85, 64}, 5, 5, {models::Backend::kAuto, 1});  // what the plugin's `auto` runs
  std::vector<cv::Mat> planes;
  for (const auto& f : g["inputs"]["frames"])
    planes.push_back(models::image_planes(test::fixture_rgb(f), {85, 64}, models::Resize::kArea));
  const cv::Mat node = models::image_planes(test::fixture_rgb("images/topomap/" + std::to_string(subgoal) + ".png"),
                                            {85, 64}, models::Resize::kArea);
  const auto p = net.predict(models::stack_planes(planes), node);
  const std::vector<Pose2> expected = models::decode_gnm_vint(p.action.data(), 5, models::HeadingSource::kGeometry);
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_NEAR(out.trajectory.poses[k].x, expected[k].x, 1e-6);
    EXPECT_NEAR(out.trajectory.poses[k].y, expected[k].y, 1e-6);
  }
  source->reset();
  EXPECT_EQ(source->propose(frame("images/frame_5.png", 6)).status, Guidance::Status::kNoGuidance);
}

TEST_P(WaypointPlugins, OdometryLocalisationAimsAtTheNodeTheLookaheadNamesWithOnePass) {
  const nlohmann::json g = test::golden(GetParam());
  const std::string model = model_fixture(std::string(GetParam()) + "/model.onnx");
  // The fixture topomap (5 nodes) with recorded poses: 0.5 m apart along x of a frame that is not
  // the robot's odometry frame. The robot stands still at node 0 (the anchor), so its progress is
  // 0 and a 1.2 m lookahead names node 3 (1.5 m).
  const fs::path map = test::fresh_folder(std::string("odometry_map_") + GetParam());
  for (int i = 0; i < 5; ++i)
    fs::copy_file(model_fixture("images/topomap/" + std::to_string(i) + ".png"), map / (std::to_string(i) + ".png"));
  std::ofstream(map / "odom.csv") << "node,time,x,y,theta\n0,0,5,5,0\n1,1,5.5,5,0\n2,2,6,5,0\n3,3,6.5,5,0\n4,4,7,5,0\n";
  auto source = make<GuidanceSource>(std::string("{plugin: ") + GetParam() + ", model: " + model + ", topomap: " +
                                     map.string() + ", metric_scale: 1.0, localisation: odometry, "
                                     "subgoal_lookahead: 1.2}");
  const Guidance out = run(*source, g["inputs"]["frames"]);
  ASSERT_EQ(out.status, Guidance::Status::kOk) << out.message;
  EXPECT_NE(out.message.find("closest node 0 of 4, subgoal 3"), std::string::npos) << out.message;
  EXPECT_FALSE(out.goal_reached);
  models::WaypointNetwork net(model, {85, 64}, 5, 5, {models::Backend::kAuto, 1});
  std::vector<cv::Mat> planes;
  for (const auto& f : g["inputs"]["frames"])
    planes.push_back(models::image_planes(test::fixture_rgb(f), {85, 64}, models::Resize::kArea));
  const auto p = net.predict(models::stack_planes(planes),
                             models::image_planes(test::fixture_rgb("images/topomap/3.png"), {85, 64},
                                                  models::Resize::kArea));
  const std::vector<Pose2> expected = models::decode_gnm_vint(p.action.data(), 5, models::HeadingSource::kGeometry);
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_NEAR(out.trajectory.poses[k].x, expected[k].x, 1e-6);
    EXPECT_NEAR(out.trajectory.poses[k].y, expected[k].y, 1e-6);
  }
  // Without recorded poses the mode is a configuration error that names the folder.
  fs::remove(map / "odom.csv");
  const std::string e = error_of<GuidanceSource>(std::string("{plugin: ") + GetParam() + ", model: " + model +
                                                 ", topomap: " + map.string() + ", localisation: odometry}");
  EXPECT_NE(e.find("localisation"), std::string::npos) << e;
  EXPECT_NE(e.find("the topomap " + map.string() + " has no odom.csv"), std::string::npos) << e;
  fs::remove_all(map);
}

INSTANTIATE_TEST_SUITE_P(Models, WaypointPlugins, ::testing::Values("gnm", "vint"));

TEST_F(ModelPlugins, NomadSamplesAreTheSeededDdpmRunInMetres) {
  const nlohmann::json g = test::golden("nomad");
  const std::string yaml = "{plugin: nomad, model_dir: " + model_fixture("nomad") + ", topomap: " + goal_map_.string() +
                           ", metric_scale: 0.5, nominal_speed: 0.25}";
  auto source = make<GuidanceSource>(yaml, 9);
  const Guidance out = run(*source, g["inputs"]["frames"]);
  ASSERT_EQ(out.status, Guidance::Status::kOk) << out.message;
  ASSERT_EQ(out.samples.size(), 8u);
  EXPECT_EQ(out.chosen_sample, 0);
  EXPECT_EQ(out.sample_choice, Guidance::SampleChoice::kAsProposed);
  EXPECT_TRUE(out.goal_reached);

  // The same computation by hand: encoder on the goal (mask 0), DDPM with the frame's derived
  // noise stream, ACTION_STATS, cumulative sum, x 0.5 m.
  nomad::NomadModel model(model_fixture("nomad"), nomad::NomadShape{}, 10, {models::Backend::kAuto, 1});
  std::vector<cv::Mat> planes;
  for (const auto& f : g["inputs"]["frames"])
    planes.push_back(models::image_planes(test::fixture_rgb(f), {96, 96}, models::Resize::kArea));
  const cv::Mat goal = models::image_planes(test::fixture_rgb("images/goal.png"), {96, 96}, models::Resize::kArea);
  nomad::SeededGaussian noise(derive_seed(9, "nomad/frame/3"));
  const std::vector<float> naction = model.sample(model.encode(models::stack_planes(planes), goal), noise);
  for (std::size_t k = 0; k < 8; ++k) {
    const Trajectory& t = out.samples[k];
    ASSERT_EQ(t.size(), 9u);
    EXPECT_EQ(t.frame, Frame::kRobot);
    EXPECT_DOUBLE_EQ(t.dt, 2.0);
    EXPECT_EQ(t.poses[0].x, 0.0);
    const std::vector<Pose2> expected = models::decode_nomad(naction.data() + 16 * k, 8, {});
    for (std::size_t i = 0; i < 9; ++i) {
      EXPECT_NEAR(t.poses[i].x, 0.5 * expected[i].x, 1e-5);
      EXPECT_NEAR(t.poses[i].y, 0.5 * expected[i].y, 1e-5);
    }
  }
  EXPECT_EQ(values(out.trajectory), values(out.samples[0]));

  // Deterministic per seed and frame; another seed gives other samples.
  auto same = make<GuidanceSource>(yaml, 9);
  EXPECT_EQ(values(run(*same, g["inputs"]["frames"]).samples[3]), values(out.samples[3]));
  auto other = make<GuidanceSource>(yaml, 10);
  EXPECT_NE(values(run(*other, g["inputs"]["frames"]).samples[3]), values(out.samples[3]));
}

TEST_F(ModelPlugins, NomadExploresWithTheGoalMaskedAndAsksForTheSafestSample) {
  const nlohmann::json g = test::golden("nomad");
  auto source = make<GuidanceSource>("{plugin: nomad, model_dir: " + model_fixture("nomad") +
                                     ", mode: explore, sample_choice: safest}");
  const Guidance out = run(*source, g["inputs"]["frames"]);
  ASSERT_EQ(out.status, Guidance::Status::kOk) << out.message;
  EXPECT_EQ(out.sample_choice, Guidance::SampleChoice::kSafest);
  EXPECT_FALSE(out.goal_reached);
  EXPECT_EQ(out.samples.size(), 8u);
  EXPECT_NE(out.message.find("exploring"), std::string::npos);
  source->reset();
  EXPECT_EQ(source->propose(frame("images/frame_5.png", 9)).status, Guidance::Status::kNoGuidance);
}

TEST_F(ModelPlugins, DepthAnythingGivesTheGoldenNormalisedDepthAtTheFrameSize) {
  const nlohmann::json g = test::golden("depth_anything_v2");
  robot_.camera = CameraModel({60.0, 60.0, 41.5, 31.5, {}, 84, 64}, {0.5, 0.0, 0.0, 0.0});
  auto depth = make<DepthEstimator>(
      "{plugin: depth_anything_v2, model: " + model_fixture("depth_anything_v2/model.onnx") + ", input_size: 56}");
  const cv::Mat d = depth->estimate(frame("images/depth_input.png", 0));
  ASSERT_EQ(d.size(), cv::Size(84, 64));
  ASSERT_EQ(d.type(), CV_32FC1);
  const std::vector<float> want = test::flat(g["depth_normalized"]);
  double worst = 0.0;
  for (int i = 0; i < 84 * 64; ++i) worst = std::max(worst, std::abs(static_cast<double>(d.ptr<float>()[i]) - want[i]));
  EXPECT_LE(worst, g["tolerance"]["depth_normalized"].get<double>());
  // A frame of another size needs another graph.
  Observation other = frame("images/goal.png", 1);
  EXPECT_EQ(depth->estimate(other).size(), cv::Size(160, 120));  // 160x120 also needs 70x56
  cv::resize(other.rgb, other.rgb, cv::Size(96, 96));
  try {
    depth->estimate(other);
    ADD_FAILURE() << "a 96x96 frame ran on a 70x56 graph";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("a 96x96 frame needs a 56x56 network input at input_size 56, but the "
                                         "model takes 70x56"),
              std::string::npos)
        << e.what();
  }
}

// --- Errors ------------------------------------------------------------------------------

// The opencv back end's messages (the torch back end's: below).
TEST_F(ModelPlugins, MissingModelFilesNameThePathAndTheExportTool) {
  const std::string missing = (goal_map_ / "absent" / "model.onnx").string();
  const std::string e = error_of<GuidanceSource>("{plugin: gnm, backend: opencv, model: " + missing +
                                                 ", topomap: " + goal_map_.string() + "}");
  EXPECT_NE(
      e.find("model file not found: " + missing + " \u2014 export it with tools/export_onnx.py (see docs/models.md)"),
      std::string::npos)
      << e;
  EXPECT_NE(e.find("failed to construct for 'guidance'"), std::string::npos) << e;
  const std::string n = error_of<GuidanceSource>("{plugin: nomad, backend: opencv, model_dir: " + goal_map_.string() +
                                                 ", mode: explore}");
  EXPECT_NE(n.find("model file not found: " + (goal_map_ / "encoder.onnx").string()), std::string::npos) << n;
  robot_.camera = CameraModel({60.0, 60.0, 41.5, 31.5, {}, 84, 64}, {0.5, 0.0, 0.0, 0.0});
  const std::string d =
      error_of<DepthEstimator>("{plugin: depth_anything_v2, backend: opencv, model: " + missing + "}");
  EXPECT_NE(d.find("model file not found: " + missing), std::string::npos) << d;
}

TEST_F(ModelPlugins, WrongNamesShapesAndNonOnnxFilesSayWhatWasExpectedAndFound) {
  const std::string topomap = ", topomap: " + goal_map_.string() + "}";
  const std::string wrong = model_fixture("bad/wrong_io.onnx");
  std::string e = error_of<GuidanceSource>("{plugin: vint, backend: opencv, model: " + wrong + topomap);
  EXPECT_NE(e.find(wrong + ": inputs: expected obs_img [1,18,64,85], goal_img [1,3,64,85]; found x [1,3,64,85]"),
            std::string::npos)
      << e;
  const std::string not_onnx = model_fixture("bad/not_onnx.onnx");
  e = error_of<GuidanceSource>("{plugin: gnm, backend: opencv, model: " + not_onnx + topomap);
  EXPECT_NE(e.find(not_onnx + ": not an ONNX model"), std::string::npos) << e;
  const std::string gnm = model_fixture("gnm/model.onnx");
  e = error_of<GuidanceSource>("{plugin: gnm, backend: opencv, model: " + gnm + ", image_width: 96" + topomap);
  EXPECT_NE(e.find(gnm + ": input obs_img: expected shape obs_img [1,18,64,96]; found obs_img [1,18,64,85]"),
            std::string::npos)
      << e;
  e = error_of<GuidanceSource>("{plugin: gnm, backend: opencv, model: " + gnm + ", context_size: 3" + topomap);
  EXPECT_NE(e.find("expected shape obs_img [1,12,64,85]; found obs_img [1,18,64,85]"), std::string::npos) << e;
  e = error_of<GuidanceSource>("{plugin: gnm, backend: opencv, model: " + gnm + ", waypoints: 8" + topomap);
  EXPECT_NE(e.find(gnm + ": output action: expected shape action [1,8,4]; the network computes action [1,5,4]"),
            std::string::npos)
      << e;
  e = error_of<GuidanceSource>("{plugin: nomad, backend: opencv, model_dir: " + model_fixture("nomad") +
                               ", mode: explore, num_samples: 4}");
  EXPECT_NE(e.find("unet.onnx: input sample: expected shape sample [4,8,2]; found sample [8,8,2]"), std::string::npos)
      << e;
  e = error_of<DepthEstimator>("{plugin: depth_anything_v2, backend: opencv, model: " + gnm + "}");
  EXPECT_NE(e.find("inputs: expected image [1,3,?,?]; found obs_img [1,18,64,85], goal_img [1,3,64,85]"),
            std::string::npos)
      << e;
  // A graph for another input size than the camera needs: a configuration error at input_size.
  robot_.camera = CameraModel({50.0, 50.0, 47.5, 47.5, {}, 96, 96}, {0.5, 0.0, 0.0, 0.0});
  e = error_of<DepthEstimator>("{plugin: depth_anything_v2, backend: opencv, model: " +
                               model_fixture("depth_anything_v2/model.onnx") + ", input_size: 56}");
  EXPECT_NE(e.find("input_size"), std::string::npos) << e;
  EXPECT_NE(e.find("takes 70x56 images, but input_size 56 for 96x96 camera frames needs 56x56"), std::string::npos)
      << e;
  e = error_of<DepthEstimator>("{plugin: depth_anything_v2, backend: opencv, model: " +
                               model_fixture("depth_anything_v2/model.onnx") + ", input_size: 50}");
  EXPECT_NE(e.find("must be a multiple of 14"), std::string::npos) << e;
}

TEST_F(ModelPlugins, TorchBackEndErrorsNameTheFileTheToolAndTheInterface) {
  if (!models::torch_backend_available()) {
    // A build without libtorch refuses the back end at configuration time, naming the package.
    const std::string e = error_of<GuidanceSource>("{plugin: gnm, model: " + model_fixture("gnm/model.onnx") +
                                                   ", topomap: " + goal_map_.string() + ", backend: torch}");
    EXPECT_NE(e.find("install libtorch-dev"), std::string::npos) << e;
    return;
  }
  const std::string topomap = ", topomap: " + goal_map_.string() + ", backend: torch}";
  // The ONNX file alone: the twin is missing.
  const fs::path alone = goal_map_ / "onnx_only";
  fs::create_directories(alone);
  fs::copy_file(model_fixture("gnm/model.onnx"), alone / "model.onnx", fs::copy_options::overwrite_existing);
  // `auto` takes the twin where there is one, and the ONNX graph where there is none.
  EXPECT_EQ(
      models::WaypointNetwork(model_fixture("gnm/model.onnx"), {85, 64}, 5, 5, {models::Backend::kAuto, 1}).path(),
      models::torchscript_path(model_fixture("gnm/model.onnx")));
  EXPECT_EQ(
      models::WaypointNetwork((alone / "model.onnx").string(), {85, 64}, 5, 5, {models::Backend::kAuto, 1}).path(),
      (alone / "model.onnx").string());
  std::string e = error_of<GuidanceSource>("{plugin: gnm, model: " + (alone / "model.onnx").string() + topomap);
  EXPECT_NE(e.find("model file not found: " + (alone / "model.torchscript").string() +
                   " \u2014 export it with tools/export_onnx.py (which writes it beside the ONNX graph)"),
            std::string::npos)
      << e;
  // Not TorchScript at all.
  std::ofstream(alone / "model.torchscript") << "not a zip archive\n";
  e = error_of<GuidanceSource>("{plugin: gnm, model: " + (alone / "model.onnx").string() + topomap);
  EXPECT_NE(e.find((alone / "model.torchscript").string() + ": libtorch cannot load it as TorchScript"),
            std::string::npos)
      << e;
  // TorchScript without the interface record.
  fs::copy_file(model_fixture("bad/no_interface.torchscript"), alone / "model.torchscript",
                fs::copy_options::overwrite_existing);
  e = error_of<GuidanceSource>("{plugin: gnm, model: " + (alone / "model.onnx").string() + topomap);
  EXPECT_NE(e.find("not a SaferPath TorchScript file (no saferpath_interface.json)"), std::string::npos) << e;
  // Another network's interface, and other shapes: what was expected and what was found.
  const std::string twin = models::torchscript_path(model_fixture("gnm/model.onnx"));
  e = error_of<DepthEstimator>("{plugin: depth_anything_v2, model: " + model_fixture("gnm/model.onnx") +
                               ", backend: torch}");
  EXPECT_NE(e.find(twin + ": inputs: expected image [1,3,?,?]; found obs_img [1,18,64,85], goal_img [1,3,64,85]"),
            std::string::npos)
      << e;
  e = error_of<GuidanceSource>("{plugin: gnm, model: " + model_fixture("gnm/model.onnx") + ", image_width: 96" +
                               topomap);
  EXPECT_NE(e.find(twin + ": input obs_img: expected shape obs_img [1,18,64,96]; found obs_img [1,18,64,85]"),
            std::string::npos)
      << e;
  e = error_of<GuidanceSource>("{plugin: gnm, model: " + model_fixture("gnm/model.onnx") + ", waypoints: 8" + topomap);
  EXPECT_NE(e.find(twin + ": output action: expected shape action [1,8,4]; the network computes action [1,5,4]"),
            std::string::npos)
      << e;
}

TEST_F(ModelPlugins, TopomapProblemsAreReported) {
  const std::string gnm = "{plugin: gnm, model: " + model_fixture("gnm/model.onnx") + ", topomap: ";
  const fs::path empty = goal_map_ / "empty";
  fs::create_directories(empty);
  std::string e = error_of<GuidanceSource>(gnm + empty.string() + "}");
  EXPECT_NE(e.find("topomap " + empty.string() + " is empty: no node images 0.png ... N.png"), std::string::npos) << e;
  e = error_of<GuidanceSource>(gnm + (empty / "nowhere").string() + "}");
  EXPECT_NE(e.find("topomap folder not found: " + (empty / "nowhere").string()), std::string::npos) << e;
  e = error_of<GuidanceSource>(gnm + model_fixture("images/topomap") + ", goal_node: 5}");
  EXPECT_NE(e.find("goal_node 5 is not -1 or a node in [0, 4]"), std::string::npos) << e;
  e = error_of<GuidanceSource>("{plugin: nomad, model_dir: " + model_fixture("nomad") + "}");
  EXPECT_NE(e.find("navigate needs a topomap folder"), std::string::npos) << e;
}

}  // namespace
}  // namespace saferpath
