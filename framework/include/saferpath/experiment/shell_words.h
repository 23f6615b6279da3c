#pragma once
// The POSIX shell: words quoted for the commands saferpath prints or writes into scripts (a
// resume command, a Slurm batch script), and command lines run through it.

#include <string>

namespace saferpath::experiment {

// `word` as is when it holds only characters no shell treats specially, else in single quotes
// (an embedded ' written '\'').
std::string shell_word(const std::string& word);

// What a shell command printed and how it ended.
struct ShellOutput {
  int status = -1;     // exit status; -1 when it could not run or was killed by a signal
  std::string output;  // stdout and stderr, interleaved as written
};

// Runs `command` with /bin/sh (stderr joined to stdout) and waits for it.
ShellOutput run_shell(const std::string& command);

}  // namespace saferpath::experiment
