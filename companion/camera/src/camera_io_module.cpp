// SPDX-License-Identifier: BSD-3-Clause
// The frame sources that need OpenCV's image and video I/O: a V4L2 device
// and a video file (videoio), a folder of images (imgcodecs). They are built
// as a loadable module, perch_camera_io.so, which open_source() loads only
// when a spec names one of them. With Debian's OpenCV those two modules bring
// about 230 shared libraries (GStreamer, FFmpeg, GDAL, HDF5, ...) that the HIL
// frame channel, --help and every other command have no use for.
//
// The module's one entry point is perch_camera_io_open_v1 (camera_io.hpp).
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <new>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "camera_io.hpp"
#include "perch/companion/frame_source.hpp"

namespace perch::companion {

namespace {

// Limits of the image folder reader: larger claims are refused before
// decoding (a camera frame is a few megapixels).
constexpr std::uint64_t kMaxImageSidePx = 16384;
constexpr std::uint64_t kMaxImagePixels = std::uint64_t{64} << 20;
constexpr std::size_t kMaxFolderImages = 1000000;

// "" when the PNG/PNM header's size is acceptable (or the format is another),
// else why not.
std::string check_image_header(const std::string& path);

cv::Mat to_gray(const cv::Mat& in) {
  if (in.type() == CV_8UC1) return in;
  cv::Mat out;
  if (in.channels() == 3) {
    cv::cvtColor(in, out, cv::COLOR_BGR2GRAY);
  } else if (in.channels() == 4) {
    cv::cvtColor(in, out, cv::COLOR_BGRA2GRAY);
  } else {
    in.convertTo(out, CV_8U);
  }
  return out;
}

class VideoSource final : public FrameSource {
 public:
  VideoSource(cv::VideoCapture cap, std::string what, bool is_device)
      : cap_(std::move(cap)), what_(std::move(what)), is_device_(is_device) {}
  GrabResult grab(CameraFrame& out) override {
    cv::Mat img;
    if (!cap_.read(img) || img.empty()) {
      if (is_device_) return {GrabStatus::kError, what_ + ": read failed (device unplugged?)"};
      return {GrabStatus::kEnd, {}};
    }
    out.gray = to_gray(img);
    out.index = index_++;
    out.name = std::to_string(out.index);
    out.has_capture_time = false;
    return {};
  }
  std::string describe() const override { return what_; }

 private:
  cv::VideoCapture cap_;
  std::string what_;
  bool is_device_;
  uint64_t index_ = 0;
};

class FolderSource final : public FrameSource {
 public:
  FolderSource(std::vector<std::filesystem::path> files, std::string dir)
      : files_(std::move(files)), dir_(std::move(dir)) {}
  GrabResult grab(CameraFrame& out) override {
    if (next_ >= files_.size()) return {GrabStatus::kEnd, {}};
    const std::size_t index = next_++;  // an unreadable file is not tried again
    const auto& f = files_[index];
    // The header's claimed size first: a few bytes claiming 100000 x 100000
    // pixels must not make imread allocate tens of gigabytes.
    if (const std::string why = check_image_header(f.string()); !why.empty())
      return {GrabStatus::kError, f.string() + ": " + why};
    cv::Mat img;
    try {
      img = cv::imread(f.string(), cv::IMREAD_GRAYSCALE);
    } catch (const cv::Exception& e) {
      return {GrabStatus::kError, f.string() + ": cannot read image: " + e.what()};
    } catch (const std::bad_alloc&) {
      return {GrabStatus::kError, f.string() + ": cannot read image: out of memory"};
    }
    if (img.empty()) return {GrabStatus::kError, f.string() + ": cannot read image"};
    out.gray = img;
    out.index = index;
    out.name = f.filename().string();
    out.has_capture_time = false;
    return {};
  }
  std::string describe() const override {
    return dir_ + " (" + std::to_string(files_.size()) + " images)";
  }

