#include "saferpath/experiment/dataset_generation.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
#include <ostream>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "saferpath/config_schemas.h"
#include "saferpath/config_validation.h"
#include "saferpath/experiment/trial.h"
#include "saferpath/pipeline_document.h"
#include "saferpath/random.h"
#include "saferpath/sim/world_prior_map.h"
#include "saferpath/sim/world_schema.h"
#include "saferpath_git_revision.h"
#include "text_files.h"

namespace saferpath::experiment {
namespace fs = std::filesystem;

// trajectory.json: every field under its own name (to_json / from_json).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TrajectorySummary, name, index, family, world_seed, attempt, frames,
                                   perturbed_frames, length, outcome, truncated, camera_pitch, split, world)

namespace {

std::vector<std::string> family_names() {
  std::vector<std::string> names;
  for (WorldFamily f : all_world_families()) names.emplace_back(to_string(f));
  return names;
}

std::vector<WorldFamily> read_families(const Parameters& p, const std::string& key) {
  std::vector<WorldFamily> out;
  std::set<std::string> seen;
  for (const std::string& name : p.get_strings(key)) {
    const std::optional<WorldFamily> f = world_family_from_name(name);
    if (!f) {
      std::string all;
      for (const std::string& n : family_names()) all += (all.empty() ? "" : ", ") + n;
      p.fail(key, "unknown world family '" + name + "' (families: " + all + ")");
    }
    if (!seen.insert(name).second) p.fail(key, "names the family '" + name + "' twice");
    out.push_back(*f);
  }
  return out;
}

// One camera frame of the expert's drive.
struct Frame {
  cv::Mat rgb;
  Pose2 pose;
  bool contact = false;
  bool perturbed = false;  // the expert's guidance was in an imperfection episode
};

std::string format_index(int i) {
  std::ostringstream s;
  s << std::setw(5) << std::setfill('0') << i;
  return s.str();
}

TrajectoryPoses poses_from_json(const nlohmann::json& j) {
  TrajectoryPoses p;
  for (const auto& xy : j.at("position")) p.position.push_back({xy.at(0).get<double>(), xy.at(1).get<double>()});
  for (const auto& y : j.at("yaw")) p.yaw.push_back(y.get<double>());
  if (j.contains("perturbed"))
    for (const auto& f : j.at("perturbed")) p.perturbed.push_back(f.get<int>() != 0);
  return p;
}

RobotDescription with_pitch(const RobotDescription& robot, double pitch) {
  RobotDescription r = robot;
  CameraModel::Mount mount = robot.camera.mount();
  mount.pitch = pitch;
  r.camera = CameraModel(robot.camera.intrinsics(), mount);
  return r;
}

// Drives one generated world with the expert. Returns the kept frames (empty when rejected,
// with the reason in `why`).
std::vector<Frame> drive(const DatasetSpec& spec, const ProceduralWorld& generated, const sim::World& world,
                         const RobotDescription& robot, int index, const PluginRegistry& registry,
                         const Logger& logger, std::string& outcome, bool& truncated, std::string& why) {
  ExperimentSpec run = spec.base;
  run.robot = robot;
  run.start = generated.start;
  run.has_goal = true;
  run.goal = generated.goal;
  run.success = SuccessRule::kReachGoal;
  auto shared = std::make_shared<TrialWorld>();
  shared->index = index;
  shared->world = world;
  auto mission = std::make_shared<MissionContext>();
  mission->start = run.start;
  mission->goal = run.goal;
  mission->goal_tolerance = run.goal_tolerance;
  // The expert knows every obstacle.
  mission->prior = std::make_shared<sim::WorldPriorMap>(world, sim::LayerSet::all());
  shared->mission = std::move(mission);
  if (world.in_collision(run.start, robot.footprint)) {
    why = "the start pose touches an obstacle";
    return {};
  }
  std::vector<Frame> frames;
  int failed = 0;
  const FrameObserver observer = [&](const Observation& obs, const FrameReport& report) {
    Frame f;
    f.rgb = obs.rgb;  // run_trial renders every frame into fresh buffers
    f.pose = obs.state.pose;
    f.contact = world.in_collision(obs.state.pose, robot.footprint);
    f.perturbed = report.guidance.perturbed;
    failed += report.stage_failed ? 1 : 0;
    frames.push_back(std::move(f));
  };
  const TrialResult r = run_trial(run, 0, index, registry, logger, observer, shared);
  outcome = r.record.outcome;
  if (failed == static_cast<int>(frames.size())) {
    why = "the expert found no route (every frame failed)";
    return {};
  }
  truncated = false;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (!frames[i].contact) continue;
    const long keep = static_cast<long>(i) - static_cast<long>(std::ceil(spec.contact_backoff * run.frame_rate));
    frames.resize(static_cast<std::size_t>(std::max(0L, keep)));
    truncated = true;
    break;
  }
  if (static_cast<int>(frames.size()) < spec.min_frames) {
    why = "only " + std::to_string(frames.size()) + " frames (" + outcome + (truncated ? ", cut before a contact" : "") +
          "), fewer than min_frames";
    return {};
  }
  return frames;
}

}  // namespace

