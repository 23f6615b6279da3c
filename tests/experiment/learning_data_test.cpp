// Data for learned guidance: procedural worlds, topological maps recorded in the simulator,
// and training datasets in visualnav-transformer's layout.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "../support/file_text.h"
#include "saferpath/config_error.h"
#include "saferpath/config_node.h"
#include "saferpath/config_validation.h"
#include "saferpath/experiment/dataset_generation.h"
#include "saferpath/experiment/procedural_worlds.h"
#include "saferpath/experiment/runner.h"
#include "saferpath/experiment/topomap_recording.h"
#include "saferpath/sim/reachability.h"
#include "saferpath/sim/world.h"
#include "saferpath/sim/world_schema.h"

namespace saferpath::experiment {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

sim::World build(const ProceduralWorld& w, std::uint64_t seed) {
  const ConfigNode node = ConfigLoader().load_string(w.scene_yaml, "generated.yaml");
  return sim::World::from_parameters(ParameterValidator(nullptr).validate_or_throw(node, sim::world_schema()), seed);
}

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("saferpath_learning_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    registry_.load_directories({SAFERPATH_BUILD_PLUGIN_DIR});
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string config(const std::string& relative) { return std::string(SAFERPATH_SOURCE_DIR) + "/configs/" + relative; }

  PluginRegistry registry_{Logger(LogLevel::kOff)};
  fs::path dir_;
};

TEST(ProceduralWorlds, EveryFamilyIsDeterministicValidAndPassable) {
  const double radius = 0.15;  // the TurtleBot3
  for (WorldFamily family : all_world_families()) {
    ASSERT_EQ(world_family_from_name(to_string(family)), family);
    for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
      const ProceduralWorld a = generate_world(family, seed), b = generate_world(family, seed);
      EXPECT_EQ(a.scene_yaml, b.scene_yaml);
      EXPECT_NE(a.scene_yaml, generate_world(family, seed + 100).scene_yaml);
      const sim::World world = build(a, seed);
      EXPECT_GT(world.clearance(a.start.position()), radius + 0.2) << to_string(family) << " seed " << seed;
      EXPECT_GT(world.clearance(a.goal), radius + 0.2) << to_string(family) << " seed " << seed;
      Bounds2 area = world.bounds().united({a.start.position(), a.start.position()}).united({a.goal, a.goal});
      area = {{area.min.x - 1.0, area.min.y - 1.0}, {area.max.x + 1.0, area.max.y + 1.0}};
      EXPECT_TRUE(sim::reachable(world, area, radius + 0.05, 0.05, a.start.position(),
                                 [&](Point2 p) { return norm(p - a.goal) <= 0.3; }))
          << to_string(family) << " seed " << seed << ": " << a.summary;
    }
  }
  EXPECT_FALSE(world_family_from_name("spiral"));
}

TEST(DatasetFiles, TrajectoryJsonAndFrameSpacingHaveKnownValues) {
  TrajectoryPoses t;
  t.position = {{0.0, 0.0}, {3.0, 4.0}, {3.0, 5.0}};
  t.yaw = {0.0, 0.5, -3.0};
  t.perturbed = {false, true, false};
  EXPECT_EQ(trajectory_json(t),
            "{\"position\": [[0, 0], [3, 4], [3, 5]], \"yaw\": [0, 0.5, -3], \"perturbed\": [0, 1, 0]}\n");
  TrajectoryPoses u;
  u.position = {{1.0, 1.0}, {1.0, 3.0}};
  u.yaw = {0.0, 0.0};
  EXPECT_DOUBLE_EQ(mean_frame_spacing({t, u}), (5.0 + 1.0 + 2.0) / 3.0);
  EXPECT_EQ(mean_frame_spacing({}), 0.0);
}

