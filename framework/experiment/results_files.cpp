#include "results_files.h"

#include <algorithm>
#include <map>
#include <thread>

#include "saferpath/config_validation.h"
#include "saferpath/experiment/figures.h"
#include "saferpath/experiment/trial.h"
#include "saferpath/version.h"
#include "saferpath_git_revision.h"
#include "file_digest.h"
#include "text_files.h"

namespace saferpath::experiment {
namespace fs = std::filesystem;

std::string results_config_text(const ExperimentDocument& doc, const ExperimentSpec& spec) {
  // The seed set heads the file: a folder of tuning trials never resumes as evaluation trials.
  return "# seeds: " + std::string(to_string(spec.seed_set)) + " (base " + std::to_string(spec.seed) + ")\n" +
         to_yaml(to_config_node(doc.parameters));
}

void sort_canonically(const ExperimentSpec& spec, std::vector<TrialRecord>& records, std::vector<TrialTimings>& timings) {
  std::map<std::string, std::size_t> method_index;
  for (std::size_t m = 0; m < spec.methods.size(); ++m) method_index[spec.methods[m].name] = m;
  const auto key = [&](const std::string& method, int trial) { return std::make_pair(trial, method_index[method]); };
  std::stable_sort(records.begin(), records.end(),
                   [&](const TrialRecord& a, const TrialRecord& b) { return key(a.method, a.trial) < key(b.method, b.trial); });
  std::stable_sort(timings.begin(), timings.end(),
                   [&](const TrialTimings& a, const TrialTimings& b) { return key(a.method, a.trial) < key(b.method, b.trial); });
}

void write_record_files(const fs::path& out, const std::vector<TrialRecord>& records,
                        const std::vector<TrialTimings>& timings) {
  std::string trial_lines, timing_lines;
  for (const TrialRecord& r : records) trial_lines += to_json_line(r) + "\n";
  for (const TrialTimings& t : timings) timing_lines += to_json_line(t) + "\n";
  write_text_file(out / "trials.jsonl", trial_lines);
  write_text_file(out / "timings.jsonl", timing_lines);
}

nlohmann::json results_manifest(const ExperimentDocument& doc, const ExperimentSpec& spec,
                                const std::vector<std::string>& plugin_libraries, int jobs, bool processes) {
  nlohmann::json manifest = {{"saferpath_version", SAFERPATH_VERSION_STRING},
                             {"git_revision", SAFERPATH_GIT_REVISION},
                             {"experiment", spec.name},
                             {"experiment_file", doc.path},
                             {"overrides", spec.overrides},
                             {"seed", spec.seed},
                             {"seed_set", to_string(spec.seed_set)},
                             {"evaluation_seed", spec.evaluation_seed},
                             {"tuning_seed", spec.has_tuning_seed ? nlohmann::json(spec.tuning_seed) : nlohmann::json()},
                             {"trials", spec.trials},
                             {"trial_seeds", nlohmann::json::array()},
                             {"plugin_libraries", nlohmann::json::array()},
                             {"jobs", jobs},
                             {"workers", processes ? "processes" : "threads"},
                             {"host_threads", std::thread::hardware_concurrency()}};
  for (int t = 0; t < spec.trials; ++t) manifest["trial_seeds"].push_back(trial_seed(spec.seed, t));
  for (const std::string& library : plugin_libraries)
    manifest["plugin_libraries"].push_back({{"path", library}, {"sha256", file_sha256(library)}});
  return manifest;
}

std::vector<MethodSummary> write_summary_files(const ExperimentSpec& spec, const std::vector<TrialRecord>& records,
                                               const std::vector<TrialTimings>& timings, const fs::path& out,
                                               bool figures, const nlohmann::json& manifest) {
  std::vector<MethodSummary> summaries = summarize(spec, records, timings);
  write_text_file(out / "summary.csv", summary_csv(summaries));
  write_text_file(out / "trials.csv", trials_csv(spec, records));
  write_text_file(out / "summary.md", summary_markdown(spec, summaries));
  if (figures && spec.paths_figure)
    for (const MethodSpec& m : spec.methods)
      write_paths_figure(spec, m.name, records, (out / ("paths_" + m.name + ".png")).string());
  write_text_file(out / "manifest.json", manifest.dump(2) + "\n");
  return summaries;
}

}  // namespace saferpath::experiment
