#pragma once
// Exit codes of the saferpath command (documented in docs/cli.md).

namespace saferpath::cli {

enum ExitCode : int {
  kExitOk = 0,
  kExitUsage = 1,          // bad command line
  kExitInvalidConfig = 2,  // configuration refused (every problem printed with file:line:column)
  kExitPluginError = 3,    // a plugin library failed to load, or a plugin is unknown / failed to construct
  kExitRuntimeError = 4,   // anything else failed while running
};

}  // namespace saferpath::cli
