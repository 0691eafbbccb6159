// SPDX-License-Identifier: BSD-3-Clause
// The serial line to the flight controller as the services use it: opened
// once (a failure there is the caller's error to report), then reopened
// every second after a read or write error, so a cable glitch or a restarted
// pty costs seconds, not the mission. Messages go to the injected logger.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "perch/companion/serial_port.hpp"

namespace perch::companion {

class SerialLink {
 public:
  using Logger = std::function<void(const std::string&)>;

  // libserial reports some failures (a device that is not a tty) by
  // throwing; they come back as errors here.
  static Expected<SerialLink> open(const std::string& device, int baud, Logger log);
  // Starts closed: the first read() opens it (a device that appears later).
  SerialLink(std::string device, int baud, Logger log)
      : device_(std::move(device)), baud_(baud), log_(std::move(log)) {}

  // Bytes that arrived within timeout_ms (none while the port is closed;
  // reopening is attempted here when due).
  std::vector<uint8_t> read(int timeout_ms, int64_t now_us);
  void write(const std::vector<uint8_t>& bytes);
  bool is_open() const { return port_.has_value(); }
  // Consecutive failed opens since the port was last open (the caller
  // bounds them), and the last error.
  int failed_opens() const { return failed_opens_; }
  const std::string& last_error() const { return last_error_; }

 private:
  SerialLink(std::string device, int baud, SerialPort port, Logger log)
      : device_(std::move(device)), baud_(baud), port_(std::move(port)), log_(std::move(log)) {}

  std::string device_;
  int baud_;
  std::optional<SerialPort> port_;
  Logger log_;
  int64_t next_open_us_ = 0;
  int failed_opens_ = 0;
  std::string last_error_;
};

}  // namespace perch::companion
