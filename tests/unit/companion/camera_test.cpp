// SPDX-License-Identifier: BSD-3-Clause
// Camera sources and the capture thread with real files and a real socket.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <thread>

#include <opencv2/imgcodecs.hpp>

#include "perch/companion/capture_thread.hpp"
#include "perch/companion/frame_channel.hpp"
#include "perch/companion/frame_source.hpp"

namespace perch::companion {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("perch_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

cv::Mat pattern(int w, int h, int seed) {
  cv::Mat m(h, w, CV_8UC1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x)
      m.at<uint8_t>(y, x) = static_cast<uint8_t>(x * 7 + y * 3 + seed);
  }
  return m;
}

TEST(FrameChannel, HeaderRoundTripAndValidation) {
  FrameHeader h{640, 480, 640, 12345678901ull, -42};
  const auto bytes = encode_frame_header(h);
  EXPECT_EQ(bytes[0], 0x50);  // "PCHF"
  EXPECT_EQ(bytes[1], 0x43);
  EXPECT_EQ(bytes[2], 0x48);
  EXPECT_EQ(bytes[3], 0x46);
  auto back = decode_frame_header(bytes.data());
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->width, 640u);
  EXPECT_EQ(back->frame_index, 12345678901ull);
  EXPECT_EQ(back->capture_time_us, -42);

  auto bad = bytes;
  bad[0] ^= 1;
  EXPECT_NE(decode_frame_header(bad.data()).error().find("bad magic"), std::string::npos);
  bad = bytes;
  bad[6] = 2;
  EXPECT_NE(decode_frame_header(bad.data()).error().find("pixel format 2"), std::string::npos);
  h.stride = 100;  // < width
  EXPECT_FALSE(decode_frame_header(encode_frame_header(h).data()).ok());
}