TEST_F(TempDir, DatasetHasTheUpstreamLayoutAndResumes) {
  const std::vector<std::string> small{"trajectories=3", "families=[straight, l_turn, room]", "held_out=[zigzag]",
                                       "test_fraction=0.5"};
  const DatasetSpec spec = load_dataset(config("datasets/sim_nav.yaml"), small, registry_);
  std::ostringstream progress;
  const DatasetResult first = generate_dataset(spec, registry_, (dir_ / "data").string(), progress);
  EXPECT_EQ(first.written, 3);
  EXPECT_EQ(first.rejected, 0);
  const nlohmann::json manifest = nlohmann::json::parse(test::file_text(dir_ / "data" / "manifest.json"));
  EXPECT_EQ(manifest.at("format"), "visualnav-transformer");
  EXPECT_EQ(manifest.at("held_out"), nlohmann::json::array({"zigzag"}));
  EXPECT_DOUBLE_EQ(manifest.at("frame_rate").get<double>(), 2.0);
  const double spacing = manifest.at("metric_waypoint_spacing").get<double>();
  // The expert drives at up to 0.26 m/s: at most 0.13 m between frames at 2 Hz.
  EXPECT_GT(spacing, 0.05);
  EXPECT_LE(spacing, 0.13 + 1e-9);
  std::set<std::string> names;
  int perturbed_frames = 0;
  for (const auto& t : manifest.at("trajectories")) {
    const std::string name = t.at("name");
    names.insert(name);
    const fs::path folder = dir_ / "data" / name;
    const nlohmann::json poses = nlohmann::json::parse(test::file_text(folder / "traj_data.json"));
    const std::size_t n = poses.at("position").size();
    EXPECT_EQ(poses.at("yaw").size(), n);
    EXPECT_EQ(poses.at("perturbed").size(), n);
    EXPECT_EQ(static_cast<std::size_t>(t.at("frames").get<int>()), n);
    int marked = 0;
    for (const auto& f : poses.at("perturbed")) marked += f.get<int>();
    EXPECT_EQ(t.at("perturbed_frames").get<int>(), marked);
    perturbed_frames += marked;
    EXPECT_GE(n, 12u);
    // Pose known answers: the first frame is the generated start, the trajectory
    // ends within the goal tolerance plus one frame of travel of the generated goal, and
    // consecutive frames are at most max speed / frame rate apart.
    const ProceduralWorld world = generate_world(*world_family_from_name(t.at("family")), t.at("world_seed"));
    EXPECT_NEAR(poses.at("position")[0][0].get<double>(), world.start.x, 1e-8);
    EXPECT_NEAR(poses.at("position")[0][1].get<double>(), world.start.y, 1e-8);
    EXPECT_NEAR(poses.at("yaw")[0].get<double>(), world.start.theta, 1e-9);
    const Point2 last{poses.at("position")[n - 1][0].get<double>(), poses.at("position")[n - 1][1].get<double>()};
    EXPECT_EQ(t.at("outcome"), "success");
    EXPECT_LE(norm(last - world.goal), 0.3 + 0.13 + 1e-6) << name;
    for (std::size_t k = 1; k < n; ++k) {
      const Point2 a{poses["position"][k - 1][0].get<double>(), poses["position"][k - 1][1].get<double>()};
      const Point2 b{poses["position"][k][0].get<double>(), poses["position"][k][1].get<double>()};
      EXPECT_LE(norm(b - a), 0.13 + 1e-6);
      EXPECT_LE(std::abs(poses["yaw"][k].get<double>()), M_PI + 1e-9);
    }
    for (std::size_t k = 0; k < n; ++k) {
      const cv::Mat image = cv::imread((folder / (std::to_string(k) + ".jpg")).string());
      ASSERT_FALSE(image.empty()) << folder / (std::to_string(k) + ".jpg");
      EXPECT_EQ(image.cols, 96);
      EXPECT_EQ(image.rows, 96);
    }
    EXPECT_FALSE(fs::exists(folder / (std::to_string(n) + ".jpg")));
    EXPECT_TRUE(fs::exists(folder / "scene.yaml"));
  }
  EXPECT_EQ(names.size(), 3u);
  // sim_nav's expert detours about once per 8 s for 2 s: some frames are marked, most are not.
  EXPECT_EQ(manifest.at("perturbed_frames").get<int>(), perturbed_frames);
  EXPECT_GT(perturbed_frames, 0);
  // Every trajectory is in exactly one split.
  std::set<std::string> listed;
  for (const char* split : {"train", "test"}) {
    std::istringstream lines(test::file_text(dir_ / "data" / "splits" / split / "traj_names.txt"));
    for (std::string line; std::getline(lines, line);) EXPECT_TRUE(listed.insert(line).second) << line;
  }
  EXPECT_EQ(listed, names);

  // A re-run keeps what is there and writes the same manifest.
  const std::string before = test::file_text(dir_ / "data" / "manifest.json");
  const DatasetResult again = generate_dataset(spec, registry_, (dir_ / "data").string(), progress);
  EXPECT_EQ(again.written, 0);
  EXPECT_EQ(again.resumed, 3);
  EXPECT_EQ(test::file_text(dir_ / "data" / "manifest.json"), before);
  // Another configuration is refused.
  std::vector<std::string> other = small;
  other.push_back("seed=5");
  EXPECT_THROW(generate_dataset(load_dataset(config("datasets/sim_nav.yaml"), other, registry_), registry_,
                                (dir_ / "data").string(), progress),
               std::runtime_error);
}

