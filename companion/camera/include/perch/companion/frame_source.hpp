// SPDX-License-Identifier: BSD-3-Clause
// Camera sources behind one interface.
//
//   spec                      source
//   unix:/path/to/socket      frames pushed by the HIL harness (frame_channel.hpp)
//   /dev/videoN or N          V4L2 device through cv::VideoCapture
//   a directory               its images (png, jpg, jpeg, pgm, bmp, tif), sorted by name
//   any other file            a video file through cv::VideoCapture
//
// Every frame is converted to 8-bit gray. Sources that know when a frame was
// exposed (the HIL channel) set capture_time_us themselves; for the others
// the capture thread stamps the frame on grab.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "perch/companion/expected.hpp"

namespace perch::companion {

struct CameraFrame {
  cv::Mat gray;  // CV_8UC1
  uint64_t index = 0;
  std::string name;  // file name, or the index as text
  bool has_capture_time = false;
  int64_t capture_time_us = 0;  // companion monotonic clock
};

enum class GrabStatus { kOk, kEnd, kError };

struct GrabResult {
  GrabStatus status = GrabStatus::kOk;
  std::string message;  // for kError
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Blocks until the next frame (or the end of a file/folder, or an error).
  virtual GrabResult grab(CameraFrame& out) = 0;
  virtual std::string describe() const = 0;
  // Makes a blocked grab() return (called from another thread on shutdown).
  virtual void interrupt() {}
};

struct SourceOptions {
  int width_px = 0;  // requested capture size for devices; 0: driver default
  int height_px = 0;
  double fps = 0.0;
  int connect_timeout_ms = 5000;  // unix: channel
};

Expected<std::unique_ptr<FrameSource>> open_source(const std::string& spec,
                                                   const SourceOptions& options = {});

// True when `spec` names a camera device (/dev/... or a V4L2 index), whose
// failure to open can be cured by waiting (a USB camera that enumerates
// after the service starts), unlike a misspelt file or folder.
bool names_camera_device(const std::string& spec);

// CLOCK_MONOTONIC in microseconds: the companion's time base.
int64_t monotonic_us();

}  // namespace perch::companion
