// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/pty.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace perch::hil {
namespace {

std::string sys_error(const char* what) {
  return std::string("pty: ") + what + ": " + std::strerror(errno);
}

speed_t baud_constant(int baud) {
  switch (baud) {
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 921600:
      return B921600;
    default:
      return B0;
  }
}

}  // namespace

companion::Expected<Pty> Pty::open(int baud) {
  const speed_t speed = baud_constant(baud);
  if (speed == B0)
    return companion::make_error("pty: unsupported baud " + std::to_string(baud) +
                                 " (115200, 230400, 460800, 921600)");
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (master < 0) return companion::make_error(sys_error("posix_openpt"));
  if (::grantpt(master) != 0 || ::unlockpt(master) != 0) {
    auto e = sys_error("grantpt/unlockpt");
    ::close(master);
    return companion::make_error(e);
  }
  const char* name = ::ptsname(master);
  if (name == nullptr) {
    auto e = sys_error("ptsname");
    ::close(master);
    return companion::make_error(e);
  }
  std::string path = name;
  const int slave = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  termios tio{};
  if (slave < 0 || ::tcgetattr(slave, &tio) != 0) {
    auto e = sys_error(("open " + path).c_str());
    if (slave >= 0) ::close(slave);
    ::close(master);
    return companion::make_error(e);
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  ::cfsetispeed(&tio, speed);
  ::cfsetospeed(&tio, speed);
  if (::tcsetattr(slave, TCSANOW, &tio) != 0) {
    auto e = sys_error(("tcsetattr " + path).c_str());
    ::close(slave);
    ::close(master);
    return companion::make_error(e);
  }
  return Pty(master, slave, std::move(path));
}

Pty::Pty(Pty&& o) noexcept
    : master_(o.master_), slave_(o.slave_), slave_path_(std::move(o.slave_path_)) {
  o.master_ = o.slave_ = -1;
}

Pty& Pty::operator=(Pty&& o) noexcept {
  if (this != &o) {
    close_all();
    master_ = o.master_;
    slave_ = o.slave_;
    slave_path_ = std::move(o.slave_path_);
    o.master_ = o.slave_ = -1;
  }
  return *this;
}

Pty::~Pty() {
  close_all();
}

void Pty::close_all() {
  if (master_ >= 0) ::close(master_);
  if (slave_ >= 0) ::close(slave_);
  master_ = slave_ = -1;
}

size_t Pty::read(uint8_t* buf, size_t cap) {
  const ssize_t n = ::read(master_, buf, cap);
  return n > 0 ? static_cast<size_t>(n) : 0;  // EAGAIN: nothing waits
}

size_t Pty::write(const uint8_t* data, size_t n) {
  const ssize_t w = ::write(master_, data, n);
  return w > 0 ? static_cast<size_t>(w) : 0;  // EAGAIN: slave queue full
}

void Pty::write_backlog(std::vector<uint8_t>& backlog) {
  if (backlog.empty()) return;
  const size_t w = write(backlog.data(), backlog.size());
  backlog.erase(backlog.begin(), backlog.begin() + static_cast<std::ptrdiff_t>(w));
  if (backlog.size() > 65536) backlog.clear();
}

}  // namespace perch::hil
