// SPDX-License-Identifier: BSD-3-Clause
#include "serial_source.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace perch::mav {
namespace {

bool speed_of(long baud, speed_t& out) {
  struct Entry {
    long baud;
    speed_t speed;
  };
  static const Entry kSpeeds[] = {
      {9600, B9600},       {19200, B19200},     {38400, B38400},     {57600, B57600},
      {115200, B115200},   {230400, B230400},   {460800, B460800},   {500000, B500000},
      {921600, B921600},   {1000000, B1000000}, {1500000, B1500000}, {2000000, B2000000},
      {3000000, B3000000},
  };
  for (const Entry& e : kSpeeds) {
    if (e.baud == baud) {
      out = e.speed;
      return true;
    }
  }
  return false;
}

}  // namespace

SerialOpen open_serial(const std::string& device, long baud) {
  SerialOpen result;
  speed_t speed{};
  if (!speed_of(baud, speed)) {
    result.error = "unsupported baud rate " + std::to_string(baud);
    return result;
  }
  const int fd = ::open(device.c_str(), O_RDONLY | O_NOCTTY);
  if (fd < 0) {
    result.error = "cannot open " + device + ": " + std::strerror(errno);
    return result;
  }
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) {
    result.error = device + " is not a serial device: " + std::strerror(errno);
    ::close(fd);
    return result;
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CRTSCTS | CSTOPB | PARENB);
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  if (::cfsetispeed(&tio, speed) != 0 || ::cfsetospeed(&tio, speed) != 0 ||
      ::tcsetattr(fd, TCSANOW, &tio) != 0) {
    result.error = "cannot configure " + device + ": " + std::strerror(errno);
    ::close(fd);
    return result;
  }
  result.fd = fd;
  return result;
}

}  // namespace perch::mav
