// SPDX-License-Identifier: BSD-3-Clause
#include "service_runtime.hpp"

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <iostream>
#include <vector>

namespace perch::companion {

Notifier Notifier::from_environment() {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  if (socket == nullptr || socket[0] == '\0') return Notifier();
  int64_t watchdog = 0;
  const char* usec = std::getenv("WATCHDOG_USEC");
  const char* pid = std::getenv("WATCHDOG_PID");
  if (usec != nullptr && (pid == nullptr || std::atol(pid) == static_cast<long>(::getpid()))) {
    watchdog = std::atoll(usec);
  }
  return Notifier(socket, watchdog > 0 ? watchdog : 0);
}

Status Notifier::send(const std::string& message) const {
  if (!active()) return ok_status();
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (path_.size() >= sizeof addr.sun_path) {
    return make_error("NOTIFY_SOCKET " + path_ + ": path too long");
  }
  std::memcpy(addr.sun_path, path_.data(), path_.size());
  if (path_[0] == '@') addr.sun_path[0] = '\0';  // abstract namespace
  const socklen_t len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + path_.size());
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return make_error(std::string("NOTIFY_SOCKET: socket: ") + std::strerror(errno));
  const ssize_t n = ::sendto(fd, message.data(), message.size(), MSG_NOSIGNAL,
                             reinterpret_cast<const sockaddr*>(&addr), len);
  const int err = errno;
  ::close(fd);
  if (n != static_cast<ssize_t>(message.size())) {
    return make_error("NOTIFY_SOCKET " + path_ + ": " + std::strerror(err));
  }
  return ok_status();
}

namespace {

std::string utc_stamp() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(ms));
  return buf;
}

void write_all(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the console is gone: nothing better to do with it
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

Status ConsoleTee::start(const std::string& log_path, LineHook on_line) {
  if (!log_path.empty()) {
    log_fd_ = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0640);
    if (log_fd_ < 0)
      return make_error(log_path + ": cannot open log file: " + std::strerror(errno));
  }
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    return make_error(std::string("console pipe: ") + std::strerror(errno));
  }
  std::cerr.flush();
  saved_stderr_ = ::fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 3);
  ::dup2(fds[1], STDERR_FILENO);
  ::close(fds[1]);
  on_line_ = std::move(on_line);
  thread_ = std::thread([this, fd = fds[0]] { pump(fd); });
  return ok_status();
}

void ConsoleTee::pump(int read_fd) {
  std::string partial;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(read_fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    partial.append(buf, static_cast<std::size_t>(n));
    for (std::size_t nl; (nl = partial.find('\n')) != std::string::npos;) {
      const std::string line = partial.substr(0, nl);
      partial.erase(0, nl + 1);
      write_all(saved_stderr_, line + "\n");
      if (log_fd_ >= 0) write_all(log_fd_, utc_stamp() + line + "\n");
      if (on_line_) on_line_(line);
    }
  }
  if (!partial.empty()) {
    write_all(saved_stderr_, partial + "\n");
    if (log_fd_ >= 0) write_all(log_fd_, utc_stamp() + partial + "\n");
  }
  ::close(read_fd);
}

void ConsoleTee::stop() {
  if (saved_stderr_ < 0) return;
  std::cerr.flush();
  std::fflush(stderr);
  ::dup2(saved_stderr_, STDERR_FILENO);  // closes the pipe's last write end
  if (thread_.joinable()) thread_.join();
  ::close(saved_stderr_);
  saved_stderr_ = -1;
  if (log_fd_ >= 0) ::close(log_fd_);
  log_fd_ = -1;
}

}  // namespace perch::companion
