#include "slurm_scripts.h"

#include <stdexcept>

#include "saferpath/experiment/shell_words.h"

namespace saferpath::cli {
namespace {

using experiment::shell_word;

bool only(const std::string& text, const std::string& allowed) {
  return !text.empty() && text.find_first_not_of(allowed) == std::string::npos;
}

void require(bool ok, const std::string& option, const std::string& value, const std::string& rule) {
  if (!ok) throw std::invalid_argument(option + " '" + value + "': " + rule);
}

// The #SBATCH lines both jobs share (partition, time, memory, account, qos, extra options).
std::string common_directives(const SlurmJob& job) {
  std::string out;
  if (!job.partition.empty()) out += "#SBATCH --partition=" + job.partition + "\n";
  if (!job.time.empty()) out += "#SBATCH --time=" + job.time + "\n";
  if (!job.mem.empty()) out += "#SBATCH --mem=" + job.mem + "\n";
  if (!job.account.empty()) out += "#SBATCH --account=" + job.account + "\n";
  if (!job.qos.empty()) out += "#SBATCH --qos=" + job.qos + "\n";
  for (const std::string& option : job.sbatch_options) out += "#SBATCH " + option + "\n";
  return out;
}

// What both jobs do before saferpath: stop at the first error, the submission's folder and
// plugin path, the user's set-up lines.
std::string preamble(const SlurmJob& job) {
  std::string out = "set -euo pipefail\ncd " + shell_word(job.working_dir) + "\n";
  if (!job.plugin_path.empty()) out += "export SAFERPATH_PLUGIN_PATH=" + shell_word(job.plugin_path) + "\n";
  for (const std::string& line : job.setup) out += line + "\n";
  return out;
}

std::string logs(const SlurmJob& job) { return job.out_dir + "/slurm/logs"; }

}  // namespace

void check_slurm_job(const SlurmJob& job) {
  const std::string name_chars = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-";
  for (const auto& [option, value] : {std::pair<std::string, std::string>{"--partition", job.partition},
                                      {"--account", job.account}, {"--qos", job.qos}})
    require(value.empty() || only(value, name_chars), option, value, "a Slurm name holds only A-Z a-z 0-9 _ . -");
  require(job.time.empty() || only(job.time, "0123456789:-"), "--time", job.time,
          "Slurm's time limit is MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS");
  if (!job.mem.empty()) {
    const std::string digits = job.mem.substr(0, job.mem.find_first_not_of("0123456789"));
    const std::string unit = job.mem.substr(digits.size());
    require(!digits.empty() && (unit.empty() || (unit.size() == 1 && std::string("KMGTkmgt").find(unit) != std::string::npos)),
            "--mem", job.mem, "a memory size is a number with an optional unit K, M, G or T (e.g. 4G)");
  }
  for (const std::string& option : job.sbatch_options)
    require(option.rfind("--", 0) == 0 && option.find('\n') == std::string::npos, "--sbatch-option", option,
            "an sbatch option starts with -- (e.g. --constraint=avx2) and is one line");
  for (const std::string& line : job.setup)
    require(line.find('\n') == std::string::npos, "--setup", line, "one shell line per --setup");
  for (const std::string& word : job.run_options)
    require(word.find('\n') == std::string::npos, "--set", word, "holds a newline");
}

std::string shards_script(const SlurmJob& job) {
  std::string command = shell_word(job.saferpath) + " run " + shell_word(job.experiment);
  for (const std::string& word : job.run_options) command += " " + shell_word(word);
  command += " --shard \"${SLURM_ARRAY_TASK_ID}/" + std::to_string(job.shards) + "\" --out " + shell_word(job.out_dir) +
             " --resume --jobs \"${SLURM_CPUS_PER_TASK:-1}\"";
  const std::string self = shell_word(job.out_dir + "/slurm/shards.sbatch");
  return "#!/bin/bash\n"
         "# Written by `saferpath slurm`: shard $SLURM_ARRAY_TASK_ID of " + std::to_string(job.shards) +
         " of an experiment (docs/experiments.md, \"Running on a cluster\").\n"
         "# Submit it again (after an edit, or for the shards that failed; each resumes its folder):\n"
         "#   sbatch " + self + "                 # every shard\n"
         "#   sbatch --array=3,5 " + self + "     # shards 3 and 5 only\n"
         "# then the merge: sbatch --dependency=afterok:<that job id> " + shell_word(job.out_dir + "/slurm/merge.sbatch") + "\n"
         "#SBATCH --job-name=" + job.job_name + "\n"
         "#SBATCH --array=0-" + std::to_string(job.shards - 1) + "\n"
         "#SBATCH --ntasks=1\n"
         "#SBATCH --cpus-per-task=" + std::to_string(job.cpus) + "\n"
         "#SBATCH --output=" + logs(job) + "/shard_%a.out\n" +
         common_directives(job) + preamble(job) + "exec " + command + "\n";
}

std::string merge_script(const SlurmJob& job) {
  return "#!/bin/bash\n"
         "# Written by `saferpath slurm`: merges the " + std::to_string(job.shards) +
         " shards into one results folder once they have all succeeded.\n"
         "#SBATCH --job-name=" + job.job_name + "-merge\n"
         "#SBATCH --ntasks=1\n"
         "#SBATCH --cpus-per-task=1\n"
         "#SBATCH --output=" + logs(job) + "/merge.out\n" +
         common_directives(job) + preamble(job) + "exec " + shell_word(job.saferpath) + " merge " + shell_word(job.out_dir) + "\n";
}

}  // namespace saferpath::cli
