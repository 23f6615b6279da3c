#pragma once
// Runs an experiment's trials (in parallel, results independent of the job count) into a
// results folder, resumable.

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "saferpath/experiment/experiment_spec.h"
#include "saferpath/experiment/shards.h"
#include "saferpath/experiment/summary.h"

namespace saferpath::experiment {

// How --jobs runs trials in parallel.
//   kThreads:   worker threads of this process (default).
//   kProcesses: forked worker processes, a trial (all its methods) at a time — for methods
//               whose solvers allow one solve per process at a time (Ipopt with MUMPS, in the
//               `ipopt` refiner and the `mpc` Ipopt back end, is serialised within a process).
//               Start it from a process that has not yet run other threads (the CLI does not).
// The records are the same either way (tested).
enum class Workers { kThreads, kProcesses };

struct RunOptions {
  std::string out_dir;              // results folder (created)
  int jobs = 1;                     // workers (threads or processes), >= 1
  Workers workers = Workers::kThreads;
  bool resume = false;              // keep the trials already in out_dir, run the rest
  bool quiet = false;               // no progress output
  bool progress_bar = false;        // a live bar (on a terminal) instead of periodic lines
  bool figures = true;              // the figures the experiment's `outputs:` asks for
  std::optional<int> trials;        // override the experiment's trial count
  // Run only this shard's (trial, method) units into <out_dir>/shards/<index>/ (shards.h);
  // `saferpath merge` then writes the summary of the whole.
  std::optional<Shard> shard;
  std::vector<std::string> plugin_libraries;  // for the manifest
  // Polled between trials (threads) or every 100 ms (processes); once true the run stops:
  // process workers abandon their trials in progress, thread workers finish theirs.
  std::function<bool()> stop_requested;
};

struct RunResult {
  std::vector<MethodSummary> summaries;
  int trials_run = 0;      // (method, trial) pairs run now
  int trials_resumed = 0;  // pairs found in the folder
  int trials_total = 0;    // pairs the experiment has (trials x methods; a shard: its units)
  // The run was stopped (RunOptions::stop_requested): every finished pair is in trials.jsonl,
  // the summary files, figures and manifest are not written, `summaries` is empty.
  bool interrupted = false;
};

// Runs every (trial, method) pair not yet in the folder. Writes, in out_dir: trials.jsonl and
// timings.jsonl (appended and flushed per trial, in trial-major order whatever the job
// count), summary.csv, summary.md, config.yaml (the resolved experiment), manifest.json and
// (figures) paths_<method>.png and camera-frame figures frames/<method>/trial_<i>/ (+ .avi).
// A resumed run rewrites both files in that order at its end, so a folder finished in several
// runs (or an interrupted one) holds the same files as one run. A shard run (`shard`) writes
// trials.jsonl, timings.jsonl, config.yaml, frames/ and, once finished, manifest.json (with a
// `shard` entry) into <out_dir>/shards/<index>/, and no summary (`summaries` is empty).
// Throws std::runtime_error when the folder holds results of a different configuration (or
// results without --resume), when another run holds the folder's lock (`.lock`), when a resume
// finds a (method, trial) recorded twice or trials past `trials`, and ConfigError for
// configuration problems found while running.
// Progress goes to `progress`.
RunResult run_experiment(const ExperimentDocument& doc, const PluginRegistry& registry, const RunOptions& options,
                         std::ostream& progress);

}  // namespace saferpath::experiment
