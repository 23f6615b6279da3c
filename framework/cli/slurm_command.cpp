// saferpath slurm EXPERIMENT --shards N --out DIR: the experiment as a Slurm array job of N
// shards and a merge job that depends on them (docs/experiments.md, "Running on a cluster").
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "commands.h"
#include "exit_codes.h"
#include "saferpath/experiment/experiment_spec.h"
#include "saferpath/experiment/shards.h"
#include "saferpath/experiment/shell_words.h"
#include "slurm_scripts.h"

namespace saferpath::cli {
namespace {

namespace fs = std::filesystem;
using experiment::run_shell;
using experiment::shell_word;
using experiment::ShellOutput;

// How often --wait asks the scheduler.
constexpr std::chrono::seconds kPollPeriod{2};

std::string trimmed(const std::string& text) {
  const std::size_t a = text.find_first_not_of(" \t\r\n"), b = text.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? "" : text.substr(a, b - a + 1);
}

// Submits a script; returns its job id (sbatch --parsable prints "ID" or "ID;CLUSTER").
std::string submit(const std::string& options, const fs::path& script) {
  const ShellOutput r = run_shell("sbatch --parsable " + options + shell_word(script.string()));
  const std::string id = trimmed(r.output.substr(0, r.output.find(';')));
  if (r.status != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("sbatch could not submit " + script.string() + " (exit " + std::to_string(r.status) +
                             "): " + trimmed(r.output) +
                             (r.status == 127 ? "\n(is Slurm installed here?)"
                                              : "\n(is this a submit host of the cluster? sbatch reads $SLURM_CONF or "
                                                "/etc/slurm/slurm.conf; the scripts are written, submit them by hand with "
                                                "the commands --dry-run prints)"));
  return id;
}

// The shards without a finished manifest, as a --array list ("1,3").
std::string unfinished_shards(const std::string& out_dir, int shards) {
  std::string list;
  for (int k = 0; k < shards; ++k)
    if (!fs::exists(fs::path(experiment::shard_folder(out_dir, k)) / "manifest.json"))
      list += (list.empty() ? "" : ",") + std::to_string(k);
  return list;
}

// Waits until neither job is in the queue. Returns false (after cancelling the merge job) when
// the merge can never start because a shard failed.
bool wait_for(const std::string& array_id, const std::string& merge_id) {
  while (true) {
    const ShellOutput q = run_shell("squeue -h -o '%F|%T|%r'");
    if (q.status != 0) throw std::runtime_error("squeue failed while waiting: " + trimmed(q.output));
    bool listed = false;
    std::istringstream lines(q.output);
    for (std::string line; std::getline(lines, line);) {
      const std::string job = line.substr(0, line.find('|'));
      if (job != array_id && job != merge_id) continue;
      listed = true;
      if (job == merge_id && line.find("DependencyNeverSatisfied") != std::string::npos) {
        run_shell("scancel " + merge_id);
        return false;
      }
    }
    if (!listed) return true;
    std::this_thread::sleep_for(kPollPeriod);
  }
}

std::string job_name(const std::string& experiment) {
  std::string name = "saferpath-";
  for (char c : experiment) name += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ? c : '_';
  return name;
}

}  // namespace

int slurm(const Arguments& args) {
  if (args.positional.size() != 1) throw UsageError("slurm takes one EXPERIMENT file");
  if (!args.has("--shards")) throw UsageError("slurm needs --shards N (how many array tasks)");
  if (!args.has("--out")) throw UsageError("slurm needs --out DIR (a folder on a file system every node sees)");
  const int shards = static_cast<int>(args.integer("--shards", 1, 1, experiment::kMaxShards));

  // Refuse a bad experiment here, not in N jobs on the cluster.
  PluginRegistry registry(Logger(LogLevel::kWarn));
  const std::string seeds = args.value("--seeds", "evaluation");
  if (seeds != "evaluation" && seeds != "tuning")
    throw UsageError("--seeds must be 'evaluation' or 'tuning', not '" + seeds + "'");
  const experiment::ExperimentDocument doc = load_experiment_arguments(
      args, registry, seeds == "tuning" ? experiment::SeedSet::kTuning : experiment::SeedSet::kEvaluation);
  const long trials = args.integer("--trials", doc.spec.trials, 1, 1000000);
  const long units = trials * static_cast<long>(doc.spec.methods.size());
  if (shards > units)
    throw UsageError("--shards " + std::to_string(shards) + ": the experiment has " + std::to_string(units) +
                     " (trial, method) units, so at most " + std::to_string(units) + " shards");

  SlurmJob job;
  job.job_name = job_name(doc.spec.name);
  job.shards = shards;
  job.saferpath = fs::canonical("/proc/self/exe").string();
  job.experiment = fs::absolute(args.positional[0]).lexically_normal().string();
  job.working_dir = fs::current_path().string();
  job.out_dir = fs::absolute(args.value("--out")).lexically_normal().string();
  if (job.out_dir.find_first_of(" \t%") != std::string::npos)
    throw UsageError("--out " + job.out_dir + ": Slurm's #SBATCH --output cannot hold spaces or %");
  job.run_options = {"--seeds", seeds};
  if (args.has("--trials")) job.run_options.insert(job.run_options.end(), {"--trials", std::to_string(trials)});
  for (const std::string& s : args.values("--set")) job.run_options.insert(job.run_options.end(), {"--set", s});
  if (args.has("--methods")) job.run_options.insert(job.run_options.end(), {"--methods", args.value("--methods")});
  job.cpus = static_cast<int>(args.integer("--cpus", 1, 1, 4096));
  job.partition = args.value("--partition");
  job.time = args.value("--time");
  job.mem = args.value("--mem");
  job.account = args.value("--account");
  job.qos = args.value("--qos");
  job.sbatch_options = args.values("--sbatch-option");
  job.setup = args.values("--setup");
  if (const char* path = std::getenv("SAFERPATH_PLUGIN_PATH")) job.plugin_path = path;
  try {
    check_slurm_job(job);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }

  const fs::path slurm_dir = fs::path(job.out_dir) / "slurm";
  fs::create_directories(slurm_dir / "logs");
  const fs::path shards_file = slurm_dir / "shards.sbatch", merge_file = slurm_dir / "merge.sbatch";
  for (const auto& [file, text] : {std::pair{shards_file, shards_script(job)}, std::pair{merge_file, merge_script(job)}}) {
    std::ofstream out(file);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + file.string());
    fs::permissions(file, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  }
  std::cout << "wrote " << shards_file.string() << " (" << shards << " shards, " << units << " units, " << job.cpus
            << " CPU" << (job.cpus == 1 ? "" : "s") << " each) and " << merge_file.string() << "\n";
  if (args.has("--dry-run")) {
    std::cout << "submit them with:\n  id=$(sbatch --parsable " << shell_word(shards_file.string())
              << ")\n  sbatch --dependency=afterok:$id " << shell_word(merge_file.string()) << "\n";
    return with_load_failures(registry, kExitOk);
  }

  const auto submitted = fs::file_time_type::clock::now();
  const std::string array_id = submit("", shards_file);
  const std::string merge_id = submit("--dependency=afterok:" + array_id + " ", merge_file);
  std::cout << "submitted array job " << array_id << " (" << shards << " shards) and merge job " << merge_id
            << " (after all of them succeed)\n"
            << "  watch: squeue -j " << array_id << "," << merge_id << "   logs: " << (slurm_dir / "logs").string() << "/\n"
            << "  a shard failed? resubmit it alone: sbatch --array=K " << shell_word(shards_file.string())
            << ", then sbatch --dependency=afterok:<its id> " << shell_word(merge_file.string()) << "\n"
            << std::flush;
  if (!args.has("--wait")) return with_load_failures(registry, kExitOk);

  if (!wait_for(array_id, merge_id)) {
    std::cerr << "saferpath: error: shards " << unfinished_shards(job.out_dir, shards)
              << " did not finish, so the merge job was cancelled; see " << (slurm_dir / "logs").string()
              << "/shard_<K>.out, then resubmit them:\n  id=$(sbatch --parsable --array="
              << unfinished_shards(job.out_dir, shards) << " " << shell_word(shards_file.string())
              << ")\n  sbatch --dependency=afterok:$id " << shell_word(merge_file.string()) << "\n";
    return kExitRuntimeError;
  }
  const fs::path summary = fs::path(job.out_dir) / "summary.md";
  std::ifstream merged(summary);
  const fs::path manifest = fs::path(job.out_dir) / "manifest.json";
  if (!merged || !fs::exists(manifest) || fs::last_write_time(manifest) < submitted) {
    std::cerr << "saferpath: error: the merge job " << merge_id << " ended without writing " << summary.string()
              << "; see " << (slurm_dir / "logs" / "merge.out").string() << "\n";
    return kExitRuntimeError;
  }
  std::cout << merged.rdbuf() << "\nresults: " << job.out_dir << "\n";
  return with_load_failures(registry, kExitOk);
}

}  // namespace saferpath::cli
