// SPDX-License-Identifier: BSD-3-Clause
// perch-companion run end to end: a real pty as the serial line, the HIL
// frame channel as the camera, a scripted flight controller sending
// HEARTBEAT and answering TIMESYNC. Checks heartbeat, synced LANDING_TARGET
// and clean SIGTERM exit.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "pad_views.hpp"
#include "perch/companion/frame_channel.hpp"
#include "perch/companion/frame_source.hpp"
#include "perch/mavlink/messages.hpp"

#include <opencv2/imgcodecs.hpp>

namespace perch::companion {
namespace {

TEST(Programs, PerchCompanionRunSendsSyncedLandingTargets) {
  const char* dir = std::getenv("PERCH_BIN_DIR");
  const std::string bin = std::string(dir ? dir : "build/bin") + "/perch-companion";
  const int master = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(master, 0);
  ASSERT_EQ(grantpt(master), 0);
  ASSERT_EQ(unlockpt(master), 0);
  const std::string slave = ptsname(master);
  const std::string sock =
      std::string(::testing::TempDir()) + "/perch_run_" + std::to_string(::getpid()) + ".sock";
  auto server = FrameChannelServer::listen(sock);
  ASSERT_TRUE(server.ok()) << server.error();

  const pid_t child = fork();
  if (child == 0) {
    const std::string cam = "unix:" + sock;
    execl(bin.c_str(), bin.c_str(), "run", "--serial", slave.c_str(), "--camera", cam.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  ASSERT_TRUE(server->accept(5000).ok());

  const auto calib = *load_calibration(default_calibration_path());
  const auto pad = *load_pad(default_pad_path());
  const render::Renderer renderer(calib);
  std::mt19937_64 rng(4);
  const auto view = testing::make_view(pad, calib, default_mount(), 2.0, 0.1, rng);
  const cv::Mat frame =
      renderer.render(testing::pad_scene(pad), view.world_from_camera, render::Imaging{}, 1);

  constexpr int64_t kFcOffsetUs = 3000000000;  // FC clock = companion + 3000 s
  mav::Parser parser;
  mav::Encoder fc(1, 1);
  int heartbeats = 0, synced_targets = 0;
  std::optional<mav::LandingTarget> last;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(8);
  uint64_t index = 0;
  auto next_heartbeat = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < deadline && synced_targets < 3) {
    // The FC's HEARTBEAT: the companion learns who its flight controller is
    // (and addresses TIMESYNC to it) from the first one.
    if (std::chrono::steady_clock::now() >= next_heartbeat) {
      next_heartbeat += std::chrono::seconds(1);
      mav::Heartbeat hb;
      hb.type = 2;
      hb.autopilot = 3;
      uint8_t out[mav::kMaxFrameLength];
      const std::size_t len = fc.encode(hb, out, sizeof out);
      ASSERT_EQ(::write(master, out, len), static_cast<ssize_t>(len));
    }
    // A frame every 50 ms, stamped now in the companion's clock.
    ASSERT_TRUE(server->send(frame, index++, monotonic_us()).ok());
    pollfd p{master, POLLIN, 0};
    ::poll(&p, 1, 50);
    uint8_t buf[1024];
    const ssize_t n = ::read(master, buf, sizeof buf);
    if (n <= 0) continue;
    parser.feed(buf, static_cast<std::size_t>(n), [&](const mav::Frame& f) {
      if (f.msgid == mav::Heartbeat::kId && f.component_id == 191) ++heartbeats;
      if (f.msgid == mav::Timesync::kId) {
        auto req = mav::Timesync::unpack(f.payload);
        if (req.tc1 != 0) return;
        mav::Timesync reply;
        reply.ts1 = req.ts1;
        reply.tc1 = (monotonic_us() + kFcOffsetUs) * 1000;
        uint8_t out[mav::kMaxFrameLength];
        const std::size_t len = fc.encode(reply, out, sizeof out);
        ASSERT_EQ(::write(master, out, len), static_cast<ssize_t>(len));
      }
      if (f.msgid == mav::LandingTarget::kId) {
        last = mav::LandingTarget::unpack(f.payload);
        const int64_t fc_now = monotonic_us() + kFcOffsetUs;
        const int64_t age = fc_now - static_cast<int64_t>(last->time_usec);
        if (last->time_usec != 0 && age >= 0 && age < 1000000) ++synced_targets;
      }
    });
  }
  kill(child, SIGTERM);
  int status = 0;
  waitpid(child, &status, 0);
  ::close(master);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_GE(heartbeats, 1);
  ASSERT_GE(synced_targets, 3);
  const Eigen::Vector3d truth =
      default_mount().rotation_body_from_camera * view.landing_point_camera_m;
  EXPECT_NEAR(last->x, truth.x(), 0.02);
  EXPECT_NEAR(last->y, truth.y(), 0.02);
  EXPECT_NEAR(last->z, truth.z(), 0.02);
}

// Runs perch-companion with `args`; exit status and stderr.
struct Exit {
  int code = -1;
  std::string err;
};
Exit run_program(const std::vector<std::string>& args) {
  const char* dir = std::getenv("PERCH_BIN_DIR");
  std::string cmd = std::string(dir ? dir : "build/bin") + "/perch-companion";
  for (const std::string& a : args)
    cmd += " '" + a + "'";
  cmd += " 2>&1 >/dev/null";
  Exit e;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return e;
  char buf[1024];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;)
    e.err.append(buf, n);
  const int st = ::pclose(p);
  e.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return e;
}

TEST(Programs, PerchCompanionRunExitCodesSayWhatHappened) {
  const std::string dir =
      std::string(::testing::TempDir()) + "/perch_run_exit_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string missing = dir + "/no-such-tty";
  // Bad options: 2, with the option named; nothing retried.
  Exit e = run_program({"run", "--serial", missing, "--camera", dir, "--baud", "99999999999"});
  EXPECT_EQ(e.code, 2) << e.err;
  EXPECT_NE(e.err.find("--baud"), std::string::npos) << e.err;
  EXPECT_EQ(e.err.find("-2147483648"), std::string::npos) << e.err;
  e = run_program({"run", "--serial", missing, "--camera", dir, "--baud", "12345"});
  EXPECT_EQ(e.code, 2) << e.err;
  EXPECT_NE(e.err.find("unsupported"), std::string::npos) << e.err;
  e = run_program({"run", "--serial", "", "--camera", dir});
  EXPECT_EQ(e.code, 2) << e.err;
  EXPECT_NE(e.err.find("--serial: empty"), std::string::npos) << e.err;
  // The camera fails (a folder of one frame: its stream ends): 3.
  cv::imwrite(dir + "/f0.png", cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));
  const int master = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(master, 0);
  ASSERT_EQ(grantpt(master), 0);
  ASSERT_EQ(unlockpt(master), 0);
  e = run_program({"run", "--serial", ptsname(master), "--camera", dir});
  EXPECT_EQ(e.code, 3) << e.err;
  EXPECT_NE(e.err.find("camera failed"), std::string::npos) << e.err;
  ::close(master);
  // The link is lost (no such device; 2 attempts, a second apart) while the
  // camera (a frame channel that stays silent) is fine: 4.
  const std::string sock = dir + "/camera.sock";
  auto server = FrameChannelServer::listen(sock);  // the kernel queues the connection
  ASSERT_TRUE(server.ok()) << server.error();
  const auto t0 = std::chrono::steady_clock::now();
  e = run_program(
      {"run", "--serial", missing, "--camera", "unix:" + sock, "--serial-retries", "2"});
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(e.code, 4) << e.err;
  EXPECT_NE(e.err.find("link lost"), std::string::npos) << e.err;
  EXPECT_NE(e.err.find("no such device"), std::string::npos) << e.err;
  EXPECT_LT(s, 6.0);
}

// An unusable signing key is exit 5 for run and mission, the file and line
// named, the key never printed; the camera is never opened.
TEST(Programs, ABadSigningKeyIsExitFiveNamingFileAndLine) {
  const std::string dir =
      std::string(::testing::TempDir()) + "/perch_run_key_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string bad = dir + "/short.key";
  std::ofstream(bad) << "# perch key\n0123456789abcdef\n";
  ::chmod(bad.c_str(), 0600);
  Exit e = run_program({"run", "--serial", "/dev/null", "--camera", dir, "--signing-key", bad});
  EXPECT_EQ(e.code, 5) << e.err;
  EXPECT_NE(e.err.find("signing key file " + bad + ": line 2: expected 64 hexadecimal digits"),
            std::string::npos)
      << e.err;
  e = run_program(
      {"run", "--serial", "/dev/null", "--camera", dir, "--signing-key", dir + "/missing.key"});
  EXPECT_EQ(e.code, 5) << e.err;
  EXPECT_NE(e.err.find("missing.key: cannot open"), std::string::npos) << e.err;
  const std::string good = dir + "/good.key";
  const std::string hex(64, '7');
  std::ofstream(good) << hex << "\n";
  ::chmod(good.c_str(), 0600);
  e = run_program({"run", "--serial", "/dev/null", "--camera", dir, "--signing-key", good,
                   "--accept-unsigned", "HEARTBEAT,HEARBEAT"});
  EXPECT_EQ(e.code, 5) << e.err;
  EXPECT_NE(e.err.find("--accept-unsigned: 'HEARBEAT' is not a message name or id"),
            std::string::npos)
      << e.err;
  EXPECT_EQ(e.err.find(hex), std::string::npos) << e.err;
  e = run_program(
      {"run", "--serial", "/dev/null", "--camera", dir, "--accept-unsigned", "HEARTBEAT"});
  EXPECT_EQ(e.code, 5) << e.err;  // a signing set-up that cannot be what was meant
  EXPECT_NE(e.err.find("--accept-unsigned needs --signing-key"), std::string::npos) << e.err;
}

}  // namespace
}  // namespace perch::companion
