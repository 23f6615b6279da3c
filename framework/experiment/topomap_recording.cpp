#include "saferpath/experiment/topomap_recording.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "saferpath/experiment/trial.h"
#include "saferpath/random.h"
#include "saferpath/sim/world_prior_map.h"
#include "text_files.h"

namespace saferpath::experiment {
namespace fs = std::filesystem;

namespace {

void describe_colour(std::ostream& o, const sim::Colour& c) {
  o << static_cast<int>(c.r) << ',' << static_cast<int>(c.g) << ',' << static_cast<int>(c.b);
}

// One node of the map being recorded.
struct Node {
  double time = 0.0;
  Pose2 pose;
  cv::Mat rgb;
};

}  // namespace

sim::World prior_layer_world(const sim::World& world) {
  std::vector<sim::Obstacle> prior;
  for (const sim::Obstacle& o : world.obstacles())
    if (o.layer == sim::Layer::kPrior) prior.push_back(o);
  return sim::World(world.floor(), world.sky(), std::move(prior));
}

std::string topomap_key(const ExperimentSpec& spec, const TopomapSpec& topomap, int index, const sim::World& world) {
  std::ostringstream o;
  o << std::setprecision(17) << "topomap v1\nseed " << trial_seed(spec.seed, index) << "\nfloor ";
  describe_colour(o, world.floor().colour);
  o << ' ';
  describe_colour(o, world.floor().checker_colour);
  o << ' ' << world.floor().checker_size << "\nsky ";
  describe_colour(o, world.sky());
  o << '\n';
  for (const sim::Obstacle& b : world.obstacles()) {
    if (b.layer != sim::Layer::kPrior) continue;
    o << (b.shape == sim::Obstacle::Shape::kBox ? "box " : "cylinder ") << b.centre.x << ' ' << b.centre.y << ' '
      << b.yaw << ' ' << b.half_x << ' ' << b.half_y << ' ' << b.radius << ' ' << b.height << ' ';
    describe_colour(o, b.colour);
    o << '\n';
  }
  const CameraModel& c = spec.robot.camera;
  o << "camera " << c.intrinsics().fx << ' ' << c.intrinsics().fy << ' ' << c.intrinsics().cx << ' '
    << c.intrinsics().cy << ' ' << c.width() << ' ' << c.height();
  for (double k : c.intrinsics().distortion) o << ' ' << k;
  o << " mount " << c.mount().height << ' ' << c.mount().x_offset << ' ' << c.mount().y_offset << ' '
    << c.mount().pitch << "\nrobot " << spec.robot.name << ' ' << spec.robot.footprint.circumscribed_radius() << ' '
    << spec.robot.max_linear_velocity << ' ' << spec.robot.max_angular_velocity << "\nmission " << spec.start.x << ' '
    << spec.start.y << ' ' << spec.start.theta << ' ' << spec.has_goal << ' ' << spec.goal.x << ' ' << spec.goal.y
    << ' ' << spec.goal_tolerance << ' ' << static_cast<int>(spec.success) << ' ' << spec.region.min.x << ' '
    << spec.region.min.y << ' ' << spec.region.max.x << ' ' << spec.region.max.y << "\nrates " << spec.frame_rate
    << ' ' << spec.control_rate << ' ' << spec.physics_rate << ' ' << spec.time_limit << "\nnodes "
    << static_cast<int>(topomap.every) << ' ' << topomap.spacing << ' ' << topomap.period << "\nrecorder\n"
    << topomap.recorder_yaml;
  // Only a set recorder radius enters the key, so maps recorded before the key existed keep theirs.
  if (topomap.goal_tolerance > 0.0) o << "\nrecorder goal tolerance " << topomap.goal_tolerance;
  std::ostringstream hex;
  hex << std::hex << std::setw(16) << std::setfill('0') << derive_seed(0, o.str());
  return hex.str();
}

RecordedTopomap record_topomap(const ExperimentSpec& spec, const TopomapSpec& topomap, int index,
                               const PluginRegistry& registry, const Logger& logger, const std::string& folder) {
  const std::shared_ptr<const TrialWorld> full = make_trial_world(spec, index);
  auto shared = std::make_shared<TrialWorld>();
  shared->index = index;
  shared->world = prior_layer_world(full->world);
  auto mission = std::make_shared<MissionContext>(*full->mission);
  if (topomap.goal_tolerance > 0.0) mission->goal_tolerance = topomap.goal_tolerance;
  mission->prior = std::make_shared<sim::WorldPriorMap>(shared->world);
  mission->topomap.clear();
  shared->mission = std::move(mission);
  shared->solvable = true;

  ExperimentSpec recording = spec;
  recording.methods = {topomap.recorder};
  if (topomap.goal_tolerance > 0.0) recording.goal_tolerance = topomap.goal_tolerance;
  recording.methods[0].latency = sim::LatencyModel{};  // commands take effect at once
  recording.has_topomap = false;

  std::vector<Node> nodes;
  double travelled = 0.0;
  Point2 last_position = spec.start.position();
  const auto keep = [&](const Observation& obs) {
    Node n;
    n.time = obs.time;
    n.pose = obs.state.pose;
    n.rgb = obs.rgb;  // run_trial renders every frame into fresh buffers
    nodes.push_back(std::move(n));
    travelled = 0.0;
  };
  Observation last_frame;
  const FrameObserver observer = [&](const Observation& obs, const FrameReport&) {
    travelled += norm(obs.state.pose.position() - last_position);
    last_position = obs.state.pose.position();
    if (nodes.empty()) {
      keep(obs);
    } else if (topomap.every == TopomapSpec::Every::kDistance ? travelled + 1e-9 >= topomap.spacing
                                                              : obs.time - nodes.back().time + 1e-9 >= topomap.period) {
      keep(obs);
    }
    last_frame = obs;
  };
  const TrialResult result = run_trial(recording, 0, index, registry, logger.child("topomap"), observer, shared);
  const TrialRecord& r = result.record;
  if (!r.success)
    throw std::runtime_error("topomap of trial " + std::to_string(index) + ": the recorder did not reach the goal on " +
                             "the prior layer (outcome " + r.outcome + " after " + std::to_string(r.time) +
                             " s); a shorter map would shorten the learned methods' task");
  // The last frame is the goal's node unless a node was kept at that very frame.
  if (!last_frame.rgb.empty() && (nodes.empty() || nodes.back().time < last_frame.time)) keep(last_frame);

  RecordedTopomap out;
  out.folder = folder;
  out.nodes = nodes.size();
  out.reached_goal = r.success;
  out.path_length = r.path_length;
  out.key = topomap_key(spec, topomap, index, full->world);

  const fs::path target(folder);
  const fs::path staging = target.string() + ".partial-" + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(staging, ec);
  fs::create_directories(staging);
  std::ostringstream odom;
  odom << std::setprecision(9) << "node,time,x,y,theta\n";
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    cv::Mat bgr;
    cv::cvtColor(nodes[i].rgb, bgr, cv::COLOR_RGB2BGR);
    const fs::path image = staging / (std::to_string(i) + ".png");
    if (!cv::imwrite(image.string(), bgr)) throw std::runtime_error("cannot write " + image.string());
    odom << i << ',' << nodes[i].time << ',' << nodes[i].pose.x << ',' << nodes[i].pose.y << ',' << nodes[i].pose.theta
         << '\n';
  }
  write_text_file(staging / "odom.csv", odom.str());
  nlohmann::json info = {{"key", out.key},
                         {"trial", index},
                         {"trial_seed", trial_seed(spec.seed, index)},
                         {"nodes", out.nodes},
                         {"outcome", r.outcome},
                         {"time", r.time},
                         {"path_length", r.path_length},
                         {"every", topomap.every == TopomapSpec::Every::kTime ? "time" : "distance"},
                         {"spacing", topomap.spacing},
                         {"period", topomap.period},
                         {"goal_tolerance", topomap.goal_tolerance > 0.0 ? topomap.goal_tolerance : spec.goal_tolerance}};
  write_text_file(staging / "topomap.json", info.dump(2) + "\n");
  fs::remove_all(target, ec);
  if (!target.parent_path().empty()) fs::create_directories(target.parent_path());
  fs::rename(staging, target);
  logger.info("topomap of trial ", index, ": ", out.nodes, " nodes over ", r.path_length, " m in ", target.string());
  return out;
}

