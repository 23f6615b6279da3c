#pragma once
// Sharded experiments: a run split into N deterministic parts that run anywhere (a Slurm array,
// several machines on a shared file system) and merge into the results folder one run would
// have written (docs/experiments.md, "Running on a cluster").

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "saferpath/experiment/summary.h"
#include "saferpath/plugin_registry.h"

namespace saferpath::experiment {

// Part `index` (0-based) of `count`.
struct Shard {
  int index = 0;
  int count = 1;
};

// The most shards one run may be split into.
inline constexpr int kMaxShards = 100000;

// Parses "K/N" (0 <= K < N <= kMaxShards). Throws std::invalid_argument saying what is wrong.
Shard parse_shard(const std::string& text);

// The units of work, (trial, method) pairs in trial-major order (unit u = trial * methods +
// method), that `shard` runs: the contiguous range [first, last) of the `units` in all.
// Contiguous ranges keep a trial's methods together, so they share its world and route plan.
// Every unit is in exactly one shard; the sizes differ by at most one.
struct UnitRange {
  std::size_t first = 0;
  std::size_t last = 0;
  bool contains(std::size_t unit) const { return unit >= first && unit < last; }
};
UnitRange shard_units(std::size_t units, Shard shard);

// The shard's results folder: <out>/shards/<index>.
std::string shard_folder(const std::string& out_dir, int index);

// What `merge_shards` found and wrote.
struct MergeResult {
  int shards = 0;
  std::size_t units = 0;
  std::vector<MethodSummary> summaries;
  std::string experiment;  // its name
  std::string summary_markdown;
};

// Merges <out>/shards/0..N-1 into <out>: checks that every shard finished (its manifest.json),
// that all ran the same resolved configuration (config.yaml), trial count, seed set, saferpath
// build and plugin libraries (SHA-256), and that every (trial, method) unit of the experiment
// is recorded exactly once, by the shard it belongs to; then writes trials.jsonl,
// timings.jsonl, summary.csv/md, trials.csv, figures (the shards' camera-frame figures copied),
// config.yaml and a manifest.json that lists the shards. The experiment is re-loaded from the
// shards' config.yaml with `registry`. Throws std::runtime_error naming what is missing or
// mismatched (and the command that runs a missing shard); writes nothing then. Refuses a
// folder that holds the results of an unsharded run.
MergeResult merge_shards(const std::string& out_dir, PluginRegistry& registry, bool figures, std::ostream& progress);

}  // namespace saferpath::experiment
