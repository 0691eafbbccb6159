// SPDX-License-Identifier: BSD-3-Clause
// What `perch-companion run|mission --config FILE` adds around the command
// when it runs as a systemd service (packaging/systemd/):
//
// - Notifier: the sd_notify protocol written here (no libsystemd): one
//   datagram per message ("READY=1", "WATCHDOG=1", "STATUS=...",
//   "STOPPING=1") to the AF_UNIX socket named by $NOTIFY_SOCKET ('@' for
//   the abstract namespace). Without NOTIFY_SOCKET it does nothing.
// - ConsoleTee: the command's stderr (its console: transitions, errors and
//   the status line its loop prints every 5 s) goes through a pipe to a
//   thread that copies each line to the original stderr (journald under
//   systemd) and, stamped with UTC time, to a log file in the log folder.
//   Each line is proof that the command's loop is alive, so the tee feeds
//   the watchdog with it: a loop that hangs (or a camera that stops, after
//   which `run` prints nothing) goes silent, systemd's WatchdogSec expires
//   and the unit is restarted.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <thread>

#include "perch/companion/expected.hpp"

namespace perch::companion {

class Notifier {
 public:
  // Reads NOTIFY_SOCKET, WATCHDOG_USEC and WATCHDOG_PID (the watchdog is
  // this process's only when WATCHDOG_PID is unset or our pid).
  static Notifier from_environment();
  explicit Notifier(std::string socket_path = "", int64_t watchdog_usec = 0)
      : path_(std::move(socket_path)), watchdog_usec_(watchdog_usec) {}

  bool active() const { return !path_.empty(); }
  int64_t watchdog_usec() const { return watchdog_usec_; }
  // Sends one message; an error names the socket.
  Status send(const std::string& message) const;

 private:
  std::string path_;
  int64_t watchdog_usec_ = 0;
};

class ConsoleTee {
 public:
  using LineHook = std::function<void(const std::string& line)>;
  ConsoleTee() = default;
  ConsoleTee(const ConsoleTee&) = delete;
  ConsoleTee& operator=(const ConsoleTee&) = delete;
  ~ConsoleTee() { stop(); }

  // Redirects fd 2. log_path may be empty (console only); a log file that
  // cannot be opened is an error (nothing redirected then).
  Status start(const std::string& log_path, LineHook on_line);
  // Restores fd 2 and waits for the last line to be copied.
  void stop();

 private:
  void pump(int read_fd);
  int saved_stderr_ = -1;
  int log_fd_ = -1;
  LineHook on_line_;
  std::thread thread_;
};

// `perch-companion <command> --config FILE [options]` for run and mission
// (service_main.cpp):
// the file's options, the tee to <log_dir>/perch-companion-<command>.log,
// READY=1, the watchdog fed by console lines (at most once a second, with
// the line as STATUS=), STOPPING=1 at the end. Returns the command's exit
// status (2 for a bad --config).
int service_main(const std::string& command, int argc, char** argv);

}  // namespace perch::companion
