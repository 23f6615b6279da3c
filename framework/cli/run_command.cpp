// saferpath run EXPERIMENT.yaml: runs an experiment in the simulator and prints its table.
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>

#include "commands.h"
#include "exit_codes.h"
#include "saferpath/experiment/runner.h"
#include "saferpath/experiment/shell_words.h"

namespace saferpath::cli {
namespace {

using experiment::shell_word;

std::atomic<int> g_interrupt{0};  // the signal that asked the run to stop, 0 = none

// The first SIGINT / SIGTERM asks the runner to stop after saving what is done; a second one
// ends the process at once (the default action).
extern "C" void on_interrupt(int signal_number) {
  if (g_interrupt.exchange(signal_number) != 0) {
    ::signal(signal_number, SIG_DFL);
    ::raise(signal_number);
  }
}

// The command that finishes an interrupted run: the same experiment, seeds, trials and
// overrides, into the same folder.
std::string resume_command(const Arguments& args, const std::string& out) {
  std::string command = "saferpath run " + shell_word(args.positional[0]);
  if (args.has("--seeds")) command += " --seeds " + shell_word(args.value("--seeds"));
  if (args.has("--trials")) command += " --trials " + shell_word(args.value("--trials"));
  for (const std::string& s : args.values("--set")) command += " --set " + shell_word(s);
  if (args.has("--methods")) command += " --methods " + shell_word(args.value("--methods"));
  if (args.has("--shard")) command += " --shard " + shell_word(args.value("--shard"));
  return command + " --out " + shell_word(out) + " --resume";
}

}  // namespace

int run(const Arguments& args) {
  if (args.positional.size() != 1) throw UsageError("run takes one EXPERIMENT file");
  PluginRegistry registry(Logger(LogLevel::kWarn));
  const std::string seeds = args.value("--seeds", "evaluation");
  if (seeds != "evaluation" && seeds != "tuning")
    throw UsageError("--seeds must be 'evaluation' or 'tuning', not '" + seeds + "'");
  const experiment::SeedSet seed_set = seeds == "tuning" ? experiment::SeedSet::kTuning : experiment::SeedSet::kEvaluation;
  const experiment::ExperimentDocument doc = load_experiment_arguments(args, registry, seed_set);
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
  if (args.has("--shard")) {
    try {
      options.shard = experiment::parse_shard(args.value("--shard"));
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    const long units = static_cast<long>(options.trials.value_or(doc.spec.trials)) * static_cast<long>(doc.spec.methods.size());
    if (options.shard->count > units)
      throw UsageError("--shard " + args.value("--shard") + ": the experiment has " + std::to_string(units) +
                       " (trial, method) units, so at most " + std::to_string(units) + " shards");
  }
  options.quiet = args.has("--quiet");
  options.progress_bar = isatty(STDERR_FILENO) != 0;
  for (const LibraryInfo& l : registry.libraries()) options.plugin_libraries.push_back(l.path);
  options.stop_requested = [] { return g_interrupt.load() != 0; };
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
  const experiment::RunResult r = experiment::run_experiment(doc, registry, options, std::cerr);
  if (r.interrupted) {
    const int signal_number = g_interrupt.load();
    std::cerr << "\nsaferpath: interrupted by " << (signal_number == SIGTERM ? "SIGTERM" : "SIGINT") << ": "
              << r.trials_resumed + r.trials_run << " of " << r.trials_total << " (method, trial) pairs are in "
              << options.out_dir << " (" << r.trials_run << " from this run; "
              << (options.workers == experiment::Workers::kProcesses ? "the trials in progress were abandoned"
                                                                     : "the trials in progress were finished")
              << "); no summary was written. Finish it with:\n  " << resume_command(args, options.out_dir) << "\n";
    return 128 + signal_number;
  }
  if (options.shard) {
    std::cout << "shard " << options.shard->index << "/" << options.shard->count << ": " << r.trials_total
              << " (trial, method) units in " << experiment::shard_folder(options.out_dir, options.shard->index) << " ("
              << r.trials_run << " run, " << r.trials_resumed << " resumed); once every shard has finished:\n  saferpath merge "
              << shell_word(options.out_dir) << "\n";
    return with_load_failures(registry, kExitOk);
  }
  std::cout << experiment::summary_markdown(doc.spec, r.summaries) << "\n"
            << "results: " << options.out_dir << " (" << r.trials_run << " trials run, " << r.trials_resumed
            << " resumed)\n";
  return with_load_failures(registry, kExitOk);
}

}  // namespace saferpath::cli
