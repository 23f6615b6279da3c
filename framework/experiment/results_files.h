#pragma once
// The files of a finished results folder, written the same way by a run and by a merge of
// shards (internal to the experiment library).

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "saferpath/experiment/experiment_spec.h"
#include "saferpath/experiment/records.h"
#include "saferpath/experiment/summary.h"

namespace saferpath::experiment {

// The text of a results folder's config.yaml: the seed set as a first comment line, then the
// resolved experiment. Two runs may share a folder only when these agree.
std::string results_config_text(const ExperimentDocument& doc, const ExperimentSpec& spec);

// Sorts records and timings trial-major, methods in the experiment's order: the order one
// uninterrupted run writes, whatever the job count, resumes or shards.
void sort_canonically(const ExperimentSpec& spec, std::vector<TrialRecord>& records, std::vector<TrialTimings>& timings);

// Writes trials.jsonl and timings.jsonl (whole, atomically) in the given order.
void write_record_files(const std::filesystem::path& out, const std::vector<TrialRecord>& records,
                        const std::vector<TrialTimings>& timings);

// The manifest every results folder has: version, git revision, experiment, seeds, trials and
// trial seeds, the plugin libraries (path and SHA-256 of each), the workers.
nlohmann::json results_manifest(const ExperimentDocument& doc, const ExperimentSpec& spec,
                                const std::vector<std::string>& plugin_libraries, int jobs, bool processes);

// Writes summary.csv, trials.csv, summary.md, the paths figures (when `figures` and the
// experiment asks for them) and manifest.json; returns the summaries.
std::vector<MethodSummary> write_summary_files(const ExperimentSpec& spec, const std::vector<TrialRecord>& records,
                                               const std::vector<TrialTimings>& timings,
                                               const std::filesystem::path& out, bool figures,
                                               const nlohmann::json& manifest);

}  // namespace saferpath::experiment