TEST_F(TempDir, DatasetFamiliesAreChecked) {
  const auto error_of = [&](const std::string& set) {
    try {
      load_dataset(config("datasets/sim_nav.yaml"), {set}, registry_);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("families=[straight, spiral]").find("unknown world family 'spiral'"), std::string::npos);
  EXPECT_NE(error_of("families=[straight, straight]").find("twice"), std::string::npos);
  EXPECT_NE(error_of("held_out=[straight]").find("'straight' is also in families"), std::string::npos);
}

// An experiment whose trials record their topomap: scene B's corridor, the shipped recorder.
std::string topomap_experiment(const fs::path& dir, const std::string& extra = "") {
  const std::string root = SAFERPATH_SOURCE_DIR;
  const fs::path file = dir / "experiment.yaml";
  write(file, "name: topomap_test\nguidance_note: test\nseed: 5\ntrials: 2\ntime_limit: 60\n"
              "robot: {extends: " + root + "/configs/robots/turtlebot3_pitched.yaml}\n"
              "scene: {extends: " + root + "/configs/scenes/corridor_b.yaml}\n"
              "mission: {start: [0.0, 0.0, 0.0], goal: [10.0, 0.0], goal_tolerance: 0.3, success: goal}\n"
              "topomap: {recorder: {extends: " + root + "/configs/methods/topomap_recorder.yaml}, spacing: 0.5}\n"
              "methods:\n  gnm: {extends: " + root + "/configs/methods/baseline.yaml, pipeline: {guidance: "
              "{plugin: gnm, model: " + root + "/tests/fixtures/models/gnm/model.onnx, metric_scale: 0.11}}}\n" + extra);
  return file.string();
}

TEST_F(TempDir, TopomapRecordingIsDeterministicAndSpacedByDistance) {
  const ExperimentDocument doc = load_experiment(topomap_experiment(dir_), {}, registry_);
  const Logger logger(LogLevel::kOff);
  const RecordedTopomap a = record_topomap(doc.spec, doc.spec.topomap, 1, registry_, logger, (dir_ / "a").string());
  const RecordedTopomap b = record_topomap(doc.spec, doc.spec.topomap, 1, registry_, logger, (dir_ / "b").string());
  EXPECT_TRUE(a.reached_goal);
  EXPECT_EQ(a.key, b.key);
  EXPECT_EQ(a.nodes, b.nodes);
  // About one node per 0.5 m of the 10 m corridor (frames come every ~0.12 m, so a node every
  // 0.5-0.62 m).
  EXPECT_GE(a.nodes, 15u);
  EXPECT_LE(a.nodes, 26u);
  for (std::size_t i = 0; i < a.nodes; ++i) {
    const std::string image = std::to_string(i) + ".png";
    EXPECT_EQ(test::file_text(dir_ / "a" / image), test::file_text(dir_ / "b" / image)) << image;
    EXPECT_EQ(cv::imread((dir_ / "a" / image).string()).cols, 96);
  }
  EXPECT_FALSE(fs::exists(dir_ / "a" / (std::to_string(a.nodes) + ".png")));
  const std::string odom = test::file_text(dir_ / "a" / "odom.csv");
  EXPECT_EQ(odom, test::file_text(dir_ / "b" / "odom.csv"));
  // Nodes: the start first, then at least `spacing` of travel apart (a straight line is the
  // shortest travel, so the straight-line gap is a lower bound only for the last node).
  std::istringstream lines(odom);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "node,time,x,y,theta");
  std::vector<Point2> nodes;
  while (std::getline(lines, line)) {
    double n, t, x, y, th;
    char c;
    std::istringstream f(line);
    f >> n >> c >> t >> c >> x >> c >> y >> c >> th;
    nodes.push_back({x, y});
  }
  ASSERT_EQ(nodes.size(), a.nodes);
  EXPECT_NEAR(nodes.front().x, 0.0, 1e-9);
  EXPECT_NEAR(nodes.front().y, 0.0, 1e-9);
  EXPECT_LE(norm(nodes.back() - Point2{10.0, 0.0}), 0.3 + 0.13 + 1e-6);
  for (std::size_t i = 1; i + 1 < nodes.size(); ++i) EXPECT_LE(norm(nodes[i] - nodes[i - 1]), 0.5 + 0.13 + 1e-6);
  // The recording sees the prior layer only: the unseen boxes are absent from its world.
  const sim::World full = make_trial_world(doc.spec, 1)->world;
  const sim::World prior = prior_layer_world(full);
  EXPECT_LT(prior.obstacles().size(), full.obstacles().size());
  for (const sim::Obstacle& o : prior.obstacles()) EXPECT_EQ(o.layer, sim::Layer::kPrior);
  // Another spacing is another key.
  TopomapSpec denser = doc.spec.topomap;
  denser.spacing = 0.25;
  EXPECT_NE(topomap_key(doc.spec, denser, 1, full), a.key);
  EXPECT_NE(topomap_key(doc.spec, doc.spec.topomap, 0, make_trial_world(doc.spec, 0)->world), a.key);
}

