#pragma once
// Training data from the simulator: an expert that knows every obstacle (OMPL on the whole
// world with clearance, tracked by the MPC, with occasional detours it recovers from) drives
// procedurally generated worlds, and its camera frames and poses are written in
// visualnav-transformer's training layout (docs/models.md, "Training data").

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "saferpath/config_node.h"
#include "saferpath/experiment/experiment_spec.h"
#include "saferpath/experiment/procedural_worlds.h"
#include "saferpath/parameters.h"
#include "saferpath/plugin_registry.h"

namespace saferpath::experiment {

// The schema of a dataset file (configs/datasets/*.yaml).
ParameterSchema dataset_schema();

// A validated dataset file.
struct DatasetSpec {
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  int trajectories = 1;
  std::vector<WorldFamily> families;   // trajectory i is drawn from families[i % size]
  std::vector<WorldFamily> held_out;   // never generated (kept for evaluation); recorded in the manifest
  double test_fraction = 0.1;          // share of trajectories in splits/test
  int min_frames = 10;                 // shorter trajectories are rejected
  double contact_backoff = 1.0;        // seconds of frames dropped before a first contact
  int attempts = 8;                    // worlds drawn per trajectory before it is given up
  double pitch_min = 0.0, pitch_max = 0.0;  // camera pitch drawn per trajectory (rad)
  std::string image_format = "jpg";
  ExperimentSpec base;                 // robot, rates, time limit, the expert as its one method
  std::string config_yaml;             // the resolved file (kept in the dataset folder)
};

// Loads and validates `path` with `overrides` (plugins from its search path into `registry`).
// Throws ConfigError (file:line:column) for every problem, e.g. a family named twice or in
// both `families` and `held_out`.
DatasetSpec load_dataset(const std::string& path, const std::vector<std::string>& overrides, PluginRegistry& registry);

// What one trajectory folder holds.
struct TrajectorySummary {
  std::string name;        // folder name: <family>_<index, 5 digits>
  int index = 0;
  std::string family;
  std::uint64_t world_seed = 0;
  int attempt = 0;         // worlds rejected before this one
  int frames = 0;
  int perturbed_frames = 0;  // frames whose expert guidance was in an imperfection episode
  double length = 0.0;     // metres between the first and the last kept frame, along the path
  std::string outcome;     // the expert's outcome (success, collision, stuck, timeout)
  bool truncated = false;  // frames before a contact were dropped
  double camera_pitch = 0.0;
  std::string split;       // "train" or "test"
  std::string world;       // the generated geometry in words
};

// The poses of a trajectory in upstream's traj_data.pkl fields (odom frame).
struct TrajectoryPoses {
  std::vector<Point2> position;  // metres
  std::vector<double> yaw;       // radians
  std::vector<bool> perturbed;   // per frame: the expert's guidance was in an imperfection episode
                                 // (Guidance::perturbed); empty in files written before it existed
};

// The JSON text of traj_data.json: {"position": [[x, y], ...], "yaw": [...], "perturbed": [0|1, ...]},
// 9 significant digits.
std::string trajectory_json(const TrajectoryPoses& poses);

// Mean distance between consecutive frames over every trajectory (upstream's
// metric_waypoint_spacing), 0 when no trajectory has two frames.
double mean_frame_spacing(const std::vector<TrajectoryPoses>& trajectories);

struct DatasetResult {
  int written = 0;   // trajectories generated now
  int resumed = 0;   // complete trajectory folders found and kept
  int rejected = 0;  // trajectories given up after `attempts` worlds
};

// Writes the dataset into `out_dir`: one folder per trajectory (0.jpg ... N-1.jpg, traj_data.json,
// scene.yaml, trajectory.json), splits/{train,test}/traj_names.txt, config.yaml and
// manifest.json (everything that went in, per-family counts, the held-out families, the frame
// spacing). Each trajectory folder is written under a temporary name and renamed into place,
// so a killed run loses at most the trajectory in progress, and a re-run keeps the finished
// ones. Throws std::runtime_error when `out_dir` holds a dataset of another configuration.
// Progress lines go to `progress`.
DatasetResult generate_dataset(const DatasetSpec& spec, const PluginRegistry& registry, const std::string& out_dir,
                               std::ostream& progress);

}  // namespace saferpath::experiment
