#pragma once
// The saferpath sub-commands. Each returns an ExitCode and writes results to stdout,
// problems to stderr.

#include "arguments.h"
#include "saferpath/experiment/experiment_spec.h"
#include "saferpath/plugin_registry.h"

namespace saferpath::cli {

int plugins_list(const Arguments& args);
int plugins_describe(const Arguments& args);
int config_reference(const Arguments& args);
int validate(const Arguments& args);
int config_dump(const Arguments& args);
int dry_run(const Arguments& args);
int run(const Arguments& args);
int replay(const Arguments& args);
int topomap_record(const Arguments& args);
int topomap_from_bag(const Arguments& args);
int dataset_generate(const Arguments& args);
int merge(const Arguments& args);
int slurm(const Arguments& args);

// The experiment of a `run` / `slurm` command line (its one positional EXPERIMENT), with its
// `--set` overrides and, with `--methods PATTERNS`, only the methods those select
// (experiment/method_selection.h); a selection that matches nothing is a UsageError.
experiment::ExperimentDocument load_experiment_arguments(const Arguments& args, PluginRegistry& registry,
                                                         experiment::SeedSet seeds);

// The one rule for plugin libraries that failed to load (docs/cli.md, "Exit codes"): every
// command carries on with the libraries that loaded (each failure was printed as it happened),
// and a command that would exit with `code` 0 says how many failed and exits 3 instead.
int with_load_failures(const PluginRegistry& registry, int code);

}  // namespace saferpath::cli
