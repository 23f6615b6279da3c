#pragma once
// An experiment file: a scene, a robot, a mission, and methods (pipelines) compared on the
// same seeded trials.

#include <cstdint>
#include <string>
#include <vector>

#include "saferpath/config_node.h"
#include "saferpath/parameters.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/robot_description.h"
#include "saferpath/sim/latency.h"

namespace saferpath::experiment {

// How a trial succeeds.
enum class SuccessRule {
  kReachGoal,    // the robot's centre within goal_tolerance of the goal
  kLeaveRegion,  // the robot's centre outside `region` (exploration: leave the obstacle field)
};

// Which of an experiment's two seed bases a run draws its trials from. Parameters are tuned on
// the tuning trials; reported tables come from the evaluation trials, which no tuning saw.
enum class SeedSet { kEvaluation, kTuning };

// "evaluation" or "tuning".
const char* to_string(SeedSet set);

struct MethodSpec {
  std::string name;          // key in `methods:`
  std::string label;         // shown in tables (defaults to the name)
  Parameters pipeline;       // validated `pipeline:` section
  sim::LatencyModel latency; // when its commands take effect
};

// Which trials get camera-frame figures (frame_overlay.h), and how many.
struct FrameOutputs {
  int first_trial = 0;   // trials [first_trial, first_trial + trials) of every method
  int trials = 1;        // 0 = none
  int every = 4;         // every n-th camera frame of those trials
  int max_frames = 40;   // at most this many images per (method, trial)
  bool video = false;    // also every frame of those trials as an MJPG video (.avi)
};

// How an experiment records each trial's topological map (its `topomap:` section). The learned
// guidance sources of its methods navigate on it when they name no topomap folder of their own.
struct TopomapSpec {
  enum class Every { kDistance, kTime };
  MethodSpec recorder;        // drives the prior layer: a route expert and the MPC
  std::string recorder_yaml;  // the recorder's resolved section (for the cache key)
  Every every = Every::kDistance;
  double spacing = 0.5;       // metres of travel between nodes (every: distance)
  double period = 1.0;        // seconds between nodes (every: time)
  // The recorder's success radius (metres); <= 0 = the mission's goal_tolerance. Smaller puts the
  // goal node, the last frame before the recorder stops, nearer the goal.
  double goal_tolerance = 0.0;
  std::string cache_dir;      // where recordings are kept; the runner sets <results>/topomaps
};

struct ExperimentSpec {
  std::string name;
  std::string description;
  std::vector<std::string> overrides;  // the `--set` assignments applied, in order (summary.md lists them)
  std::uint64_t seed = 0;       // the seed base of this run: evaluation_seed or tuning_seed
  SeedSet seed_set = SeedSet::kEvaluation;
  std::uint64_t evaluation_seed = 0;
  std::uint64_t tuning_seed = 0;
  bool has_tuning_seed = false;
  int trials = 1;
  double time_limit = 60.0;     // seconds of simulated time per trial
  double frame_rate = 2.0;      // camera frames per second (the official RATE)
  double control_rate = 10.0;   // tracker ticks per second
  double physics_rate = 100.0;  // simulation steps per second
  Pose2 start;
  bool has_goal = false;
  Point2 goal;
  double goal_tolerance = 0.3;
  SuccessRule success = SuccessRule::kReachGoal;
  Bounds2 region;               // kLeaveRegion
  double stuck_time = 20.0;     // a failed trial with no progress for this long at its end is `stuck`
  double progress_distance = 0.1;  // metres closer to success than ever before counts as progress
  RobotDescription robot;
  Parameters scene;             // validated world section (sim::world_schema())
  std::vector<MethodSpec> methods;
  std::string guidance_note;    // which guidance produced the results (printed with every table)
  bool paths_figure = true;     // paths_<method>.png
  FrameOutputs frames;          // frames/<method>/trial_<i>/ and trial_<i>.avi
  bool has_topomap = false;     // the file has a `topomap:` section
  TopomapSpec topomap;
};

// The schema of an experiment file.
ParameterSchema experiment_schema();

// The `timing:` section (frame, control and physics rates) of experiment and dataset files.
ParameterSchema timing_schema();
// Reads a validated `timing:` section into `spec`; throws ConfigError when the control rate is
// below the frame rate or the physics rate below the control rate.
void read_timing(const Parameters& timing, ExperimentSpec& spec);

// One method: label, pipeline and latency (an experiment's `methods.NAME`, a topomap recorder,
// a dataset's expert).
ParameterSchema method_schema();
// The MethodSpec of a validated method section named `name`.
MethodSpec method_from_parameters(const std::string& name, const Parameters& method);

// A loaded experiment: the resolved tree (for the results folder) and the spec.
struct ExperimentDocument {
  std::string path;
  ConfigNode tree;
  Parameters parameters;
  ExperimentSpec spec;
  LogLevel log_level = LogLevel::kWarn;
};

// Loads `path`, applies `overrides`, loads the plugins of its search path into `registry`, and
// validates everything (scene, robot, every method's pipeline). `seeds` picks the seed base
// (kTuning needs the file's `tuning_seed`). Throws ConfigError.
ExperimentDocument load_experiment(const std::string& path, const std::vector<std::string>& overrides,
                                   PluginRegistry& registry, SeedSet seeds = SeedSet::kEvaluation);

}  // namespace saferpath::experiment
