#pragma once
// Words quoted for a POSIX shell, for the commands saferpath prints or writes into scripts
// (a resume command, a Slurm batch script).

#include <string>

namespace saferpath::experiment {

// `word` as is when it holds only characters no shell treats specially, else in single quotes
// (an embedded ' written '\'').
std::string shell_word(const std::string& word);

}  // namespace saferpath::experiment
