// SPDX-License-Identifier: BSD-3-Clause
// Serial port adapter (libserial): 8N1, raw, no flow control. The only
// place in the link that does I/O; errors are values so the service can
// reopen the port instead of crashing.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "perch/companion/expected.hpp"

namespace perch::companion {

class SerialPort {
 public:
  /// Opens a terminal device (a UART, USB serial adapter or pty slave).
  /// Anything else is an error value naming the path and what is there
  /// instead (nothing, a directory, a regular file, a FIFO, a socket, a block
  /// device, a character device that is not a tty); so is an unsupported
  /// baud rate or a failed open (the system's reason). No exception escapes.
  static Expected<SerialPort> open(const std::string& device, int baud);
  SerialPort(SerialPort&&) noexcept;
  SerialPort& operator=(SerialPort&&) noexcept;
  ~SerialPort();

  // Waits up to timeout_ms for bytes; returns what arrived (maybe none).
  Expected<std::vector<uint8_t>> read_some(int timeout_ms);
  Status write(const std::vector<uint8_t>& bytes);
  const std::string& device() const { return device_; }

 private:
  struct Impl;
  SerialPort(std::string device, std::unique_ptr<Impl> impl);
  std::string device_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace perch::companion
