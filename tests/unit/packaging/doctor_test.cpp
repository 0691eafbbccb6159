// SPDX-License-Identifier: BSD-3-Clause
// perch-companion doctor against real set-ups: the HIL's pty flight
// controller and frame channel (perch-hil-land, with doctor started in the
// companion's place) for a good one, and broken ones: no camera, a camera
// whose frames are not the calibration's size, no serial device, a serial
// line with no flight controller behind it (a real pty nobody answers on).
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "perch/hil/child_process.hpp"
#include "perch/hil/pty.hpp"

namespace perch::hil {
namespace {

std::string source_dir() {
  const char* s = std::getenv("PERCH_SOURCE_DIR");
  return s ? s : ".";
}
std::string bin_dir() {
  const char* s = std::getenv("PERCH_BIN_DIR");
  return s ? s : "build/bin";
}
std::string data(const std::string& f) {
  return source_dir() + "/companion/config/data/" + f;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class Doctor : public ::testing::Test {
 protected:
  void SetUp() override {
    char t[] = "/tmp/perch-doctor-test-XXXXXX";
    dir_ = ::mkdtemp(t);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Runs doctor with the common options plus `extra`; returns its output.
  std::string run(const std::vector<std::string>& extra) {
    std::vector<std::string> argv = {bin_dir() + "/perch-companion",
                                     "doctor",
                                     "--calib",
                                     data("c270_640x480.yaml"),
                                     "--pad",
                                     data("pad_default.yaml"),
                                     "--log-dir",
                                     dir_,
                                     "--listen-s",
                                     "2",
                                     "--camera-s",
                                     "1"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    const std::string log = dir_ + "/doctor.log";
    auto child = ChildProcess::spawn(argv, log);
    EXPECT_TRUE(child) << child.error();
    if (!child) return "";
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (child->running() && std::chrono::steady_clock::now() < end)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    child->stop(1.0);
    status_ = child->exit_status();
    return read_all(log);
  }

  // A folder of n gray PGM frames of w x h (a camera source, as the
  // companion reads image folders).
  std::string frames(int w, int h, int n) {
    const std::string folder = dir_ + "/frames";
    std::filesystem::create_directory(folder);
    for (int i = 0; i < n; ++i) {
      std::ofstream f(folder + "/f" + std::to_string(i) + ".pgm", std::ios::binary);
      f << "P5\n" << w << " " << h << "\n255\n";
      f << std::string(static_cast<size_t>(w * h), static_cast<char>(40 + i));
    }
    return folder;
  }

  std::string dir_;
  int status_ = -1000;
};

bool has(const std::string& out, const std::string& line_start) {
  return out.find("\n" + line_start) != std::string::npos || out.rfind(line_start, 0) == 0;
}

TEST_F(Doctor, NoCameraAndNoSerialDeviceFailAndSkipWhatDependsOnThem) {
  const std::string out = run({"--camera", "/dev/video-perch-none", "--serial", "/dev/perch-none"});
  EXPECT_EQ(status_, 1) << out;
  EXPECT_TRUE(has(out, "FAIL  camera             camera /dev/video-perch-none: no such device"))
      << out;
  EXPECT_TRUE(has(out, "SKIP  camera size")) << out;
  EXPECT_TRUE(has(out, "SKIP  camera rate")) << out;
  // The calibration is still checked against the configured size.
  EXPECT_TRUE(has(out, "PASS  calibration size   640x480 (configured; no camera frames)")) << out;
  EXPECT_TRUE(has(out, "FAIL  serial             serial /dev/perch-none")) << out;
  EXPECT_TRUE(has(out, "SKIP  fc heartbeat       needs the serial link")) << out;
  EXPECT_TRUE(has(out, "SKIP  timesync")) << out;
  EXPECT_TRUE(has(out, "PASS  pad ")) << out;
  EXPECT_TRUE(has(out, "PASS  log folder")) << out;
  EXPECT_NE(out.find("doctor: NOT READY, 2 of"), std::string::npos) << out;
}

TEST_F(Doctor, FramesOfAnotherSizeThanTheCalibrationFail) {
  const std::string out = run({"--camera", frames(800, 600, 5), "--serial", "/dev/perch-none"});
  EXPECT_EQ(status_, 1) << out;
  EXPECT_TRUE(has(out, "PASS  camera ")) << out;
  EXPECT_TRUE(has(out, "FAIL  camera size        800x600, configured 640x480")) << out;
  EXPECT_TRUE(has(out, "FAIL  calibration size")) << out;
  EXPECT_NE(out.find("(the camera's frames)"), std::string::npos) << out;
  // The same calibration, allowed to scale to a frame of the same aspect.
  const std::string scaled = run({"--camera", frames(800, 600, 5), "--serial", "/dev/perch-none",
                                  "--scale-calib", "--width", "800", "--height", "600"});
  EXPECT_TRUE(has(scaled, "PASS  camera size        800x600")) << scaled;
  EXPECT_TRUE(has(scaled, "PASS  calibration size   800x600")) << scaled;
}

TEST_F(Doctor, ASerialLineWithNoFlightControllerHasNoHeartbeat) {
  auto pty = Pty::open(921600);
  ASSERT_TRUE(pty) << pty.error();
  const std::string out = run({"--camera", "/dev/video-perch-none", "--serial", pty->slave_path()});
  EXPECT_EQ(status_, 1) << out;
  EXPECT_TRUE(has(out, "PASS  serial             " + pty->slave_path() + " open at 921600 baud"))
      << out;
  EXPECT_TRUE(has(out, "FAIL  fc heartbeat       no HEARTBEAT from a flight controller")) << out;
  EXPECT_TRUE(has(out, "SKIP  timesync")) << out;
  EXPECT_TRUE(has(out, "SKIP  attitude rate")) << out;
  // doctor spoke as a companion meanwhile: its HEARTBEATs (MAVLink 2) reached the line.
  uint8_t buf[4096];
  const size_t n = pty->read(buf, sizeof buf);
  EXPECT_GT(n, 0u);
  EXPECT_EQ(buf[0], 0xFD);
}

// The good set-up: perch-hil-land's simulated flight controller on a pty
// (HEARTBEAT system 1, ATTITUDE 50 Hz, TIMESYNC answered) and its rendered
// camera over the frame channel; doctor takes the companion's place (a
// wrapper turns "run" into "doctor"). The scenario streams 30 Hz; the test
// asks for 12 (>= 10.8 Hz), because on a loaded 2-core machine (load 23)
// the renderer delivered 18-22 Hz.
TEST_F(Doctor, EveryCheckPassesAgainstTheHilFlightControllerAndCamera) {
  const std::string wrapper = dir_ + "/doctor-as-companion.sh";
  std::ofstream(wrapper) << "#!/bin/sh\nshift\nexec " << bin_dir()
                         << "/perch-companion doctor \"$@\" --log-dir " << dir_
                         << " --listen-s 3 --camera-s 2 --rate-hz 12 --paper A2\n";
  std::filesystem::permissions(wrapper, std::filesystem::perms::owner_all);
  std::vector<std::string> argv = {bin_dir() + "/perch-hil-land",
                                   "--scenario",
                                   source_dir() + "/hil/scenarios/calm.yaml",
                                   "--start-alt-m",
                                   "3",
                                   "--companion",
                                   wrapper,
                                   "--work-dir",
                                   dir_ + "/hil",
                                   "--quiet"};
  std::filesystem::create_directory(dir_ + "/hil");
  auto hil = ChildProcess::spawn(argv, dir_ + "/hil.log");
  ASSERT_TRUE(hil) << hil.error();
  const std::string log = dir_ + "/hil/companion.log";
  std::string out;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < end) {
    out = read_all(log);
    if (out.find("doctor: ") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  hil->stop(2.0);
  for (const char* check : {"calibration", "mount", "pad", "pad print", "camera", "camera size",
                            "camera rate", "calibration size", "pad coverage", "serial",
                            "fc heartbeat", "timesync", "attitude rate", "log folder"}) {
    std::string name = check;
    name.resize(18, ' ');
    EXPECT_TRUE(has(out, "PASS  " + name)) << check << "\n" << out << read_all(dir_ + "/hil.log");
  }
  EXPECT_NE(out.find("fc heartbeat       system 1 component 1"), std::string::npos) << out;
  EXPECT_NE(out.find("doctor: ready, all 15 checks pass"), std::string::npos) << out;
  // perch's own flight controller: not stock ArduPilot's PLND_* (plnd_check.hpp).
  EXPECT_TRUE(has(out, "SKIP  plnd params        autopilot perch")) << out;
}

TEST_F(Doctor, AnotherSystemIdThanExpectedFails) {
  // Same good link, but the vehicle is configured as system 7.
  const std::string wrapper = dir_ + "/doctor-as-companion.sh";
  std::ofstream(wrapper) << "#!/bin/sh\nshift\nexec " << bin_dir()
                         << "/perch-companion doctor \"$@\" --log-dir " << dir_
                         << " --listen-s 2 --camera-s 1 --rate-hz 12 --system-id 7\n";
  std::filesystem::permissions(wrapper, std::filesystem::perms::owner_all);
  std::filesystem::create_directory(dir_ + "/hil");
  auto hil = ChildProcess::spawn(
      {bin_dir() + "/perch-hil-land", "--scenario", source_dir() + "/hil/scenarios/calm.yaml",
       "--start-alt-m", "3", "--companion", wrapper, "--work-dir", dir_ + "/hil", "--quiet"},
      dir_ + "/hil.log");
  ASSERT_TRUE(hil) << hil.error();
  std::string out;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < end) {
    out = read_all(dir_ + "/hil/companion.log");
    if (out.find("doctor: ") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  hil->stop(2.0);
  EXPECT_TRUE(has(out, "FAIL  fc heartbeat       system 1 component 1")) << out;
  EXPECT_NE(out.find("expected system 7"), std::string::npos) << out;
  EXPECT_NE(out.find("doctor: NOT READY, 1 of 15"), std::string::npos) << out;
}

// Signing: perch-hil-land's FC signs as ArduPilot with a stored key
// (--fc-signing-key) and hands its --signing-key to the companion, here
// doctor. Returns doctor's output.
std::string doctor_against_signing_fc(const std::string& dir, const std::string& fc_key,
                                      const std::string& doctor_key) {
  const std::string wrapper = dir + "/doctor-as-companion.sh";
  std::ofstream(wrapper) << "#!/bin/sh\nshift\nexec " << bin_dir()
                         << "/perch-companion doctor \"$@\" --log-dir " << dir
                         << " --listen-s 2 --camera-s 1 --rate-hz 12\n";
  std::filesystem::permissions(wrapper, std::filesystem::perms::owner_all);
  std::filesystem::create_directory(dir + "/hil");
  auto hil = ChildProcess::spawn(
      {bin_dir() + "/perch-hil-land", "--scenario", source_dir() + "/hil/scenarios/calm.yaml",
       "--start-alt-m", "3", "--companion", wrapper, "--work-dir", dir + "/hil", "--quiet",
       "--fc-signing-key", fc_key, "--signing-key", doctor_key, "--companion-wait-s", "5"},
      dir + "/hil.log");
  EXPECT_TRUE(hil) << hil.error();
  if (!hil) return "";
  std::string out;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < end) {
    out = read_all(dir + "/hil/companion.log");
    if (out.find("doctor: ") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  hil->stop(2.0);
  return out;
}

std::string write_key(const std::string& path, char digit) {
  std::ofstream(path) << std::string(63, digit) << "1\n";
  std::filesystem::permissions(
      path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  return path;
}

TEST_F(Doctor, TheFlightControllersFramesSignedWithTheConfiguredKeyPass) {
  const std::string key = write_key(dir_ + "/k", 'a');
  const std::string out = doctor_against_signing_fc(dir_, key, key);
  EXPECT_TRUE(has(out, "PASS  fc signing         ")) << out;
  EXPECT_NE(out.find("frames verified with the key"), std::string::npos) << out;
  EXPECT_TRUE(has(out, "PASS  fc heartbeat       system 1 component 1")) << out;
  EXPECT_TRUE(has(out, "PASS  timesync")) << out;  // the FC accepted the signed requests
  EXPECT_EQ(out.find(std::string(63, 'a')), std::string::npos) << out;  // never printed
}

TEST_F(Doctor, AnotherKeyOnTheFlightControllerFailsAndSaysSo) {
  const std::string out =
      doctor_against_signing_fc(dir_, write_key(dir_ + "/fc", 'b'), write_key(dir_ + "/me", 'c'));
  EXPECT_TRUE(has(out,
                  "FAIL  fc signing         the flight controller's frames are signed "
                  "with another key"))
      << out;
  EXPECT_TRUE(has(out, "FAIL  fc heartbeat")) << out;
  EXPECT_NE(out.find("frames refused by signing"), std::string::npos) << out;
}

TEST_F(Doctor, ABadKeyFileIsExitFiveNamingFileAndLine) {
  const std::string bad = dir_ + "/bad.key";
  std::ofstream(bad) << "# a comment\nnot hex at all\n";
  std::filesystem::permissions(bad, std::filesystem::perms::owner_read);
  const std::string out = run({"--signing-key", bad});
  EXPECT_EQ(status_, 5) << out;
  EXPECT_NE(out.find(bad + ": line 2"), std::string::npos) << out;
}

}  // namespace
}  // namespace perch::hil