// The last node of a map, from its odom.csv.
Point2 last_node(const fs::path& folder) {
  std::istringstream lines(test::file_text(folder / "odom.csv"));
  std::string line, last;
  while (std::getline(lines, line))
    if (!line.empty()) last = line;
  double n, t, x, y;
  char c;
  std::istringstream f(last);
  f >> n >> c >> t >> c >> x >> c >> y;
  return {x, y};
}

TEST_F(TempDir, ARecorderGoalToleranceEndsTheMapNearerTheGoalAndOnlyThenEntersTheKey) {
  const ExperimentDocument doc = load_experiment(topomap_experiment(dir_), {}, registry_);
  const Logger logger(LogLevel::kOff);
  TopomapSpec tight = doc.spec.topomap;
  tight.goal_tolerance = 0.1;
  const RecordedTopomap a = record_topomap(doc.spec, doc.spec.topomap, 1, registry_, logger, (dir_ / "a").string());
  const RecordedTopomap b = record_topomap(doc.spec, tight, 1, registry_, logger, (dir_ / "b").string());
  EXPECT_TRUE(b.reached_goal);
  const double gap_default = norm(last_node(dir_ / "a") - Point2{10.0, 0.0});
  const double gap_tight = norm(last_node(dir_ / "b") - Point2{10.0, 0.0});
  EXPECT_GT(gap_default, 0.3);  // the mission's 0.3 m: the last frame comes before the robot is within it
  EXPECT_LE(gap_tight, 0.1 + 0.13 + 1e-6);  // within 0.1 m plus one frame's travel
  EXPECT_NE(a.key, b.key);
  TopomapSpec unset = doc.spec.topomap;
  unset.goal_tolerance = 0.0;  // not set: the key of maps recorded before the parameter existed
  EXPECT_EQ(topomap_key(doc.spec, unset, 1, make_trial_world(doc.spec, 1)->world), a.key);
  const ExperimentDocument with =
      load_experiment(topomap_experiment(dir_), {"topomap.goal_tolerance=0.1"}, registry_);
  EXPECT_DOUBLE_EQ(with.spec.topomap.goal_tolerance, 0.1);
}

