// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A pseudo-terminal pair for the real-time HIL: the harness (simulated
// flight controller) owns the master, the companion opens the slave path as
// its serial port. The slave is put in raw mode (cfmakeraw: 8N1, no echo, no
// line discipline) at 921600 baud; a pty ignores the rate, but the companion
// sees the same settings a real UART would have. The harness keeps one slave
// descriptor open (never read) so that the master does not report a hang-up
// while the companion starts, restarts or dies.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "perch/companion/expected.hpp"

namespace perch::hil {

class Pty {
 public:
  static companion::Expected<Pty> open(int baud = 921600);
  Pty(Pty&& other) noexcept;
  Pty& operator=(Pty&& other) noexcept;
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;
  ~Pty();

  /// The slave device path (/dev/pts/N), for the companion's --serial.
  const std::string& slave_path() const { return slave_path_; }
  int master_fd() const { return master_; }

  /// Non-blocking read of what the companion wrote (0 when nothing waits).
  size_t read(uint8_t* buf, size_t cap);
  /// Non-blocking write toward the companion; returns the bytes accepted
  /// (fewer when the slave's input queue is full, e.g. nobody reads it).
  size_t write(const uint8_t* data, size_t n);
  /// Writes what the slave takes from the front of `backlog` and erases it;
  /// a backlog past 64 KiB is dropped (nobody reads the slave).
  void write_backlog(std::vector<uint8_t>& backlog);

 private:
  Pty(int master, int slave, std::string path)
      : master_(master), slave_(slave), slave_path_(std::move(path)) {}
  void close_all();
  int master_ = -1;
  int slave_ = -1;
  std::string slave_path_;
};

}  // namespace perch::hil
