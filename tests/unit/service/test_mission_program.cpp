// SPDX-License-Identifier: BSD-3-Clause
// perch-companion mission end to end: a real pty as the serial line, the
// HIL frame channel as the camera, a scripted flight controller that never
// becomes ready, and pipes on stdin/stdout for the event channel. The
// preflight limit (2 s) must abort the mission, announce it on stdout and in
// STATUSTEXT, and exit 1 with the summary in the log.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "perch/companion/frame_channel.hpp"
#include "perch/companion/frame_source.hpp"
#include "perch/mavlink/messages.hpp"
#include "world_setup.hpp"

namespace perch::companion::testing {
namespace {

std::string bin() {
  const char* dir = std::getenv("PERCH_BIN_DIR");
  return std::string(dir != nullptr ? dir : "build/bin") + "/perch-companion";
}

std::string temp(const std::string& name) {
  return std::string(::testing::TempDir()) + "/perch_mission_" + std::to_string(::getpid()) + "_" +
         name;
}

std::string write_fleet() {
  const std::string path = temp("fleet.yaml");
  std::ofstream f(path);
  f << "name: program-test\n"
    << "search_height_m: 2.5\n"
    << "approach_height_m: 1.0\n"
    << "time_limits_s: {preflight: 2}\n"
    << "locations:\n"
    << "  - {name: L1, pad: " << source_dir() << "/hil/missions/pads/beam-l1.yaml,"
    << " approx_ned_m: [1, 0, 0], dwell_s: 1}\n"
    << "  - {name: L2, pad: " << source_dir() << "/hil/missions/pads/beam-l2.yaml,"
    << " approx_ned_m: [2, 0, 0], dwell_s: 1}\n";
  return path;
}

struct Child {
  pid_t pid = -1;
  int in = -1;   // its stdin
  int out = -1;  // its stdout
  int err = -1;  // its stderr
};

Child spawn(const std::vector<std::string>& args) {
  int in[2], out[2], err[2];
  if (pipe(in) != 0 || pipe(out) != 0 || pipe(err) != 0) return {};
  Child c;
  c.pid = fork();
  if (c.pid == 0) {
    dup2(in[0], 0);
    dup2(out[1], 1);
    dup2(err[1], 2);
    std::vector<char*> argv;
    for (const std::string& a : args)
      argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(in[0]);
  close(out[1]);
  close(err[1]);
  c.in = in[1];
  c.out = out[0];
  c.err = err[0];
  fcntl(c.out, F_SETFL, O_NONBLOCK);
  fcntl(c.err, F_SETFL, O_NONBLOCK);
  return c;
}

void drain(int fd, std::string& into) {
  char buf[4096];
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;)
    into.append(buf, static_cast<std::size_t>(n));
}

TEST(MissionProgram, AbortsWhenTheFlightControllerNeverGetsReady) {
  const int master = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(master, 0);
  ASSERT_EQ(grantpt(master), 0);
  ASSERT_EQ(unlockpt(master), 0);
  const std::string slave = ptsname(master);
  const std::string sock = temp("cam.sock");
  auto server = FrameChannelServer::listen(sock);
  ASSERT_TRUE(server.ok()) << server.error();
  const std::string log = temp("log.jsonl");
  Child c = spawn({bin(), "mission", "--serial", slave, "--frames-socket", sock, "--fleet",
                   write_fleet(), "--vehicle", "program-test", "--log", log});
  ASSERT_GT(c.pid, 0);
  ASSERT_TRUE(server->accept(5000).ok());
  const std::string hello = "event: uav9 landed L7\nbogus line\n";
  ASSERT_EQ(::write(c.in, hello.data(), hello.size()), static_cast<ssize_t>(hello.size()));

  const cv::Mat frame(480, 640, CV_8UC1, cv::Scalar(128));
  mav::Parser parser;
  mav::Encoder fc(1, 1);
  int heartbeats = 0;
  std::vector<std::string> texts;
  std::string out, err;
  int status = -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  for (uint64_t i = 0; std::chrono::steady_clock::now() < deadline; ++i) {
    (void)server->send(frame, i, monotonic_us());  // fails once the companion is gone
    uint8_t bytes[mav::kMaxFrameLength];
    mav::Heartbeat hb;  // ArduCopter, booting: never ready to arm
    hb.type = 2;
    hb.autopilot = 3;
    hb.system_status = 1;
    const std::size_t n = fc.encode(hb, bytes, sizeof bytes);
    (void)::write(master, bytes, n);
    pollfd p{master, POLLIN, 0};
    ::poll(&p, 1, 50);
    uint8_t buf[2048];
    const ssize_t got = ::read(master, buf, sizeof buf);
    if (got > 0) {
      parser.feed(buf, static_cast<std::size_t>(got), [&](const mav::Frame& f) {
        if (f.msgid == mav::Heartbeat::kId && f.component_id == 191) ++heartbeats;
        if (auto t = mav::decode<mav::Statustext>(f)) {
          texts.emplace_back(t->text.data(), strnlen(t->text.data(), t->text.size()));
        }
      });
    }
    drain(c.out, out);
    drain(c.err, err);
    if (waitpid(c.pid, &status, WNOHANG) == c.pid) break;
  }
  drain(c.out, out);
  drain(c.err, err);
  if (!WIFEXITED(status)) {
    kill(c.pid, SIGKILL);
    waitpid(c.pid, &status, 0);
    FAIL() << "no exit within 15 s; stderr:\n" << err;
  }
  EXPECT_EQ(WEXITSTATUS(status), 1) << err;
  EXPECT_GE(heartbeats, 1);
  // Without a start the locations are skipped, then the mission aborts.
  EXPECT_EQ(out,
            "event: program-test skipped L1\nevent: program-test skipped L2\n"
            "event: program-test aborted\n");
  EXPECT_NE(err.find("IDLE -> PREFLIGHT"), std::string::npos) << err;
  EXPECT_NE(err.find("stdin: ignored 'bogus line'"), std::string::npos) << err;
  bool aborted_text = false;
  for (const std::string& t : texts)
    aborted_text = aborted_text || t.rfind("ABORTED", 0) == 0;
  EXPECT_TRUE(aborted_text);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find(R"("type":"summary")"), std::string::npos);
  close(master);
}

TEST(MissionProgram, ResumeStartsAtTheFirstUnfinishedLocation) {
  const std::string log = temp("resume.jsonl");
  {
    std::ofstream f(log);
    f << R"({"type":"event","time_us":1,"event":"left L1"})" << '\n';
  }
  const int master = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(master, 0);
  ASSERT_EQ(grantpt(master), 0);
  ASSERT_EQ(unlockpt(master), 0);
  const std::string slave = ptsname(master);
  // No frame source: the run stops at the camera, after reading the log.
  Child c = spawn({bin(), "mission", "--serial", slave, "--camera", temp("no-such-dir"), "--fleet",
                   write_fleet(), "--vehicle", "program-test", "--log", log, "--resume"});
  int status = -1;
  waitpid(c.pid, &status, 0);
  std::string err;
  drain(c.err, err);
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(err.find("resuming at location 2 of 2"), std::string::npos) << err;
  EXPECT_NE(err.find("no-such-dir: no such file or folder"), std::string::npos) << err;

  std::ofstream(log, std::ios::app) << "garbage\n";
  Child bad = spawn({bin(), "mission", "--serial", slave, "--camera", temp("x"), "--fleet",
                     write_fleet(), "--vehicle", "program-test", "--log", log, "--resume"});
  waitpid(bad.pid, &status, 0);
  err.clear();
  drain(bad.err, err);
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(err.find("--resume: " + log + ": line 2: not a JSON object"), std::string::npos) << err;
  close(master);
}

TEST(MissionProgram, NamesWhatIsWrong) {
  const std::string fleet = source_dir() + "/hil/missions/beam-two-uav.yaml";
  struct Case {
    std::vector<std::string> args;
    std::string message;
    int status = 2;  // a bad option or file
  };
  const std::vector<Case> cases = {
      {{"--camera", "x", "--fleet", fleet, "--vehicle", "uav1", "--log", "l"}, "needs --serial"},
      // A device that is not there (yet) is 3: the service restarts it.
      {{"--serial", "/dev/nonexistent-tty", "--camera", "x", "--fleet", fleet, "--vehicle", "uav1",
        "--log", temp("l")},
       "serial /dev/nonexistent-tty: no such device",
       3},
      {{"--serial", "/dev/null", "--camera", "x", "--fleet", fleet, "--vehicle", "uav3", "--log",
        temp("l")},
       fleet + ": no vehicle 'uav3' (vehicles: uav1, uav2)"},
      {{"--serial", "/dev/null", "--camera", "x", "--fleet", "/nonexistent.yaml", "--vehicle",
        "uav1", "--log", temp("l")},
       "/nonexistent.yaml: cannot open: No such file or directory"},
  };
  for (const Case& k : cases) {
    std::vector<std::string> args = {bin(), "mission"};
    args.insert(args.end(), k.args.begin(), k.args.end());
    Child c = spawn(args);
    int status = -1;
    waitpid(c.pid, &status, 0);
    std::string err;
    drain(c.err, err);
    EXPECT_EQ(WEXITSTATUS(status), k.status) << k.message;
    EXPECT_EQ(err, "perch-companion mission: " + k.message + "\n");
  }
}

}  // namespace
}  // namespace perch::companion::testing