 private:
  std::vector<std::filesystem::path> files_;
  std::string dir_;
  std::size_t next_ = 0;
};

}  // namespace

namespace {
std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

std::string check_image_header(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return std::string("cannot open: ") + std::strerror(errno);
  unsigned char head[64] = {};
  const std::size_t n = std::fread(head, 1, sizeof head, f);
  std::fclose(f);
  std::uint64_t w = 0, h = 0;
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (n >= 24 && std::memcmp(head, kPng, 8) == 0) {
    w = be32(head + 16);  // IHDR: width, height (big endian) after length and type
    h = be32(head + 20);
  } else if (n >= 2 && head[0] == 'P' && head[1] >= '1' && head[1] <= '6') {
    // PNM: "P5 <width> <height> <maxval>", comments from '#' to the end of line.
    std::uint64_t v[2] = {0, 0};
    std::size_t i = 2;
    for (int k = 0; k < 2; ++k) {
      while (i < n && (std::isspace(head[i]) || head[i] == '#')) {
        if (head[i] == '#')
          while (i < n && head[i] != '\n')
            ++i;
        else
          ++i;
      }
      if (i >= n || !std::isdigit(head[i])) return "";  // let the decoder judge it
      while (i < n && std::isdigit(head[i]) && v[k] < (1ULL << 40))
        v[k] = v[k] * 10 + static_cast<std::uint64_t>(head[i++] - '0');
    }
    w = v[0];
    h = v[1];
  } else {
    return "";
  }
  if (w > kMaxImageSidePx || h > kMaxImageSidePx || w * h > kMaxImagePixels) {
    return "the header claims " + std::to_string(w) + " x " + std::to_string(h) +
           " pixels: larger than " + std::to_string(kMaxImageSidePx) + " px a side or " +
           std::to_string(kMaxImagePixels) + " pixels";
  }
  return "";
}

}  // namespace

Expected<std::unique_ptr<FrameSource>> open_io_source(const std::string& spec,
                                                      const SourceOptions& options) {
  namespace fs = std::filesystem;
  const bool is_index = !spec.empty() && std::all_of(spec.begin(), spec.end(), ::isdigit);
  const bool is_device = is_index || spec.rfind("/dev/", 0) == 0;
  if (is_device) {
    if (!is_index && !fs::exists(spec)) {
      return make_error("camera " + spec + ": no such device (is the camera plugged in?)");
    }
    if (is_index && spec.size() > 3)
      return make_error("camera " + spec + ": a V4L2 device index is 0..999 (/dev/videoN)");
    cv::VideoCapture cap;
    const bool opened =
        is_index ? cap.open(std::stoi(spec), cv::CAP_V4L2) : cap.open(spec, cv::CAP_V4L2);
    if (!opened || !cap.isOpened()) {
      return make_error("camera " + spec + ": cannot open V4L2 device (busy, or no permission?)");
    }
    if (options.width_px > 0) cap.set(cv::CAP_PROP_FRAME_WIDTH, options.width_px);
    if (options.height_px > 0) cap.set(cv::CAP_PROP_FRAME_HEIGHT, options.height_px);
    if (options.fps > 0.0) cap.set(cv::CAP_PROP_FPS, options.fps);
    // One driver buffer: the newest exposure, not a queued one.
    cap.set(cv::CAP_PROP_BUFFERSIZE, 1);
    return std::unique_ptr<FrameSource>(
        std::make_unique<VideoSource>(std::move(cap), "camera " + spec, true));
  }
  std::error_code ec;
  if (fs::is_directory(spec, ec)) {
    std::vector<fs::path> files;
    // No throwing calls: an entry that cannot be resolved (a symlink loop,
    // a dangling link, no permission) is skipped, never an abort.
    fs::directory_iterator it(spec, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
      const fs::directory_entry& e = *it;
      std::string ext = e.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
      std::error_code entry_ec;
      if (e.is_regular_file(entry_ec) && !entry_ec &&
          (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".pgm" || ext == ".bmp" ||
           ext == ".tif" || ext == ".tiff")) {
        files.push_back(e.path());
      }
      if (files.size() > kMaxFolderImages)
        return make_error(spec + ": more than " + std::to_string(kMaxFolderImages) + " images");
    }
    if (ec) return make_error(spec + ": cannot list the folder: " + ec.message());
    std::sort(files.begin(), files.end());
    if (files.empty()) return make_error(spec + ": no images (png, jpg, pgm, bmp, tif) in folder");
    return std::unique_ptr<FrameSource>(std::make_unique<FolderSource>(std::move(files), spec));
  }
  if (!fs::exists(spec, ec)) return make_error(spec + ": no such file or folder");
  cv::VideoCapture cap(spec);
  if (!cap.isOpened()) return make_error(spec + ": cannot open as a video file");
  return std::unique_ptr<FrameSource>(
      std::make_unique<VideoSource>(std::move(cap), "video " + spec, false));
}

}  // namespace perch::companion

extern "C" __attribute__((visibility("default"))) bool perch_camera_io_open_v1(
    const std::string& spec, const perch::companion::SourceOptions& options,
    std::unique_ptr<perch::companion::FrameSource>* source, std::string* error) {
  auto r = perch::companion::open_io_source(spec, options);
  if (!r) {
    *error = r.error();
    return false;
  }
  *source = std::move(r).value();
  return true;
}