TEST(FrameChannel, FramesArriveWithTheirCaptureTimeAndOnlyTheNewestIsKept) {
  const std::string path = temp_path("frames.sock");
  auto server = FrameChannelServer::listen(path);
  ASSERT_TRUE(server.ok()) << server.error();
  std::thread producer([&] {
    ASSERT_TRUE(server->accept(5000).ok());
    for (int i = 0; i < 10; ++i)
      ASSERT_TRUE(server->send(pattern(64, 48, i), i, 1000 + i).ok());
  });
  auto source = open_source("unix:" + path);
  ASSERT_TRUE(source.ok()) << source.error();
  CameraFrame first;
  ASSERT_EQ((*source)->grab(first).status, GrabStatus::kOk);
  EXPECT_EQ(first.index, 0u);
  EXPECT_TRUE(first.has_capture_time);
  EXPECT_EQ(first.capture_time_us, 1000);
  EXPECT_EQ(cv::norm(first.gray, pattern(64, 48, 0), cv::NORM_INF), 0.0);
  producer.join();  // nine more frames are in the socket now
  server->disconnect();

  CaptureThread capture(
      std::move(source.value()), [] { return int64_t{999999}; }, 0);
  capture.start();
  for (int i = 0; i < 2000 && !capture.stats().ended; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  auto newest = capture.take_newest(1000);
  ASSERT_TRUE(newest.has_value());
  EXPECT_EQ(newest->index, 9u);
  EXPECT_EQ(newest->capture_time_us, 1009);  // the channel's time, not the grab clock
  const CaptureStats stats = capture.stats();
  EXPECT_EQ(stats.grabbed, 9);
  EXPECT_EQ(stats.overwritten, 8);
  EXPECT_TRUE(stats.ended);
  EXPECT_FALSE(capture.take_newest(10).has_value());
}

TEST(Sources, ImageFolderIsReadInNameOrderAndStampedOnGrab) {
  const std::string dir = temp_path("images");
  std::filesystem::create_directories(dir);
  cv::imwrite(dir + "/b.png", pattern(32, 24, 2));
  cv::imwrite(dir + "/a.png", pattern(32, 24, 1));
  auto source = open_source(dir);
  ASSERT_TRUE(source.ok()) << source.error();
  int64_t fake_now = 5000;
  CaptureThread capture(
      std::move(source.value()), [&] { return fake_now; }, 1200);
  capture.start();
  std::vector<std::string> names;
  for (int i = 0; i < 100 && !capture.stats().ended; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  auto last = capture.take_newest(100);
  ASSERT_TRUE(last.has_value());
  EXPECT_EQ(last->name, "b.png");
  EXPECT_EQ(last->capture_time_us, 5000 - 1200);  // grab time minus the offset
  std::filesystem::remove_all(dir);

  auto direct = open_source(std::filesystem::temp_directory_path().string() + "/perch_none_dir/");
  EXPECT_FALSE(direct.ok());
}

// A device is what may appear later (exit 3 and a restart in run and
// mission); a file or folder that cannot be read is a bad option (exit 2).
TEST(Sources, NamesACameraDeviceOnlyForDevicePathsAndIndices) {
  EXPECT_TRUE(names_camera_device("/dev/video0"));
  EXPECT_TRUE(names_camera_device("/dev/v4l/by-id/usb-046d_C270-video-index0"));
  EXPECT_TRUE(names_camera_device("0"));
  EXPECT_TRUE(names_camera_device("12"));
  EXPECT_FALSE(names_camera_device(""));
  EXPECT_FALSE(names_camera_device("frames/"));
  EXPECT_FALSE(names_camera_device("flight.mp4"));
  EXPECT_FALSE(names_camera_device("unix:/run/perch/frames.sock"));
  EXPECT_FALSE(names_camera_device("1a"));
}

TEST(Sources, MissingThingsGiveClearErrors) {
  auto dev = open_source("/dev/video97");
  ASSERT_FALSE(dev.ok());
  EXPECT_NE(dev.error().find("/dev/video97: no such device"), std::string::npos) << dev.error();
  auto file = open_source("/nonexistent/flight.mp4");
  ASSERT_FALSE(file.ok());
  EXPECT_NE(file.error().find("no such file"), std::string::npos);
  SourceOptions quick;
  quick.connect_timeout_ms = 50;
  auto sock = open_source("unix:" + temp_path("nobody.sock"), quick);
  ASSERT_FALSE(sock.ok());
  EXPECT_NE(sock.error().find("cannot connect to the frame channel"), std::string::npos);
  const std::string empty = temp_path("empty");
  std::filesystem::create_directories(empty);
  auto none = open_source(empty);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().find("no images"), std::string::npos);
  std::filesystem::remove_all(empty);
}

// Issue 16: a symlink loop in the image folder aborted (a throwing
// is_regular_file), and a PNG or PGM header claiming a huge size made
// imread allocate it. Both are now errors or skipped entries.
TEST(Sources, SymlinkLoopInTheFolderIsSkipped) {
  const std::string dir = temp_path("loop");
  std::filesystem::create_directories(dir);
  cv::imwrite(dir + "/a.png", pattern(32, 24, 1));
  std::filesystem::create_symlink(dir + "/loop1.png", dir + "/loop2.png");
  std::filesystem::create_symlink(dir + "/loop2.png", dir + "/loop1.png");
  auto source = open_source(dir);
  ASSERT_TRUE(source.ok()) << source.error();
  EXPECT_NE(source.value()->describe().find("(1 images)"), std::string::npos)
      << source.value()->describe();
  std::filesystem::remove_all(dir);
}

TEST(Sources, HugeImageHeadersAreRefusedBeforeDecoding) {
  const std::string dir = temp_path("huge");
  std::filesystem::create_directories(dir);
  {
    std::FILE* f = std::fopen((dir + "/a.pgm").c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fputs("P5\n# a comment\n200000 150000\n255\n", f);  // and no pixels
    std::fclose(f);
  }
  {
    const unsigned char png[] = {0x89, 'P',  'N', 'G', '\r', '\n', 0x1a, '\n', 0,    0,    0,
                                 13,   'I',  'H', 'D', 'R',  0x7f, 0xff, 0xff, 0xff, 0x7f, 0xff,
                                 0xff, 0xff, 8,   0,   0,    0,    0,    0,    0,    0};
    std::FILE* f = std::fopen((dir + "/b.png").c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fwrite(png, 1, sizeof png, f);
    std::fclose(f);
  }
  auto source = open_source(dir);
  ASSERT_TRUE(source.ok()) << source.error();
  CameraFrame frame;
  const GrabResult a = source.value()->grab(frame);
  EXPECT_EQ(a.status, GrabStatus::kError);
  EXPECT_NE(a.message.find("a.pgm: the header claims 200000 x 150000 pixels"), std::string::npos)
      << a.message;
  const GrabResult b = source.value()->grab(frame);
  EXPECT_EQ(b.status, GrabStatus::kError);
  EXPECT_NE(b.message.find("b.png: the header claims 2147483647 x 2147483647 pixels"),
            std::string::npos)
      << b.message;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace perch::companion
