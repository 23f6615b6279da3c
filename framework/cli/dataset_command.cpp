// saferpath dataset generate CONFIG.yaml --out DIR: writes a training dataset from procedurally
// generated worlds (docs/models.md, "Training data").
#include <iostream>

#include "commands.h"
#include "exit_codes.h"
#include "saferpath/experiment/dataset_generation.h"

namespace saferpath::cli {

int dataset_generate(const Arguments& args) {
  if (args.positional.size() != 1) throw UsageError("dataset generate takes one CONFIG file");
  if (!args.has("--out")) throw UsageError("dataset generate needs --out DIR");
  PluginRegistry registry(Logger(LogLevel::kWarn));
  std::vector<std::string> overrides = args.values("--set");
  if (args.has("--trajectories"))
    overrides.push_back("trajectories=" + std::to_string(args.integer("--trajectories", 1, 1, 100000)));
  const experiment::DatasetSpec spec = experiment::load_dataset(args.positional[0], overrides, registry);
  const experiment::DatasetResult r = experiment::generate_dataset(spec, registry, args.value("--out"), std::cerr);
  std::cout << "dataset: " << args.value("--out") << " (" << r.written << " trajectories written, " << r.resumed
            << " kept from an earlier run, " << r.rejected << " given up)\n";
  return with_load_failures(registry, kExitOk);
}

}  // namespace saferpath::cli
