// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The companion as a child process: fork/exec with stdout and stderr to a
// log file, every other descriptor closed, stopped with SIGTERM (SIGKILL
// after a grace period). CPU time of the child is read at reaping (wait4).
#include <sys/types.h>
#include <string>
#include <vector>

#include "perch/companion/expected.hpp"

namespace perch::hil {

class ChildProcess {
 public:
  /// argv[0] is the executable path.
  static companion::Expected<ChildProcess> spawn(const std::vector<std::string>& argv,
                                                 const std::string& log_path);
  ChildProcess(ChildProcess&& o) noexcept : pid_(o.pid_), exit_(o.exit_), cpu_s_(o.cpu_s_) {
    o.pid_ = -1;
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ChildProcess& operator=(ChildProcess&&) = delete;
  ~ChildProcess() { stop(1.0); }

  /// True while it has not been reaped (it may be a zombie until then).
  bool running();
  void kill_now();  // SIGKILL, then reap
  /// SIGTERM, wait up to grace_s, then SIGKILL; reaps.
  void stop(double grace_s);
  /// Exit code, or -signal number; -1000 while running.
  int exit_status() const { return exit_; }
  double cpu_s() const { return cpu_s_; }
  pid_t pid() const { return pid_; }

 private:
  explicit ChildProcess(pid_t pid) : pid_(pid) {}
  bool reap(bool block);
  pid_t pid_ = -1;
  int exit_ = -1000;
  double cpu_s_ = 0;
};

}  // namespace perch::hil
