#pragma once
// Figures of an experiment's results (PNG, OpenCV).

#include <string>
#include <vector>

#include "saferpath/experiment/experiment_spec.h"
#include "saferpath/experiment/trial.h"

namespace saferpath::experiment {

// Top-down map of one method's trials: the obstacles of trial 0's world (prior layer dark,
// unseen layer light; other trials' random obstacles differ), every trial's path (green:
// success, red: failure), collision points (black crosses), start and goal (or the region).
// Writes `path` (PNG). Throws std::runtime_error when the image cannot be written.
void write_paths_figure(const ExperimentSpec& spec, const std::string& method,
                        const std::vector<TrialRecord>& records, const std::string& path);

}  // namespace saferpath::experiment