std::string cached_topomap(const ExperimentSpec& spec, const TopomapSpec& topomap, int index, const sim::World& world,
                           const PluginRegistry& registry, const Logger& logger) {
  if (topomap.cache_dir.empty()) throw std::invalid_argument("cached_topomap: no cache folder set");
  const std::string key = topomap_key(spec, topomap, index, world);
  const fs::path folder = fs::path(topomap.cache_dir) / ("trial_" + std::to_string(index) + "_" + key);
  const fs::path info = folder / "topomap.json";
  if (fs::exists(info)) {
    try {
      if (nlohmann::json::parse(read_text_file(info)).at("key") == key) return folder.string();
    } catch (const std::exception&) {
      // An unreadable record is recorded again below.
    }
  }
  record_topomap(spec, topomap, index, registry, logger, folder.string());
  return folder.string();
}

}  // namespace saferpath::experiment

namespace saferpath::experiment {

std::shared_ptr<const TrialWorld> with_recorded_topomap(const ExperimentSpec& spec,
                                                        std::shared_ptr<const TrialWorld> trial,
                                                        const PluginRegistry& registry, const Logger& logger) {
  auto copy = std::make_shared<TrialWorld>(*trial);
  auto mission = std::make_shared<MissionContext>(*trial->mission);
  mission->topomap = cached_topomap(spec, spec.topomap, trial->index, trial->world, registry, logger);
  copy->mission = std::move(mission);
  return copy;
}

}  // namespace saferpath::experiment
