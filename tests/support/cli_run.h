#pragma once
// Runs the `saferpath` command of the build (SAFERPATH_CLI) for tests of its output and exit codes.

#include <string>

#include "saferpath/experiment/shell_words.h"

namespace saferpath::test {

// What a command printed (stdout and stderr) and its exit code (-1 when it did not exit).
struct CliResult {
  int code = -1;
  std::string output;
};

// Runs `saferpath ARGUMENTS` with SAFERPATH_PLUGIN_PATH unset, or set to `plugin_path` when given.
inline CliResult run_cli(const std::string& arguments, const std::string& plugin_path = "") {
  const std::string env = plugin_path.empty() ? "env -u SAFERPATH_PLUGIN_PATH"
                                              : "env SAFERPATH_PLUGIN_PATH=" + experiment::shell_word(plugin_path);
  const experiment::ShellOutput r =
      experiment::run_shell(env + " " + experiment::shell_word(SAFERPATH_CLI) + " " + arguments);
  return {r.status, r.output};
}

}  // namespace saferpath::test
