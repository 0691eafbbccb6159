// SPDX-License-Identifier: BSD-3-Clause
#include "serial_link.hpp"

#include <exception>

namespace perch::companion {

namespace {

Expected<SerialPort> open_port(const std::string& device, int baud) {
  try {
    return SerialPort::open(device, baud);
  } catch (const std::exception& e) {
    return make_error("serial " + device + ": " + e.what());
  }
}

}  // namespace

Expected<SerialLink> SerialLink::open(const std::string& device, int baud, Logger log) {
  auto port = open_port(device, baud);
  if (!port) return make_error(port.error());
  return SerialLink(device, baud, std::move(port.value()), std::move(log));
}

std::vector<uint8_t> SerialLink::read(int timeout_ms, int64_t now_us) {
  if (!port_ && now_us >= next_open_us_) {
    auto p = open_port(device_, baud_);
    if (p) {
      port_.emplace(std::move(p.value()));
      failed_opens_ = 0;
      log_("serial " + device_ + " open");
    } else {
      ++failed_opens_;
      last_error_ = p.error();
      log_(p.error() + "; retrying in 1 s");
      next_open_us_ = now_us + 1'000'000;
    }
  }
  if (!port_) return {};
  auto in = port_->read_some(timeout_ms);
  if (!in) {
    log_(in.error() + "; reopening");
    port_.reset();
    return {};
  }
  return std::move(in.value());
}

void SerialLink::write(const std::vector<uint8_t>& bytes) {
  if (!port_ || bytes.empty()) return;
  if (auto w = port_->write(bytes); !w) {
    log_(w.error() + "; reopening");
    port_.reset();
  }
}

}  // namespace perch::companion
