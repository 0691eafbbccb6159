// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/serial_port.hpp"

#include <fcntl.h>
#include <libserial/SerialPort.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace perch::companion {
namespace {

bool baud_rate(int baud, LibSerial::BaudRate& out) {
  switch (baud) {
    case 57600:
      out = LibSerial::BaudRate::BAUD_57600;
      return true;
    case 115200:
      out = LibSerial::BaudRate::BAUD_115200;
      return true;
    case 230400:
      out = LibSerial::BaudRate::BAUD_230400;
      return true;
    case 460800:
      out = LibSerial::BaudRate::BAUD_460800;
      return true;
    case 500000:
      out = LibSerial::BaudRate::BAUD_500000;
      return true;
    case 921600:
      out = LibSerial::BaudRate::BAUD_921600;
      return true;
    case 1000000:
      out = LibSerial::BaudRate::BAUD_1000000;
      return true;
    case 1500000:
      out = LibSerial::BaudRate::BAUD_1500000;
      return true;
    default:
      return false;
  }
}

// What is wrong with `device` as a serial port, or "" when it is a
// terminal. Checked before libserial sees the path: libserial opens anything
// and then throws from its termios calls, and from its destructor too (which
// terminates the program) when the open file is not a tty.
std::string not_a_serial_port(const std::string& device) {
  struct stat st {};
  if (::stat(device.c_str(), &st) != 0) {
    // Worded as other tools and tests expect it ("serial PATH: no such device").
    if (errno == ENOENT) return "no such device";
    return std::string("cannot inspect the path: ") + std::strerror(errno);
  }
  if (S_ISDIR(st.st_mode)) return "is a directory, not a serial device";
  if (S_ISREG(st.st_mode))
    return "is a regular file, not a serial device (expected a tty such as /dev/ttyUSB0, "
           "/dev/ttyAMA0 or a /dev/pts/N pseudo-terminal)";
  if (S_ISFIFO(st.st_mode)) return "is a FIFO, not a serial device";
  if (S_ISSOCK(st.st_mode)) return "is a socket, not a serial device";
  if (S_ISBLK(st.st_mode)) return "is a block device, not a serial device";
  if (!S_ISCHR(st.st_mode)) return "is not a device file";
  // A character device: only a terminal has serial line settings. O_NONBLOCK
  // so that a modem line without carrier does not block this probe.
  const int fd = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::string("cannot open: ") + std::strerror(errno);
  const bool tty = ::isatty(fd) == 1;
  ::close(fd);
  if (!tty) return "is a character device but not a terminal (tty): it has no serial line settings";
  return "";
}

}  // namespace

struct SerialPort::Impl {
  LibSerial::SerialPort port;

  // libserial's destructor closes an open port again and throws when that
  // fails, which terminates the program: close here, and when even that
  // throws (the device vanished: USB unplugged, pty closed) leak this one
  // object rather than let it run.
  static void close_quietly(std::unique_ptr<Impl>& impl) {
    if (!impl || !impl->port.IsOpen()) return;
    try {
      impl->port.Close();
    } catch (const std::exception&) {
      static_cast<void>(impl.release());
    }
  }
};

Expected<SerialPort> SerialPort::open(const std::string& device, int baud) {
  LibSerial::BaudRate rate{};
  if (!baud_rate(baud, rate)) {
    return make_error("serial " + device + ": unsupported baud rate " + std::to_string(baud) +
                      " (57600, 115200, 230400, 460800, 500000, 921600, 1000000, 1500000)");
  }
  const std::string problem = not_a_serial_port(device);
  if (!problem.empty()) return make_error("serial " + device + ": " + problem);
  auto impl = std::make_unique<Impl>();
  try {
    impl->port.Open(device);
    impl->port.SetBaudRate(rate);
    impl->port.SetCharacterSize(LibSerial::CharacterSize::CHAR_SIZE_8);
    impl->port.SetParity(LibSerial::Parity::PARITY_NONE);
    impl->port.SetStopBits(LibSerial::StopBits::STOP_BITS_1);
    impl->port.SetFlowControl(LibSerial::FlowControl::FLOW_CONTROL_NONE);
  } catch (const std::exception& e) {
    Impl::close_quietly(impl);
    return make_error("serial " + device + ": " + e.what());
  }
  return SerialPort(device, std::move(impl));
}

SerialPort::SerialPort(std::string device, std::unique_ptr<Impl> impl)
    : device_(std::move(device)), impl_(std::move(impl)) {}
SerialPort::SerialPort(SerialPort&&) noexcept = default;
SerialPort& SerialPort::operator=(SerialPort&&) noexcept = default;
SerialPort::~SerialPort() {
  Impl::close_quietly(impl_);
}

Expected<std::vector<uint8_t>> SerialPort::read_some(int timeout_ms) {
  // Block in poll(2) on the descriptor until a byte or the timeout: the
  // caller's loop sleeps in the kernel instead of spinning (libserial's
  // timed Read() polls the port in a loop of its own).
  std::vector<uint8_t> out;
  int fd = -1;
  try {
    fd = impl_->port.GetFileDescriptor();
  } catch (const std::exception& e) {
    return make_error("serial " + device_ + ": read: " + e.what());
  }
  pollfd p{fd, POLLIN, 0};
  int ready = 0;
  do {
    ready = ::poll(&p, 1, timeout_ms);
  } while (ready < 0 && errno == EINTR);
  if (ready < 0) return make_error("serial " + device_ + ": poll: " + std::strerror(errno));
  if (ready == 0) return out;
  if ((p.revents & (POLLERR | POLLNVAL)) != 0 ||
      ((p.revents & POLLHUP) != 0 && (p.revents & POLLIN) == 0)) {
    return make_error("serial " + device_ + ": read: the line hung up or failed");
  }
  // Drain what is there; each further read only after poll says so, so a
  // blocking descriptor never blocks here.
  uint8_t buf[4096];
  do {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN) break;  // EWOULDBLOCK on Linux
      return make_error("serial " + device_ + ": read: " + std::strerror(errno));
    }
    if (n == 0) break;  // a tty with VMIN 0: nothing more now
    out.insert(out.end(), buf, buf + n);
    if (static_cast<std::size_t>(n) < sizeof buf) break;
    p.revents = 0;
  } while (::poll(&p, 1, 0) > 0 && (p.revents & POLLIN) != 0);
  return out;
}

Status SerialPort::write(const std::vector<uint8_t>& bytes) {
  if (bytes.empty()) return ok_status();
  try {
    impl_->port.Write(LibSerial::DataBuffer(bytes.begin(), bytes.end()));
    impl_->port.DrainWriteBuffer();
  } catch (const std::exception& e) {
    return make_error("serial " + device_ + ": write: " + e.what());
  }
  return ok_status();
}

}  // namespace perch::companion
