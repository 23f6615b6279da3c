#include "results_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace saferpath::experiment {

ResultsLock::ResultsLock(const std::filesystem::path& folder) {
  const std::string path = (folder / ".lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    char holder[32] = {};
    const ssize_t n = ::pread(fd_, holder, sizeof(holder) - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (why == EWOULDBLOCK)
      throw std::runtime_error("another saferpath run is writing to " + folder.string() +
                               (n > 0 ? " (process " + std::string(holder, static_cast<std::size_t>(n)) + ")" : "") +
                               "; wait for it to end, or use another --out");
    throw std::runtime_error("cannot lock " + path + ": " + std::strerror(why));
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) == 0) {
    const ssize_t written = ::pwrite(fd_, pid.data(), pid.size(), 0);
    (void)written;  // the process id is a courtesy for the message above
  }
}

ResultsLock::~ResultsLock() {
  if (fd_ >= 0) ::close(fd_);  // closing drops the lock
}

}  // namespace saferpath::experiment
