// saferpath merge DIR: the results of a sharded run (run --shard K/N) as one run's.
#include <iostream>

#include "commands.h"
#include "exit_codes.h"
#include "saferpath/experiment/shards.h"

namespace saferpath::cli {

int merge(const Arguments& args) {
  if (args.positional.size() != 1) throw UsageError("merge takes one results folder (the --out of the shards)");
  PluginRegistry registry(Logger(LogLevel::kWarn));
  const experiment::MergeResult r =
      experiment::merge_shards(args.positional[0], registry, !args.has("--no-figures"), std::cerr);
  std::cout << r.summary_markdown << "\n"
            << "results: " << args.positional[0] << " (" << r.units << " (trial, method) units merged from " << r.shards
            << " shards)\n";
  return with_load_failures(registry, kExitOk);
}

}  // namespace saferpath::cli
