#pragma once
// Topological maps recorded in the simulator: a route expert drives a trial's world without its
// unseen obstacles and the camera frames along the way become the map's nodes (the upstream
// convention: 0.png ... N.png, plus odom.csv), as a person driving the robot once would.

#include <cstddef>
#include <memory>
#include <string>

#include "saferpath/experiment/experiment_spec.h"
#include "saferpath/experiment/trial.h"
#include "saferpath/logger.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/sim/world.h"

namespace saferpath::experiment {

// What record_topomap() wrote.
struct RecordedTopomap {
  std::string folder;
  std::size_t nodes = 0;
  bool reached_goal = false;  // the expert met the experiment's success rule on the prior layer
  double path_length = 0.0;   // metres driven
  std::string key;            // topomap_key() of the recording
};

// The world a trial's topomap is recorded in: `world` with its prior-layer obstacles only (the
// environment before the unseen obstacles were added), same floor and sky.
sim::World prior_layer_world(const sim::World& world);

// A hex fingerprint of everything a recording of trial `index` depends on: the world's prior
// obstacles, floor and sky, the camera and robot, the mission, the rates, the recorder's
// resolved pipeline and the node rule. Equal keys give identical recordings.
std::string topomap_key(const ExperimentSpec& spec, const TopomapSpec& topomap, int index, const sim::World& world);

// Drives trial `index`'s prior-layer world with `topomap.recorder` (deterministically: solver
// time limits are budgets only) and writes `folder`: node images 0.png ... N.png (the first
// frame, then one whenever the robot has travelled `spacing` metres — or `period` seconds have
// passed — since the previous node, and the last frame), odom.csv (node, time, x, y, theta of
// each node) and topomap.json (key, nodes, outcome). The folder is written under a temporary
// name and renamed into place, so a killed recording leaves no half map. Throws
// std::runtime_error when the expert does not reach the goal (a topomap that stops short would
// silently shorten every learned method's task), naming the trial and the outcome.
RecordedTopomap record_topomap(const ExperimentSpec& spec, const TopomapSpec& topomap, int index,
                               const PluginRegistry& registry, const Logger& logger, const std::string& folder);

// The topomap of trial `index` in `topomap.cache_dir`: reused when a folder with the same key is
// there (cache_dir/trial_<index>_<key>), recorded otherwise. Safe for concurrent callers of
// different trials; returns the folder.
std::string cached_topomap(const ExperimentSpec& spec, const TopomapSpec& topomap, int index, const sim::World& world,
                           const PluginRegistry& registry, const Logger& logger);

// `trial` with its mission's topomap set to cached_topomap() of that trial (the experiment's
// `topomap:` section; its cache_dir must be set).
std::shared_ptr<const TrialWorld> with_recorded_topomap(const ExperimentSpec& spec,
                                                        std::shared_ptr<const TrialWorld> trial,
                                                        const PluginRegistry& registry, const Logger& logger);

}  // namespace saferpath::experiment
