#pragma once
// An exclusive lock on a results folder for the length of a run (internal to the experiment library).

#include <filesystem>

namespace saferpath::experiment {

// Holds flock(LOCK_EX) on `<folder>/.lock` from construction to destruction. The kernel drops
// the lock when the process ends in any way, so a killed run never leaves the folder locked.
// Throws std::runtime_error naming the folder (and the process id the lock file names) when
// another process holds it.
class ResultsLock {
 public:
  explicit ResultsLock(const std::filesystem::path& folder);
  ~ResultsLock();
  ResultsLock(const ResultsLock&) = delete;
  ResultsLock& operator=(const ResultsLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace saferpath::experiment
