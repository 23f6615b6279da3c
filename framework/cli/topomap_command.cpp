// saferpath topomap record EXPERIMENT.yaml --trial I --out DIR: records trial I's topological map
// on the world's prior layer with the experiment's `topomap:` recorder.
#include <iostream>

#include "commands.h"
#include "exit_codes.h"
#include "saferpath/config_error.h"
#include "saferpath/experiment/topomap_recording.h"

namespace saferpath::cli {

int topomap_record(const Arguments& args) {
  if (args.positional.size() != 1) throw UsageError("topomap record takes one EXPERIMENT file");
  if (!args.has("--out")) throw UsageError("topomap record needs --out DIR (the topomap folder to write)");
  const std::string seeds = args.value("--seeds", "evaluation");
  if (seeds != "evaluation" && seeds != "tuning")
    throw UsageError("--seeds must be 'evaluation' or 'tuning', not '" + seeds + "'");
  PluginRegistry registry(Logger(LogLevel::kWarn));
  const experiment::ExperimentDocument doc = experiment::load_experiment(
      args.positional[0], args.values("--set"), registry,
      seeds == "tuning" ? experiment::SeedSet::kTuning : experiment::SeedSet::kEvaluation);
  if (!doc.spec.has_topomap)
    throw UsageError(args.positional[0] + " has no `topomap:` section (the recorder that drives the prior layer; "
                     "docs/experiments.md, \"Topological maps\")");
  const int trial = static_cast<int>(args.integer("--trial", 0, 0, doc.spec.trials - 1));
  const Logger logger(doc.log_level);
  const experiment::RecordedTopomap r = experiment::record_topomap(doc.spec, doc.spec.topomap, trial, registry, logger,
                                                                   args.value("--out"));
  std::cout << "topomap: " << r.folder << " (" << r.nodes << " nodes, " << r.path_length << " m driven, trial "
            << trial << ", key " << r.key << ")\n";
  return with_load_failures(registry, kExitOk);
}

}  // namespace saferpath::cli
