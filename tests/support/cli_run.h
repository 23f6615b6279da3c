#pragma once
// Runs the `saferpath` command of the build (SAFERPATH_CLI) for tests of its output and exit codes.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace saferpath::test {

// What a command printed (stdout and stderr) and its exit code (-1 when it did not exit).
struct CliResult {
  int code = -1;
  std::string output;
};

// Runs `saferpath ARGUMENTS` with SAFERPATH_PLUGIN_PATH unset, or set to `plugin_path` when given.
inline CliResult run_cli(const std::string& arguments, const std::string& plugin_path = "") {
  const std::string env =
      plugin_path.empty() ? "env -u SAFERPATH_PLUGIN_PATH" : "env SAFERPATH_PLUGIN_PATH='" + plugin_path + "'";
  const std::string command = env + " '" + std::string(SAFERPATH_CLI) + "' " + arguments + " 2>&1";
  CliResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buffer{};
  while (std::size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) r.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace saferpath::test
