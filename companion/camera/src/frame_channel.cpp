// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/frame_channel.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace perch::companion {
namespace {

template <class T>
void put_le(uint8_t* p, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i)
    p[i] = static_cast<uint8_t>(static_cast<uint64_t>(v) >> (8 * i));
}

template <class T>
T get_le(const uint8_t* p) {
  uint64_t v = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i)
    v |= static_cast<uint64_t>(p[i]) << (8 * i);
  return static_cast<T>(v);
}

// Writes the buffers in as few system calls as the socket allows (one per
// frame normally: small writes each cost a socket buffer entry).
bool write_all(int fd, iovec* iov, int count) {
  while (count > 0) {
    msghdr msg{};
    msg.msg_iov = iov;
    msg.msg_iovlen = static_cast<std::size_t>(count);
    ssize_t r = ::sendmsg(fd, &msg, MSG_NOSIGNAL);
    if (r < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    while (count > 0 && static_cast<std::size_t>(r) >= iov->iov_len) {
      r -= static_cast<ssize_t>(iov->iov_len);
      ++iov;
      --count;
    }
    if (count > 0) {
      iov->iov_base = static_cast<uint8_t*>(iov->iov_base) + r;
      iov->iov_len -= static_cast<std::size_t>(r);
    }
  }
  return true;
}

}  // namespace

std::array<uint8_t, kFrameHeaderBytes> encode_frame_header(const FrameHeader& h) {
  std::array<uint8_t, kFrameHeaderBytes> b{};
  put_le(&b[0], kFrameMagic);
  put_le(&b[4], kFrameVersion);
  put_le(&b[6], kPixelGray8);
  put_le(&b[8], h.width);
  put_le(&b[12], h.height);
  put_le(&b[16], h.stride);
  put_le(&b[20], uint32_t{0});
  put_le(&b[24], h.frame_index);
  put_le(&b[32], h.capture_time_us);
  return b;
}

Expected<FrameHeader> decode_frame_header(const uint8_t* b) {
  if (get_le<uint32_t>(b) != kFrameMagic) return make_error("frame header: bad magic");
  if (get_le<uint16_t>(b + 4) != kFrameVersion) {
    return make_error("frame header: version " + std::to_string(get_le<uint16_t>(b + 4)) +
                      " (expected 1)");
  }
  if (get_le<uint16_t>(b + 6) != kPixelGray8) {
    return make_error("frame header: pixel format " + std::to_string(get_le<uint16_t>(b + 6)) +
                      " (only 1 = gray8)");
  }
  FrameHeader h;
  h.width = get_le<uint32_t>(b + 8);
  h.height = get_le<uint32_t>(b + 12);
  h.stride = get_le<uint32_t>(b + 16);
  h.frame_index = get_le<uint64_t>(b + 24);
  h.capture_time_us = get_le<int64_t>(b + 32);
  if (h.width == 0 || h.height == 0 || h.width > kFrameMaxSide || h.height > kFrameMaxSide ||
      h.stride < h.width || h.stride > kFrameMaxSide) {
    return make_error("frame header: bad size " + std::to_string(h.width) + "x" +
                      std::to_string(h.height) + " stride " + std::to_string(h.stride));
  }
  return h;
}

Expected<FrameChannelServer> FrameChannelServer::listen(const std::string& path) {
  sockaddr_un addr{};
  if (path.size() >= sizeof(addr.sun_path)) return make_error(path + ": socket path too long");
  addr.sun_family = AF_UNIX;
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return make_error(path + ": socket: " + std::strerror(errno));
  ::unlink(path.c_str());
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(fd, 1) != 0) {
    const int err = errno;
    ::close(fd);
    return make_error(path + ": cannot listen: " + std::strerror(err));
  }
  return FrameChannelServer(fd, path);
}

FrameChannelServer::FrameChannelServer(FrameChannelServer&& o) noexcept
    : listen_fd_(o.listen_fd_), client_fd_(o.client_fd_), path_(std::move(o.path_)) {
  o.listen_fd_ = -1;
  o.client_fd_ = -1;
}

FrameChannelServer& FrameChannelServer::operator=(FrameChannelServer&& o) noexcept {
  std::swap(listen_fd_, o.listen_fd_);
  std::swap(client_fd_, o.client_fd_);
  std::swap(path_, o.path_);
  return *this;
}

FrameChannelServer::~FrameChannelServer() {
  if (client_fd_ >= 0) ::close(client_fd_);
  if (listen_fd_ >= 0) {
    ::close(listen_fd_);
    ::unlink(path_.c_str());
  }
}

Status FrameChannelServer::accept(int timeout_ms) {
  pollfd p{listen_fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, timeout_ms);
  if (r == 0)
    return make_error(path_ + ": no companion connected within " + std::to_string(timeout_ms) +
                      " ms");
  if (r < 0) return make_error(path_ + ": poll: " + std::strerror(errno));
  const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
  if (fd < 0) return make_error(path_ + ": accept: " + std::strerror(errno));
  if (client_fd_ >= 0) ::close(client_fd_);
  client_fd_ = fd;
  return ok_status();
}

void FrameChannelServer::disconnect() {
  if (client_fd_ >= 0) ::close(client_fd_);
  client_fd_ = -1;
}

Status FrameChannelServer::send(const cv::Mat& gray, uint64_t frame_index,
                                int64_t capture_time_us) {
  if (client_fd_ < 0) return make_error(path_ + ": no companion connected");
  if (gray.type() != CV_8UC1) return make_error(path_ + ": frames must be CV_8UC1");
  FrameHeader h;
  h.width = static_cast<uint32_t>(gray.cols);
  h.height = static_cast<uint32_t>(gray.rows);
  h.stride = h.width;
  h.frame_index = frame_index;
  h.capture_time_us = capture_time_us;
  auto head = encode_frame_header(h);
  const cv::Mat pixels = gray.isContinuous() ? gray : gray.clone();
  iovec iov[2] = {{head.data(), head.size()},
                  {const_cast<uint8_t*>(pixels.ptr<uint8_t>()), pixels.total()}};
  if (!write_all(client_fd_, iov, 2)) {
    ::close(client_fd_);
    client_fd_ = -1;
    return make_error(path_ + ": companion disconnected");
  }
  return ok_status();
}

}  // namespace perch::companion
