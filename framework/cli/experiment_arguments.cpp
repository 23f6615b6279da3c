// The experiment an EXPERIMENT [--set ...] [--methods ...] command line names.
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.h"
#include "saferpath/experiment/method_selection.h"

namespace saferpath::cli {

experiment::ExperimentDocument load_experiment_arguments(const Arguments& args, PluginRegistry& registry,
                                                         experiment::SeedSet seeds) {
  const std::string& file = args.positional.at(0);
  std::vector<std::string> overrides = args.values("--set");
  if (!args.has("--methods")) return experiment::load_experiment(file, overrides, registry, seeds);
  // The methods are those the file and the overrides leave; the selection nulls the others.
  std::vector<std::string> names;
  for (const experiment::MethodSpec& m : experiment::load_experiment(file, overrides, registry, seeds).spec.methods)
    names.push_back(m.name);
  try {
    for (std::string& o : experiment::method_selection_overrides(names, args.value("--methods")))
      overrides.push_back(std::move(o));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return experiment::load_experiment(file, overrides, registry, seeds);
}

}  // namespace saferpath::cli
