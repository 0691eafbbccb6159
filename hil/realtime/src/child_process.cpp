// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace perch::hil {

companion::Expected<ChildProcess> ChildProcess::spawn(const std::vector<std::string>& argv,
                                                      const std::string& log_path) {
  if (::access(argv.at(0).c_str(), X_OK) != 0)
    return companion::make_error(argv[0] + ": not an executable (" + std::strerror(errno) + ")");
  const int log_fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0)
    return companion::make_error(log_path + ": cannot create (" + std::strerror(errno) + ")");
  std::vector<char*> args;
  for (const std::string& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const long max_fd = ::sysconf(_SC_OPEN_MAX);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(log_fd);
    return companion::make_error(std::string("fork: ") + std::strerror(errno));
  }
  if (pid == 0) {  // only async-signal-safe calls from here
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    for (long fd = 3; fd < (max_fd > 0 ? max_fd : 1024); ++fd)
      ::close(static_cast<int>(fd));
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  ::close(log_fd);
  return ChildProcess(pid);
}

bool ChildProcess::reap(bool block) {
  if (pid_ < 0) return true;
  int status = 0;
  rusage ru{};
  const pid_t r = ::wait4(pid_, &status, block ? 0 : WNOHANG, &ru);
  if (r == 0) return false;
  if (r == pid_) {
    exit_ = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
    cpu_s_ = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
             static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-6;
  }
  pid_ = -1;
  return true;
}

bool ChildProcess::running() {
  return !reap(false);
}

void ChildProcess::kill_now() {
  if (pid_ < 0) return;
  ::kill(pid_, SIGKILL);
  reap(true);
}

void ChildProcess::stop(double grace_s) {
  if (pid_ < 0) return;
  ::kill(pid_, SIGTERM);
  const timespec step{0, 10000000};
  for (double t = 0; t < grace_s; t += 0.01) {
    if (reap(false)) return;
    ::nanosleep(&step, nullptr);
  }
  kill_now();
}

}  // namespace perch::hil