ParameterSchema dataset_schema() {
  ParameterSchema s;
  s.add_string("name", "", "Dataset name (manifest)").required();
  s.add_string("description", "", "What the dataset is for");
  s.add_strings("plugin_paths", {}, "Extra folders searched for plugin libraries (relative to this file)");
  s.add_int("seed", 0, "Seed base: trajectory i draws its world from derive_seed(seed, \"dataset/trajectory/i\")")
      .range(0, 9007199254740992.0);
  s.add_int("trajectories", 100, "Trajectories to write").range(1, 100000);
  s.add_strings("families", {}, "World families drawn in turn (trajectory i: families[i mod n])").required();
  s.add_strings("held_out", {}, "Families kept out of the data entirely (for evaluation; recorded in the manifest)");
  s.add_double("test_fraction", 0.1, "Share of trajectories listed in splits/test (drawn per trajectory)").range(0.0, 0.9);
  s.add_int("min_frames", 10, "Trajectories with fewer kept frames are rejected and redrawn").range(2, 100000);
  s.add_double("contact_backoff", 1.0, "Frames this long before a first contact are dropped with it")
      .unit("s")
      .range(0.0, 60.0);
  s.add_int("attempts", 8, "Worlds drawn for one trajectory before it is given up").range(1, 1000);
  s.add_optional(ParamType::kDoubles, "camera_pitch", "Camera pitch range [lo, hi] drawn per trajectory (default: the robot's)")
      .unit("rad")
      .length(2, 2)
      .range(-1.0, 1.0)
      ;
  s.add_enum("image_format", "jpg", {"jpg", "png"}, "Frame files (upstream datasets use jpg)");
  s.add_double("time_limit", 120.0, "Simulated time per trajectory").unit("s").range(1.0, 3600.0);
  s.add_double("goal_tolerance", 0.3, "The expert's success radius").unit("m").range(0.01, 10.0);
  s.add_enum("log_level", "error", {"debug", "info", "warn", "error", "off"}, "Least severe message logged");
  s.add_section("timing", timing_schema(), "Rates of the camera (= the dataset's frame rate), tracker and physics");
  s.add_section("robot", robot_schema(), "The robot (usually `extends: ../robots/NAME.yaml`)").required();
  s.add_section("expert", method_schema(),
                "The expert: route guidance planned on the whole world (every obstacle known) and the MPC")
      .required();
  return s;
}

DatasetSpec load_dataset(const std::string& path, const std::vector<std::string>& overrides, PluginRegistry& registry) {
  ValidatedDocument loaded = load_validated_document(path, overrides, registry, dataset_schema());
  const Parameters& p = loaded.parameters;
  DatasetSpec d;
  d.name = p.get_string("name");
  d.description = p.get_string("description");
  d.seed = static_cast<std::uint64_t>(p.get_int("seed"));
  d.trajectories = static_cast<int>(p.get_int("trajectories"));
  d.families = read_families(p, "families");
  if (d.families.empty()) p.fail("families", "must name at least one world family");
  d.held_out = read_families(p, "held_out");
  for (WorldFamily h : d.held_out)
    for (WorldFamily f : d.families)
      if (h == f) p.fail("held_out", std::string("'") + to_string(h) + "' is also in families");
  d.test_fraction = p.get_double("test_fraction");
  d.min_frames = static_cast<int>(p.get_int("min_frames"));
  d.contact_backoff = p.get_double("contact_backoff");
  d.attempts = static_cast<int>(p.get_int("attempts"));
  d.image_format = p.get_enum("image_format");
  d.base.name = d.name;
  d.base.seed = d.seed;
  d.base.evaluation_seed = d.seed;
  d.base.trials = d.trajectories;
  d.base.time_limit = p.get_double("time_limit");
  d.base.goal_tolerance = p.get_double("goal_tolerance");
  read_timing(p.get_section("timing"), d.base);
  d.base.robot = RobotDescription::from_parameters(p.get_section("robot"));
  d.base.methods = {method_from_parameters("expert", p.get_section("expert"))};
  d.base.paths_figure = false;
  d.base.frames.trials = 0;
  d.pitch_min = d.pitch_max = d.base.robot.camera.mount().pitch;
  if (p.has("camera_pitch")) {
    d.pitch_min = p.get_doubles("camera_pitch")[0];
    d.pitch_max = p.get_doubles("camera_pitch")[1];
    if (!(d.pitch_min <= d.pitch_max)) p.fail("camera_pitch", "must be [lo, hi] with lo <= hi");
  }
  d.config_yaml = to_yaml(to_config_node(p));
  return d;
}

