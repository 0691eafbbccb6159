// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for the image folder reader (companion/camera's I/O
// module on a folder): the input is written as one image file of a
// folder, with the extension chosen by its first byte, and grabbed. Any
// bytes must give a frame or an error: no abort (cv::Exception, bad_alloc),
// no huge allocation from a header's claimed size.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "camera_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string dir = [] {
    const std::string d = (std::filesystem::temp_directory_path() /
                           ("perch_image_fuzz_" + std::to_string(::getpid())))
                              .string();
    std::filesystem::create_directories(d);
    return d;
  }();
  if (size < 1) return 0;
  static const char* kExt[] = {".png", ".pgm", ".jpg", ".bmp", ".tif"};
  const std::string path = dir + "/frame" + kExt[data[0] % 5];
  for (const char* e : kExt)
    std::remove((dir + "/frame" + e).c_str());
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data + 1, 1, size - 1, f);
  std::fclose(f);
  // The folder source is in the camera I/O module, compiled into this target
  // (with the fuzzer's instrumentation) and called at its entry point.
  std::unique_ptr<perch::companion::FrameSource> source;
  std::string error;
  if (!perch_camera_io_open_v1(dir, perch::companion::SourceOptions{}, &source, &error)) return 0;
  perch::companion::CameraFrame frame;
  (void)source->grab(frame);
  return 0;
}
