// SPDX-License-Identifier: BSD-3-Clause
// The HIL frame channel: frames pushed to the companion over a UNIX stream
// socket. The harness (producer) listens on the path; the companion
// (`--camera unix:/path`) connects and reads frames.
//
// Each frame is a 40-byte little-endian header followed by the pixels:
//   offset size field
//        0    4 magic            0x46484350 ("PCHF" as bytes 50 43 48 46)
//        4    2 version          1
//        6    2 pixel_format     1 = gray8
//        8    4 width            pixels
//       12    4 height           pixels
//       16    4 stride           bytes per row on the wire, >= width
//       20    4 reserved         0
//       24    8 frame_index      producer's count
//       32    8 capture_time_us  exposure time, companion CLOCK_MONOTONIC, us
//       40    height*stride bytes of pixels, row by row
// A header with a wrong magic, version or format, or a size above 8192 in
// either dimension, is an error and the companion drops the connection.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include "perch/companion/expected.hpp"

namespace perch::companion {

inline constexpr uint32_t kFrameMagic = 0x46484350u;
inline constexpr uint16_t kFrameVersion = 1;
inline constexpr uint16_t kPixelGray8 = 1;
inline constexpr std::size_t kFrameHeaderBytes = 40;
inline constexpr uint32_t kFrameMaxSide = 8192;

struct FrameHeader {
  uint32_t width = 0;
  uint32_t height = 0;
  uint32_t stride = 0;
  uint64_t frame_index = 0;
  int64_t capture_time_us = 0;
};

std::array<uint8_t, kFrameHeaderBytes> encode_frame_header(const FrameHeader& h);
Expected<FrameHeader> decode_frame_header(const uint8_t* bytes);

// Producer side, for the HIL harness.
class FrameChannelServer {
 public:
  // Binds and listens on path (an existing socket file is replaced).
  static Expected<FrameChannelServer> listen(const std::string& path);
  FrameChannelServer(FrameChannelServer&& other) noexcept;
  FrameChannelServer& operator=(FrameChannelServer&& other) noexcept;
  ~FrameChannelServer();

  // Waits for the companion to connect (timeout_ms < 0: forever).
  Status accept(int timeout_ms);
  bool connected() const { return client_fd_ >= 0; }
  // Closes the connection: the companion's source reports the end.
  void disconnect();
  // Sends one CV_8UC1 frame; an error means the companion went away.
  Status send(const cv::Mat& gray, uint64_t frame_index, int64_t capture_time_us);

 private:
  FrameChannelServer(int fd, std::string path) : listen_fd_(fd), path_(std::move(path)) {}
  int listen_fd_ = -1;
  int client_fd_ = -1;
  std::string path_;
};

}  // namespace perch::companion
