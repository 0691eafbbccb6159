// SPDX-License-Identifier: BSD-3-Clause
#include <dlfcn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <mutex>
#include <new>
#include <thread>
#include <vector>

#include "camera_io.hpp"
#include "perch/companion/frame_channel.hpp"
#include "perch/companion/frame_source.hpp"

namespace perch::companion {

const char kCameraIoInstallDir[] = PERCH_CAMERA_IO_INSTALL_DIR;

int64_t monotonic_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}

namespace {

bool read_all(int fd, uint8_t* data, std::size_t n) {
  std::size_t got = 0;
  while (got < n) {
    const ssize_t r = ::recv(fd, data + got, n - got, 0);
    if (r == 0) return false;
    if (r < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    got += static_cast<std::size_t>(r);
  }
  return true;
}

class ChannelSource final : public FrameSource {
 public:
  ChannelSource(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  ~ChannelSource() override { ::close(fd_); }
  GrabResult grab(CameraFrame& out) override {
    uint8_t head[kFrameHeaderBytes];
    if (!read_all(fd_, head, sizeof head)) return {GrabStatus::kEnd, {}};
    auto h = decode_frame_header(head);
    if (!h) return {GrabStatus::kError, path_ + ": " + h.error()};
    cv::Mat wire(static_cast<int>(h->height), static_cast<int>(h->stride), CV_8UC1);
    if (!read_all(fd_, wire.data, wire.total())) {
      return {GrabStatus::kError, path_ + ": connection closed inside a frame"};
    }
    out.gray = wire.colRange(0, static_cast<int>(h->width));
    out.index = h->frame_index;
    out.name = std::to_string(h->frame_index);
    out.has_capture_time = true;
    out.capture_time_us = h->capture_time_us;
    return {};
  }
  std::string describe() const override { return "unix:" + path_; }
  void interrupt() override { ::shutdown(fd_, SHUT_RDWR); }

 private:
  int fd_;
  std::string path_;
};

Expected<std::unique_ptr<FrameSource>> open_channel(const std::string& path, int timeout_ms) {
  sockaddr_un addr{};
  if (path.size() >= sizeof(addr.sun_path)) return make_error("unix:" + path + ": path too long");
  addr.sun_family = AF_UNIX;
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return make_error("unix:" + path + ": socket: " + std::strerror(errno));
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0) {
      return std::unique_ptr<FrameSource>(std::make_unique<ChannelSource>(fd, path));
    }
    const int err = errno;
    ::close(fd);
    if (std::chrono::steady_clock::now() >= deadline) {
      return make_error("unix:" + path + ": cannot connect to the frame channel (" +
                        std::strerror(err) + ") within " + std::to_string(timeout_ms) + " ms");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// The camera I/O module, loaded once and never unloaded (the sources it
// makes have their code there). Looked for, in order: $PERCH_CAMERA_IO (a
// file), next to the running program (the build tree's bin/), the installed
// library folder, the build tree's module folder.
CameraIoOpen camera_io(std::string* error) {
  static std::mutex mutex;
  static CameraIoOpen entry = nullptr;
  const std::lock_guard<std::mutex> lock(mutex);
  if (entry != nullptr) return entry;
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("PERCH_CAMERA_IO"); env != nullptr && *env != '\0') {
    candidates.emplace_back(env);
  } else {
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) candidates.push_back((exe.parent_path() / kCameraIoModule).string());
    candidates.push_back(std::string(kCameraIoInstallDir) + "/" + kCameraIoModule);
    candidates.push_back(std::string(PERCH_CAMERA_IO_BUILD_DIR) + "/" + kCameraIoModule);
  }
  std::string tried;
  for (const std::string& path : candidates) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      tried += "\n  " + path + ": no such file";
      continue;
    }
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = ::dlerror();
      tried += "\n  " + path + ": " + (why != nullptr ? why : "cannot load");
      continue;
    }
    void* symbol = ::dlsym(handle, kCameraIoEntry);
    if (symbol == nullptr) {
      tried += "\n  " + path + ": no " + kCameraIoEntry + " (a module of another perch version?)";
      ::dlclose(handle);
      continue;
    }
    entry = reinterpret_cast<CameraIoOpen>(symbol);
    return entry;
  }
  *error = std::string("the camera I/O module (") + kCameraIoModule +
           ", OpenCV imgcodecs + videoio) cannot be loaded; tried:" + tried;
  return nullptr;
}

}  // namespace

bool names_camera_device(const std::string& spec) {
  if (spec.rfind("/dev/", 0) == 0) return true;
  return !spec.empty() &&
         std::all_of(spec.begin(), spec.end(), [](unsigned char c) { return std::isdigit(c); });
}

Expected<std::unique_ptr<FrameSource>> open_source(const std::string& spec,
                                                   const SourceOptions& options) {
  if (spec.rfind("unix:", 0) == 0) return open_channel(spec.substr(5), options.connect_timeout_ms);
  if (spec.empty()) return make_error("camera: empty source (a device, folder, file or unix:PATH)");
  std::string error;
  const CameraIoOpen open_io = camera_io(&error);
  if (open_io == nullptr) return make_error(spec + ": " + error);
  std::unique_ptr<FrameSource> source;
  if (!open_io(spec, options, &source, &error)) return make_error(error);
  return source;
}

}  // namespace perch::companion
