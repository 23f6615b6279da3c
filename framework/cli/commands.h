#pragma once
// The saferpath sub-commands. Each returns an ExitCode and writes results to stdout,
// problems to stderr.

#include "arguments.h"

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
int dataset_generate(const Arguments& args);

}  // namespace saferpath::cli