TEST_F(TempDir, ExperimentsRecordEachTrialsTopomapOnceAndTheLearnedGuidanceUsesIt) {
  const ExperimentDocument doc = load_experiment(topomap_experiment(dir_), {}, registry_);
  RunOptions o;
  o.out_dir = (dir_ / "run").string();
  o.quiet = true;
  std::ostringstream ignored;
  const RunResult r = run_experiment(doc, registry_, o, ignored);
  EXPECT_EQ(r.trials_run, 2);
  std::vector<std::string> folders;
  for (const auto& e : fs::directory_iterator(dir_ / "run" / "topomaps")) folders.push_back(e.path().filename().string());
  std::sort(folders.begin(), folders.end());
  ASSERT_EQ(folders.size(), 2u);
  EXPECT_EQ(folders[0].rfind("trial_0_", 0), 0u);
  EXPECT_EQ(folders[1].rfind("trial_1_", 0), 0u);
  // The cached recording is reused: its files are not rewritten.
  const fs::path info = dir_ / "run" / "topomaps" / folders[1] / "topomap.json";
  const auto written = fs::last_write_time(info);
  const std::string cached = cached_topomap(
      [&] {
        ExperimentSpec s = doc.spec;
        s.topomap.cache_dir = (dir_ / "run" / "topomaps").string();
        return s;
      }(),
      [&] {
        TopomapSpec t = doc.spec.topomap;
        t.cache_dir = (dir_ / "run" / "topomaps").string();
        return t;
      }(),
      1, make_trial_world(doc.spec, 1)->world, registry_, Logger(LogLevel::kOff));
  EXPECT_EQ(fs::path(cached).filename().string(), folders[1]);
  EXPECT_EQ(fs::last_write_time(info), written);
}

TEST_F(TempDir, ARecorderThatCannotReachTheGoalIsAnError) {
  const ExperimentDocument doc = load_experiment(topomap_experiment(dir_), {"time_limit=5"}, registry_);
  try {
    record_topomap(doc.spec, doc.spec.topomap, 0, registry_, Logger(LogLevel::kOff), (dir_ / "short").string());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("did not reach the goal"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "short"));
}

TEST_F(TempDir, TheShippedSimTrainedGnmReachesTheGoalOfAFreeCorridorDeterministically) {
  // The learned free-corridor experiment, one trial, the shipped GNM alone (tracked by the MPC),
  // the goal 6 m down the corridor.
  const std::vector<std::string> one{"trials=1", "time_limit=60", "mission.goal=[6.0, 0.0]",
                                     "methods.gnm_baseline=null", "methods.gnm_saferpath=null",
                                     "methods.nomad_baseline=null", "methods.nomad_mpc=null",
                                     "methods.nomad_saferpath=null", "methods.vint_baseline=null",
                                     "methods.vint_mpc=null", "methods.vint_saferpath=null"};
  const ExperimentDocument doc = load_experiment(config("experiments/paper/learned/free_corridor.yaml"), one, registry_);
  ASSERT_EQ(doc.spec.methods.size(), 1u);
  std::string records[2];
  for (int run = 0; run < 2; ++run) {
    RunOptions o;
    o.out_dir = (dir_ / ("run" + std::to_string(run))).string();
    o.quiet = true;
    o.figures = false;
    std::ostringstream ignored;
    run_experiment(doc, registry_, o, ignored);
    records[run] = test::file_text(dir_ / ("run" + std::to_string(run)) / "trials.jsonl");
  }
  const nlohmann::json r = nlohmann::json::parse(records[0]);
  EXPECT_TRUE(r.at("success").get<bool>()) << records[0];
  EXPECT_EQ(r.at("collisions").get<int>(), 0);
  EXPECT_EQ(records[0], records[1]);
}

}  // namespace
}  // namespace saferpath::experiment
