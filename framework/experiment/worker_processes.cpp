#include "worker_processes.h"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <utility>
#include <vector>

namespace saferpath::experiment {
namespace {

// One Unix stream socket pair per worker. Caller -> worker: a task index (kQuit: exit).
// Worker -> caller: a kind byte, a length and that many bytes. Written with MSG_NOSIGNAL: a
// peer that is gone gives EPIPE, never SIGPIPE (which would kill the writer).
constexpr std::uint64_t kQuit = ~std::uint64_t{0};
constexpr char kReply = 'R', kError = 'E';

bool write_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::send(fd, p, size, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// False at end of file (or on an error) before `size` bytes.
bool read_all(int fd, void* data, std::size_t size) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t n = ::read(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool send_frame(int fd, char kind, const std::string& text) {
  const std::uint64_t size = text.size();
  return write_all(fd, &kind, 1) && write_all(fd, &size, sizeof size) && write_all(fd, text.data(), text.size());
}

[[noreturn]] void worker_main(int channel, const std::function<std::string(std::size_t)>& work) {
  std::uint64_t task = 0;
  while (read_all(channel, &task, sizeof task) && task != kQuit) {
    bool sent = false;
    try {
      sent = send_frame(channel, kReply, work(static_cast<std::size_t>(task)));
    } catch (const std::exception& e) {
      sent = send_frame(channel, kError, e.what());
    } catch (...) {
      sent = send_frame(channel, kError, "unknown exception");
    }
    if (!sent) break;
  }
  ::_exit(0);
}

struct Worker {
  pid_t pid = -1;
  int channel = -1;  // the caller's end of the socket pair
  bool busy = false;
  std::size_t task = 0;
};

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

std::string describe_exit(int status) {
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
                                  strsignal(WTERMSIG(status)) + ")";
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended";
}

class Pool {
 public:
  explicit Pool(std::function<std::string(std::size_t)> name_task) : name_task_(std::move(name_task)) {}
  ~Pool() { stop(); }

  void start(int count, const std::function<std::string(std::size_t)>& work) {
    std::fflush(nullptr);  // nothing buffered is written twice
    for (int i = 0; i < count; ++i) {
      int ends[2];
      if (::socketpair(AF_UNIX, SOCK_STREAM, 0, ends) != 0)
        throw std::runtime_error(std::string("worker processes: socketpair: ") + std::strerror(errno));
      const pid_t parent = ::getpid();
      const pid_t pid = ::fork();
      if (pid < 0) {
        ::close(ends[0]);
        ::close(ends[1]);
        throw std::runtime_error(std::string("worker processes: fork: ") + std::strerror(errno));
      }
      if (pid == 0) {
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        ::signal(SIGINT, SIG_IGN);  // the caller decides what an interrupt means
        ::signal(SIGTERM, SIG_IGN);
        if (::getppid() != parent) ::_exit(1);  // the caller died before prctl took effect
        for (Worker& w : workers_) close_fd(w.channel);  // the other workers' ends are not this one's
        ::close(ends[0]);
        worker_main(ends[1], work);
      }
      ::close(ends[1]);
      Worker w;
      w.pid = pid;
      w.channel = ends[0];
      workers_.push_back(w);
    }
  }

  // Sends `task` to worker `w`; throws if the worker is gone.
  void assign(Worker& w, std::size_t task) {
    const std::uint64_t index = task;
    if (!write_all(w.channel, &index, sizeof index)) fail_worker(w);
    w.busy = true;
    w.task = task;
  }

  // Asks an idle worker to exit and reaps it.
  void retire(Worker& w) {
    const std::uint64_t quit = kQuit;
    write_all(w.channel, &quit, sizeof quit);
    close_fd(w.channel);
    reap(w, false);
  }

  [[noreturn]] void fail_worker(Worker& w) {
    const std::size_t task = w.task;
    const bool busy = w.busy;
    const pid_t pid = w.pid;
    close_fd(w.channel);
    const int status = reap(w, true);
    throw std::runtime_error("worker process " + std::to_string(pid) + " " + describe_exit(status) +
                             (busy ? " while running " + (name_task_ ? name_task_(task) : "task " + std::to_string(task))
                                   : std::string()));
  }

  // Kills (when `force`) and waits for the worker; its exit status.
  int reap(Worker& w, bool force) {
    if (w.pid <= 0) return 0;
    int status = 0;
    if (force) {
      // A worker that reported an error or lost its channel exits by itself; give it a moment.
      for (int i = 0; i < 50 && ::waitpid(w.pid, &status, WNOHANG) == 0; ++i) ::usleep(2000);
      if (::waitpid(w.pid, &status, WNOHANG) == 0) {
        ::kill(w.pid, SIGKILL);
        ::waitpid(w.pid, &status, 0);
      }
    } else {
      while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
    const pid_t pid = w.pid;
    w.pid = -pid;  // reaped (kept negative for messages)
    return status;
  }

  void stop() {
    for (Worker& w : workers_) {
      close_fd(w.channel);
      if (w.pid > 0) {
        ::kill(w.pid, SIGKILL);
        int status = 0;
        ::waitpid(w.pid, &status, 0);
        w.pid = -w.pid;
      }
    }
  }

  std::vector<Worker>& workers() { return workers_; }

 private:
  std::function<std::string(std::size_t)> name_task_;
  std::vector<Worker> workers_;
};

}  // namespace

bool run_in_worker_processes(int workers, std::size_t task_count, const std::function<std::string(std::size_t)>& work,
                             const std::function<void(std::size_t, const std::string&)>& on_reply,
                             const std::function<std::string(std::size_t)>& name_task,
                             const std::function<bool()>& stop_requested) {
  if (task_count == 0) return true;
  const int count = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(1, workers)), task_count));
  Pool pool(name_task);
  pool.start(count, work);
  std::size_t next = 0;
  for (Worker& w : pool.workers()) pool.assign(w, next++);
  std::size_t done = 0;
  std::vector<pollfd> fds;
  std::vector<Worker*> polled;
  while (done < task_count) {
    fds.clear();
    polled.clear();
    for (Worker& w : pool.workers())
      if (w.busy) {
        fds.push_back({w.channel, POLLIN, 0});
        polled.push_back(&w);
      }
    if (stop_requested && stop_requested()) return false;  // the pool's destructor kills the workers
    const int ready = ::poll(fds.data(), fds.size(), stop_requested ? 100 : -1);
    if (ready < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("worker processes: poll: ") + std::strerror(errno));
    }
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].revents == 0) continue;
      Worker& w = *polled[i];
      char kind = 0;
      std::uint64_t size = 0;
      std::string text;
      bool ok = read_all(w.channel, &kind, 1) && read_all(w.channel, &size, sizeof size);
      if (ok) {
        text.resize(size);
        ok = read_all(w.channel, text.data(), text.size());
      }
      if (!ok) pool.fail_worker(w);
      if (kind == kError) throw std::runtime_error(text);
      w.busy = false;
      ++done;
      on_reply(w.task, text);
      if (next < task_count) {
        pool.assign(w, next++);
      } else {
        pool.retire(w);
      }
    }
  }
  return true;
}

}  // namespace saferpath::experiment