std::string trajectory_json(const TrajectoryPoses& poses) {
  std::ostringstream o;
  o << std::setprecision(9) << "{\"position\": [";
  for (std::size_t i = 0; i < poses.position.size(); ++i)
    o << (i ? ", " : "") << "[" << poses.position[i].x << ", " << poses.position[i].y << "]";
  o << "], \"yaw\": [";
  for (std::size_t i = 0; i < poses.yaw.size(); ++i) o << (i ? ", " : "") << poses.yaw[i];
  o << "], \"perturbed\": [";
  for (std::size_t i = 0; i < poses.perturbed.size(); ++i) o << (i ? ", " : "") << (poses.perturbed[i] ? 1 : 0);
  o << "]}\n";
  return o.str();
}

double mean_frame_spacing(const std::vector<TrajectoryPoses>& trajectories) {
  double total = 0.0;
  long steps = 0;
  for (const TrajectoryPoses& t : trajectories)
    for (std::size_t i = 1; i < t.position.size(); ++i) {
      total += norm(t.position[i] - t.position[i - 1]);
      ++steps;
    }
  return steps > 0 ? total / static_cast<double>(steps) : 0.0;
}

DatasetResult generate_dataset(const DatasetSpec& spec, const PluginRegistry& registry, const std::string& out_dir,
                               std::ostream& progress) {
  const fs::path out(out_dir);
  fs::create_directories(out);
  const fs::path config_path = out / "config.yaml";
  if (fs::exists(config_path) && read_text_file(config_path) != spec.config_yaml)
    throw std::runtime_error("cannot write into " + out.string() + ": it holds a dataset of another configuration (" +
                             config_path.string() + " differs); choose another --out");
  write_text_file(config_path, spec.config_yaml);

  const Logger logger(LogLevel::kError);
  DatasetResult result;
  std::vector<TrajectorySummary> kept;
  std::vector<TrajectoryPoses> poses;
  nlohmann::json rejected = nlohmann::json::array();
  for (int i = 0; i < spec.trajectories; ++i) {
    const WorldFamily family = spec.families[static_cast<std::size_t>(i) % spec.families.size()];
    const std::string name = std::string(to_string(family)) + "_" + format_index(i);
    const fs::path folder = out / name;
    if (fs::exists(folder / "trajectory.json")) {
      try {
        kept.push_back(nlohmann::json::parse(read_text_file(folder / "trajectory.json")).get<TrajectorySummary>());
        poses.push_back(poses_from_json(nlohmann::json::parse(read_text_file(folder / "traj_data.json"))));
        ++result.resumed;
        continue;
      } catch (const std::exception&) {
        kept.resize(poses.size());  // an unreadable folder is written again
      }
    }
    const std::uint64_t trajectory_seed = derive_seed(spec.seed, "dataset/trajectory/" + std::to_string(i));
    std::mt19937_64 rng(derive_seed(trajectory_seed, "camera"));
    const double pitch = std::uniform_real_distribution<double>(spec.pitch_min, spec.pitch_max)(rng);
    const RobotDescription robot = with_pitch(spec.base.robot, spec.pitch_max > spec.pitch_min ? pitch : spec.pitch_min);
    std::vector<Frame> frames;
    std::string outcome, why, reasons;
    bool truncated = false;
    int attempt = 0;
    ProceduralWorld generated;
    std::uint64_t world_seed = 0;
    for (; attempt < spec.attempts && frames.empty(); ++attempt) {
      world_seed = derive_seed(trajectory_seed, "world/" + std::to_string(attempt));
      generated = generate_world(family, world_seed);
      const ConfigNode node = ConfigLoader().load_string(generated.scene_yaml, name + "/scene.yaml");
      const Parameters scene = ParameterValidator(nullptr).validate_or_throw(node, sim::world_schema());
      const sim::World world = sim::World::from_parameters(scene, world_seed);
      frames = drive(spec, generated, world, robot, i, registry, logger, outcome, truncated, why);
      if (frames.empty()) reasons += (reasons.empty() ? "" : "; ") + ("world " + std::to_string(attempt) + ": " + why);
    }
    if (frames.empty()) {
      ++result.rejected;
      rejected.push_back({{"index", i}, {"family", to_string(family)}, {"reasons", reasons}});
      progress << "dataset: trajectory " << i << " (" << to_string(family) << ") given up: " << reasons << "\n";
      continue;
    }
    TrajectorySummary t;
    t.name = name;
    t.index = i;
    t.family = to_string(family);
    t.world_seed = world_seed;
    t.attempt = attempt - 1;
    t.frames = static_cast<int>(frames.size());
    t.outcome = outcome;
    t.truncated = truncated;
    t.camera_pitch = robot.camera.mount().pitch;
    t.world = generated.summary;
    const double draw = static_cast<double>(derive_seed(spec.seed, "dataset/split/" + name) >> 11) * 0x1.0p-53;
    t.split = draw < spec.test_fraction ? "test" : "train";
    TrajectoryPoses p;
    for (const Frame& f : frames) {
      if (!p.position.empty()) t.length += norm(f.pose.position() - p.position.back());
      p.position.push_back(f.pose.position());
      p.yaw.push_back(f.pose.theta);
      p.perturbed.push_back(f.perturbed);
      t.perturbed_frames += f.perturbed ? 1 : 0;
    }
    const fs::path staging = out / (name + ".partial-" + std::to_string(::getpid()));
    std::error_code ec;
    fs::remove_all(staging, ec);
    fs::create_directories(staging);
    for (std::size_t k = 0; k < frames.size(); ++k) {
      cv::Mat bgr;
      cv::cvtColor(frames[k].rgb, bgr, cv::COLOR_RGB2BGR);
      const fs::path image = staging / (std::to_string(k) + "." + spec.image_format);
      if (!cv::imwrite(image.string(), bgr, {cv::IMWRITE_JPEG_QUALITY, 95}))
        throw std::runtime_error("cannot write " + image.string());
    }
    write_text_file(staging / "traj_data.json", trajectory_json(p));
    write_text_file(staging / "scene.yaml", "# " + generated.summary + "\n" + generated.scene_yaml);
    write_text_file(staging / "trajectory.json", nlohmann::json(t).dump(2) + "\n");
    fs::remove_all(folder, ec);
    fs::rename(staging, folder);
    kept.push_back(t);
    // As written (9 digits), so a resumed run computes the same manifest.
    poses.push_back(poses_from_json(nlohmann::json::parse(trajectory_json(p))));
    ++result.written;
    if ((result.written + result.resumed) % 10 == 0)
      progress << "dataset: " << result.written + result.resumed << " of " << spec.trajectories << " trajectories\n"
               << std::flush;
  }

  std::string train, test;
  std::map<std::string, std::pair<int, int>> per_family;  // trajectories, frames
  int perturbed_frames = 0;
  nlohmann::json list = nlohmann::json::array();
  for (const TrajectorySummary& t : kept) {
    (t.split == "test" ? test : train) += t.name + "\n";
    per_family[t.family].first += 1;
    per_family[t.family].second += t.frames;
    perturbed_frames += t.perturbed_frames;
    list.push_back(t);
  }
  fs::create_directories(out / "splits" / "train");
  fs::create_directories(out / "splits" / "test");
  write_text_file(out / "splits" / "train" / "traj_names.txt", train);
  write_text_file(out / "splits" / "test" / "traj_names.txt", test);
  nlohmann::json families = nlohmann::json::object();
  for (const auto& [f, n] : per_family) families[f] = {{"trajectories", n.first}, {"frames", n.second}};
  nlohmann::json held = nlohmann::json::array();
  for (WorldFamily h : spec.held_out) held.push_back(to_string(h));
  const CameraModel& camera = spec.base.robot.camera;
  nlohmann::json manifest = {
      {"format", "visualnav-transformer"},
      {"name", spec.name},
      {"description", spec.description},
      {"seed", spec.seed},
      {"git_revision", SAFERPATH_GIT_REVISION},
      {"frame_rate", spec.base.frame_rate},
      {"metric_waypoint_spacing", mean_frame_spacing(poses)},
      {"image_size", {camera.width(), camera.height()}},
      {"image_format", spec.image_format},
      {"camera_pitch", {spec.pitch_min, spec.pitch_max}},
      {"robot", spec.base.robot.name},
      {"families", families},
      {"perturbed_frames", perturbed_frames},
      {"held_out", held},
      {"trajectories", list},
      {"rejected", rejected},
      {"config", spec.config_yaml}};
  write_text_file(out / "manifest.json", manifest.dump(2) + "\n");
  return result;
}

}  // namespace saferpath::experiment
