// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Opens a serial device for raw reading (termios): 8N1, no flow control, no
// line discipline, reads return as soon as one byte is available.
#include <string>

namespace perch::mav {

struct SerialOpen {
  int fd = -1;        ///< valid when error is empty
  std::string error;  ///< what went wrong, naming the device or baud rate
};

SerialOpen open_serial(const std::string& device, long baud);

}  // namespace perch::mav
