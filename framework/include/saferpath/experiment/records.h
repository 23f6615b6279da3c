#pragma once
// The results folder's per-trial files: trials.jsonl (deterministic records) and
// timings.jsonl (wall times), one JSON object per line, flushed as each is written.

#include <fstream>
#include <string>
#include <vector>

#include "saferpath/experiment/trial.h"

namespace saferpath::experiment {

std::string to_json_line(const TrialRecord& record);
std::string to_json_line(const TrialTimings& timings);
// Parse one line; throw std::runtime_error naming the problem.
TrialRecord trial_record_from_json(const std::string& line);
TrialTimings trial_timings_from_json(const std::string& line);

// Reads every complete record of a JSONL file (a final partial line — a run killed while
// writing — is ignored). Missing file: empty. A bad line throws std::runtime_error
// "FILE:LINE: bad trial record: ..." (its line number in the file).
std::vector<TrialRecord> read_trial_records(const std::string& path);
std::vector<TrialTimings> read_trial_timings(const std::string& path);

// Appends lines to a file and flushes after each, so a killed run loses at most the trial
// in progress. Not thread-safe: the runner serialises writes.
class JsonlAppender {
 public:
  // Opens `path` for appending (creating it). Throws std::runtime_error when it cannot.
  explicit JsonlAppender(const std::string& path);
  void append(const std::string& line);

 private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace saferpath::experiment
