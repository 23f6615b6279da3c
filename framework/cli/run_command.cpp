// saferpath run EXPERIMENT.yaml: runs an experiment in the simulator and prints its table.
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "commands.h"
#include "exit_codes.h"
#include "saferpath/experiment/runner.h"

namespace saferpath::cli {

int run(const Arguments& args) {
  if (args.positional.size() != 1) throw UsageError("run takes one EXPERIMENT file");
  PluginRegistry registry(Logger(LogLevel::kError));
  const std::string seeds = args.value("--seeds", "evaluation");
  if (seeds != "evaluation" && seeds != "tuning")
    throw UsageError("--seeds must be 'evaluation' or 'tuning', not '" + seeds + "'");
  const experiment::SeedSet seed_set = seeds == "tuning" ? experiment::SeedSet::kTuning : experiment::SeedSet::kEvaluation;
  const experiment::ExperimentDocument doc =
      experiment::load_experiment(args.positional[0], args.values("--set"), registry, seed_set);
  experiment::RunOptions options;
  options.jobs = static_cast<int>(args.integer("--jobs", 1, 1, 256));
  // Processes by default: Ipopt solves (MUMPS) run one per process at a time, and Ipopt's
  // max_cpu_time counts the CPU time of the whole process (every thread's).
  const std::string workers = args.value("--workers", "processes");
  if (workers != "threads" && workers != "processes")
    throw UsageError("--workers must be 'threads' or 'processes', not '" + workers + "'");
  options.workers = workers == "processes" ? experiment::Workers::kProcesses : experiment::Workers::kThreads;
  if (args.has("--trials")) options.trials = static_cast<int>(args.integer("--trials", 1, 1, 1000000));
  // Tuning runs go beside the evaluation results by default, never into them.
  const std::string default_out = doc.spec.name + (seed_set == experiment::SeedSet::kTuning ? "_tuning" : "");
  options.out_dir = args.value("--out", (std::filesystem::path("results") / default_out).string());
  options.resume = args.has("--resume");
  options.quiet = args.has("--quiet");
  options.progress_bar = isatty(STDERR_FILENO) != 0;
  for (const LibraryInfo& l : registry.libraries()) options.plugin_libraries.push_back(l.path);
  const experiment::RunResult r = experiment::run_experiment(doc, registry, options, std::cerr);
  std::cout << experiment::summary_markdown(doc.spec, r.summaries) << "\n"
            << "results: " << options.out_dir << " (" << r.trials_run << " trials run, " << r.trials_resumed
            << " resumed)\n";
  return with_load_failures(registry, kExitOk);
}

}  // namespace saferpath::cli
