#pragma once
// The batch scripts `saferpath slurm` writes: an array job of the experiment's shards and the
// merge job that runs after them (docs/experiments.md, "Running on a cluster").

#include <string>
#include <vector>

namespace saferpath::cli {

// What goes into the two scripts. Paths are absolute (the jobs start elsewhere).
struct SlurmJob {
  std::string job_name;                   // --job-name (the merge job adds "-merge")
  int shards = 1;                         // array tasks 0..shards-1
  std::string saferpath;                  // the saferpath executable
  std::string experiment;                 // the experiment file
  std::string working_dir;                // the jobs cd here first (relative --set paths resolve as at submission)
  std::string out_dir;                    // the results folder (shards in out_dir/shards/K)
  std::vector<std::string> run_options;   // --seeds, --trials, --set ... as given to `saferpath slurm`
  int cpus = 1;                           // --cpus-per-task; each shard runs --jobs this many
  std::string partition, time, mem, account, qos;  // "" = the cluster's default
  std::vector<std::string> sbatch_options;         // more #SBATCH lines, each "--name[=value]"
  std::vector<std::string> setup;                  // shell lines run before saferpath (module load ...)
  std::string plugin_path;                         // SAFERPATH_PLUGIN_PATH at submission ("" = unset)
};

// Throws std::invalid_argument naming the option when a value would break a script line: a
// newline anywhere, a time that is not Slurm's [D-]HH:MM:SS / MM / MM:SS form, a memory size
// that is not a number with an optional K/M/G/T, a partition/account/qos name outside
// [A-Za-z0-9_.-], an sbatch option that does not start with "--".
void check_slurm_job(const SlurmJob& job);

// The array job: one task per shard, each `saferpath run ... --shard $SLURM_ARRAY_TASK_ID/N
// --out DIR --resume`, logs in DIR/slurm/logs/shard_<K>.out.
std::string shards_script(const SlurmJob& job);

// The merge job: `saferpath merge DIR`, log in DIR/slurm/logs/merge.out.
std::string merge_script(const SlurmJob& job);

}  // namespace saferpath::cli
