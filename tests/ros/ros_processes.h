#pragma once
// Test support for real ROS: a rosmaster on a free loopback port, and child processes (the
// nodes under test) started and stopped by pid.

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace saferpath::test {

// A free TCP port on 127.0.0.1 (bound and released; the kernel does not hand it out again at once).
int free_loopback_port();

// A child process: argv[0] is the executable's path; stdout and stderr go to `log`.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const std::string& log);
  ~ChildProcess();  // SIGKILL if still running
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  void signal(int sig) const;
  // The exit status once it has exited within `seconds` (128 + signal when killed by one).
  std::optional<int> wait_for(double seconds);
  bool running();
  std::string log_text() const;

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
  std::string log_;
};

// rosmaster --core on a free loopback port; sets ROS_MASTER_URI, ROS_IP and ROS_HOME (a fresh
// folder under `work`) in this process's environment, so that children and ros::init use it.
// Stops it by pid on destruction.
class RosMaster {
 public:
  explicit RosMaster(const std::string& work);
  ~RosMaster();
  const std::string& uri() const { return uri_; }
  int port() const { return port_; }

 private:
  std::string uri_;
  int port_ = 0;
  std::optional<ChildProcess> process_;
};

}  // namespace saferpath::test
