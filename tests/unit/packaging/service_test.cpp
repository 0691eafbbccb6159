// SPDX-License-Identifier: BSD-3-Clause
// The service configuration (/etc/perch/companion.yaml), the sd_notify
// protocol over a real AF_UNIX datagram socket, the console tee, --version,
// and perch-companion run --config as systemd starts it.
#include <gtest/gtest.h>

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "perch/version.hpp"
#include "service_config.hpp"
#include "service_runtime.hpp"

namespace perch::companion {
namespace {

std::string source_dir() {
  const char* s = std::getenv("PERCH_SOURCE_DIR");
  return s ? s : ".";
}
std::string bin_dir() {
  const char* s = std::getenv("PERCH_BIN_DIR");
  return s ? s : "build/bin";
}

std::string temp_dir() {
  char t[] = "/tmp/perch-service-test-XXXXXX";
  return ::mkdtemp(t);
}

const char* kMinimal =
    "serial: {device: /dev/ttyUSB0}\n"
    "camera: {source: /dev/video2}\n"
    "calibration: /c.yaml\n"
    "pad: /p.yaml\n";

TEST(ServiceConfig, TheShippedFileLoadsWithItsDocumentedValues) {
  auto c = load_service_config(source_dir() + "/packaging/companion.yaml");
  ASSERT_TRUE(c) << c.error();
  EXPECT_EQ(c->serial_device, "/dev/serial0");
  EXPECT_EQ(c->baud, 921600);
  EXPECT_EQ(c->camera, "/dev/video0");
  EXPECT_EQ(c->camera_width_px, 640);
  EXPECT_EQ(c->camera_height_px, 480);
  EXPECT_DOUBLE_EQ(c->camera_rate_hz, 30.0);
  EXPECT_EQ(c->calibration, "/usr/share/perch/companion/c270_640x480.yaml");
  EXPECT_EQ(c->log_dir, "/var/log/perch");
  EXPECT_EQ(c->vehicle, "uav1");
  EXPECT_TRUE(c->mission_resume);
  EXPECT_EQ(c->paper, "A2");
}

TEST(ServiceConfig, OnlyFourKeysAreRequiredAndTheRestHaveDefaults) {
  auto c = parse_service_config(kMinimal, "m.yaml");
  ASSERT_TRUE(c) << c.error();
  EXPECT_EQ(c->baud, 921600);
  EXPECT_EQ(c->mount, "");
  EXPECT_EQ(c->log_dir, "/var/log/perch");
  EXPECT_EQ(c->fc_system_id, 1);
}

TEST(ServiceConfig, ErrorsNameTheFileLineAndKey) {
  auto unknown = parse_service_config(std::string(kMinimal) + "serail: {device: x}\n", "u.yaml");
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().find("u.yaml:5: serail: unknown key (did you mean 'serial'?)"),
            std::string::npos)
      << unknown.error();
  auto nested = parse_service_config(
      "serial: {device: /dev/x, baudrate: 9600}\ncamera: {source: 0}\ncalibration: c\npad: p\n",
      "n.yaml");
  ASSERT_FALSE(nested);
  EXPECT_NE(nested.error().find("n.yaml:1: serial.baudrate: unknown key"), std::string::npos)
      << nested.error();
  auto missing =
      parse_service_config("serial: {device: /dev/x}\ncalibration: c\npad: p\n", "x.yaml");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().find("x.yaml:1: camera: required key missing"), std::string::npos)
      << missing.error();
  auto range = parse_service_config(
      "serial: {device: /dev/x, baud: 5}\ncamera: {source: 0}\ncalibration: c\npad: p\n", "r.yaml");
  ASSERT_FALSE(range);
  EXPECT_NE(range.error().find("r.yaml:1: serial.baud: must be in [1200, 4000000], got 5"),
            std::string::npos)
      << range.error();
  auto relative = parse_service_config(std::string(kMinimal) + "log_dir: logs\n", "l.yaml");
  ASSERT_FALSE(relative);
  EXPECT_NE(relative.error().find("log_dir must be an absolute path"), std::string::npos);
  auto syntax = parse_service_config("serial: [\n", "s.yaml");
  ASSERT_FALSE(syntax);
  EXPECT_NE(syntax.error().find("s.yaml:"), std::string::npos);
}

// fc.latency_hold_ms (stock ArduPilot's PLND_LAG) reaches run, mission and
// doctor; out of range is named.
TEST(ServiceConfig, LatencyHoldGoesToEveryCommand) {
  auto c = parse_service_config(std::string(kMinimal) +
                                    "fc: {latency_hold_ms: 120}\n"
                                    "mission: {fleet: /f.yaml, vehicle: uav2}\n",
                                "m.yaml");
  ASSERT_TRUE(c) << c.error();
  for (const char* cmd : {"run", "mission", "doctor"}) {
    auto a = command_line(*c, cmd);
    ASSERT_TRUE(a) << cmd;
    const auto it = std::find(a->begin(), a->end(), "--latency-hold-ms");
    ASSERT_NE(it, a->end()) << cmd;
    EXPECT_EQ(*(it + 1), "120") << cmd;
  }
  auto bad = parse_service_config(std::string(kMinimal) + "fc: {latency_hold_ms: 300}\n", "m.yaml");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().find("latency_hold_ms"), std::string::npos) << bad.error();
}

TEST(ServiceConfig, EachCommandGetsItsOwnOptions) {
  auto c = parse_service_config(
      std::string(kMinimal) + "mount: /m.yaml\nmission: {fleet: /f.yaml, vehicle: uav2}\n",
      "m.yaml");
  ASSERT_TRUE(c) << c.error();
  auto run = command_line(*c, "run");
  ASSERT_TRUE(run);
  const std::vector<std::string> want_run = {"--serial", "/dev/ttyUSB0", "--baud",  "921600",
                                             "--camera", "/dev/video2",  "--calib", "/c.yaml",
                                             "--mount",  "/m.yaml",      "--pad",   "/p.yaml"};
  EXPECT_EQ(*run, want_run);
  auto mission = command_line(*c, "mission");
  ASSERT_TRUE(mission);
  const std::string joined = [&] {
    std::string s;
    for (const auto& a : *mission)
      s += a + " ";
    return s;
  }();
  EXPECT_NE(
      joined.find("--fleet /f.yaml --vehicle uav2 --log /var/log/perch/mission.jsonl --resume"),
      std::string::npos)
      << joined;
  EXPECT_EQ(joined.find("--pad"), std::string::npos);  // each location names its pad
  auto doctor = command_line(*c, "doctor");
  ASSERT_TRUE(doctor);
  EXPECT_NE(std::find(doctor->begin(), doctor->end(), "--rate-hz"), doctor->end());
  EXPECT_FALSE(command_line(*c, "detect"));
  auto no_fleet = parse_service_config(kMinimal, "m.yaml");
  auto refused = command_line(*no_fleet, "mission");
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().find("mission.fleet"), std::string::npos);
}

TEST(ServiceConfig, SigningKeyAndAcceptUnsignedBecomeOptionsOfEveryCommand) {
  auto c = parse_service_config(std::string(kMinimal) +
                                    "signing_key: /etc/perch/signing.key\n"
                                    "accept_unsigned: [RADIO_STATUS, HEARTBEAT]\n"
                                    "mission: {fleet: /f.yaml, vehicle: uav1}\n",
                                "s.yaml");
  ASSERT_TRUE(c) << c.error();
  EXPECT_EQ(c->accept_unsigned, "RADIO_STATUS,HEARTBEAT");
  for (const char* command : {"run", "mission", "doctor"}) {
    auto a = command_line(*c, command);
    ASSERT_TRUE(a) << command;
    std::string joined;
    for (const auto& x : *a)
      joined += x + " ";
    EXPECT_NE(joined.find("--signing-key /etc/perch/signing.key "), std::string::npos) << joined;
    EXPECT_NE(joined.find("--accept-unsigned RADIO_STATUS,HEARTBEAT "), std::string::npos)
        << joined;
  }
  auto one_string = parse_service_config(
      std::string(kMinimal) + "signing_key: /k\naccept_unsigned: RADIO\n", "s.yaml");
  ASSERT_TRUE(one_string) << one_string.error();
  EXPECT_EQ(one_string->accept_unsigned, "RADIO");
  // Unsigned: no signing options at all.
  auto plain = command_line(*parse_service_config(kMinimal, "m.yaml"), "run");
  EXPECT_EQ(std::find(plain->begin(), plain->end(), "--signing-key"), plain->end());

  auto typo = parse_service_config(
      std::string(kMinimal) + "signing_key: /k\naccept_unsigned: [HEARTBEAT, RADIO_STATSU]\n",
      "t.yaml");
  ASSERT_FALSE(typo);
  EXPECT_NE(typo.error().find("t.yaml:6: accept_unsigned: 'RADIO_STATSU' is not a message name"),
            std::string::npos)
      << typo.error();
  auto no_key =
      parse_service_config(std::string(kMinimal) + "accept_unsigned: [HEARTBEAT]\n", "n.yaml");
  ASSERT_FALSE(no_key);
  EXPECT_NE(no_key.error().find("n.yaml:5: accept_unsigned: needs signing_key"), std::string::npos)
      << no_key.error();
}

TEST(ServiceConfig, OptionsAfterConfigComeLastSoTheyWin) {
  const std::string dir = temp_dir();
  const std::string path = dir + "/companion.yaml";
  std::ofstream(path) << kMinimal;
  std::vector<std::string> argv_s = {"perch-companion", "run", "--config", path, "--baud", "57600"};
  std::vector<char*> argv;
  for (auto& s : argv_s)
    argv.push_back(s.data());
  auto e = expand_config_option(static_cast<int>(argv.size()), argv.data(), 2);
  ASSERT_TRUE(e) << e.error();
  EXPECT_EQ(e->front(), "perch-companion");
  EXPECT_EQ((*e)[1], "run");
  EXPECT_EQ(std::find(e->begin(), e->end(), "--config"), e->end());
  EXPECT_EQ(e->back(), "57600");
  EXPECT_EQ((*e)[e->size() - 2], "--baud");
  std::filesystem::remove_all(dir);

  std::vector<std::string> bad_s = {"perch-companion", "run", "--config", "/no/such/file.yaml"};
  std::vector<char*> bad;
  for (auto& s : bad_s)
    bad.push_back(s.data());
  auto missing = expand_config_option(4, bad.data(), 2);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().find("/no/such/file.yaml: cannot open"), std::string::npos);
}

// A datagram socket as systemd's notify socket.
class NotifySocket {
 public:
  explicit NotifySocket(const std::string& path) : path_(path) {
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::memcpy(a.sun_path, path.data(), path.size());
    if (path[0] == '@') a.sun_path[0] = '\0';
    const auto len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + path.size());
    ok_ = ::bind(fd_, reinterpret_cast<sockaddr*>(&a), len) == 0;
    timeval tv{5, 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  ~NotifySocket() {
    ::close(fd_);
    if (path_[0] != '@') ::unlink(path_.c_str());
  }
  bool ok() const { return ok_; }
  std::string receive() {
    char buf[4096];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    return n > 0 ? std::string(buf, static_cast<size_t>(n)) : std::string();
  }

 private:
  std::string path_;
  int fd_ = -1;
  bool ok_ = false;
};

TEST(Notifier, SendsEachMessageAsOneDatagramToAPathOrAnAbstractSocket) {
  const std::string dir = temp_dir();
  {
    NotifySocket sock(dir + "/notify");
    ASSERT_TRUE(sock.ok());
    const Notifier n(dir + "/notify");
    ASSERT_TRUE(n.send("READY=1\nSTATUS=starting"));
    EXPECT_EQ(sock.receive(), "READY=1\nSTATUS=starting");
    ASSERT_TRUE(n.send("WATCHDOG=1"));
    EXPECT_EQ(sock.receive(), "WATCHDOG=1");
  }
  const std::string abstract = "@perch-notify-test-" + std::to_string(::getpid());
  NotifySocket sock(abstract);
  ASSERT_TRUE(sock.ok());
  ASSERT_TRUE(Notifier(abstract).send("STOPPING=1"));
  EXPECT_EQ(sock.receive(), "STOPPING=1");
  // Nobody listening: an error naming the socket, not a crash.
  auto gone = Notifier(dir + "/nobody").send("READY=1");
  ASSERT_FALSE(gone);
  EXPECT_NE(gone.error().find(dir + "/nobody"), std::string::npos);
  EXPECT_TRUE(Notifier().send("READY=1"));  // not under systemd: nothing to do
  std::filesystem::remove_all(dir);
}

TEST(Notifier, TheWatchdogIsOursOnlyWhenWatchdogPidIsUnsetOrOurs) {
  ::setenv("NOTIFY_SOCKET", "/run/x", 1);
  ::setenv("WATCHDOG_USEC", "30000000", 1);
  ::setenv("WATCHDOG_PID", std::to_string(::getpid()).c_str(), 1);
  EXPECT_EQ(Notifier::from_environment().watchdog_usec(), 30000000);
  ::setenv("WATCHDOG_PID", "1", 1);
  EXPECT_EQ(Notifier::from_environment().watchdog_usec(), 0);
  ::unsetenv("WATCHDOG_PID");
  EXPECT_EQ(Notifier::from_environment().watchdog_usec(), 30000000);
  ::unsetenv("NOTIFY_SOCKET");
  ::unsetenv("WATCHDOG_USEC");
  EXPECT_FALSE(Notifier::from_environment().active());
}

TEST(ConsoleTee, CopiesEachStderrLineToTheLogWithAUtcStampAndToTheHook) {
  const std::string dir = temp_dir();
  std::vector<std::string> seen;
  {
    ConsoleTee tee;
    ASSERT_TRUE(tee.start(dir + "/console.log", [&](const std::string& l) { seen.push_back(l); }));
    std::cerr << "perch-companion run: first" << std::endl;
    std::fprintf(stderr, "second\nthird");  // the last line without a newline
    std::fflush(stderr);
    tee.stop();
  }
  std::ifstream in(dir + "/console.log");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);)
    lines.push_back(l);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].substr(25), "perch-companion run: first");
  EXPECT_EQ(lines[0][4], '-');
  EXPECT_EQ(lines[0][10], 'T');
  EXPECT_EQ(lines[0][23], 'Z');
  EXPECT_EQ(lines[0][24], ' ');
  EXPECT_EQ(lines[2].substr(25), "third");
  EXPECT_EQ(seen, (std::vector<std::string>{"perch-companion run: first", "second"}));
  ConsoleTee bad;
  auto refused = bad.start("/proc/no/such/dir/x.log", {});
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().find("cannot open log file"), std::string::npos);
  std::filesystem::remove_all(dir);
}

std::string run_program(const std::string& command) {
  std::string out;
  FILE* p = ::popen(("(" + command + ") 2>&1").c_str(), "r");
  char buf[512];
  while (p && std::fgets(buf, sizeof buf, p))
    out += buf;
  if (p) ::pclose(p);
  return out;
}

TEST(Version, ComesFromTheProjectVersion) {
  EXPECT_EQ(run_program(bin_dir() + "/perch-companion --version"),
            std::string("perch-companion ") + perch::kVersion + "\n");
  // Only alone: with other arguments --version is the command's to judge.
  EXPECT_EQ(run_program(bin_dir() + "/perch-companion run --version").find(perch::kVersion),
            std::string::npos);
}

// perch-companion run --config as systemd starts it: READY=1, the console
// into the log folder and the journal, each line a watchdog ping, then
// STOPPING=1 (here the camera device is missing, so run stops with status 3,
// a camera failure, which the unit restarts: the camera may enumerate late).
TEST(ServiceMain, RunWithConfigNotifiesLogsAndFeedsTheWatchdog) {
  const std::string dir = temp_dir();
  std::ofstream(dir + "/companion.yaml")
      << "serial: {device: /dev/null-perch}\ncamera: {source: /dev/video-perch-none}\n"
      << "calibration: " << source_dir() << "/companion/config/data/c270_640x480.yaml\n"
      << "pad: " << source_dir() << "/companion/config/data/pad_default.yaml\n"
      << "log_dir: " << dir << "\n";
  NotifySocket sock(dir + "/notify");
  ASSERT_TRUE(sock.ok());
  ::setenv("NOTIFY_SOCKET", (dir + "/notify").c_str(), 1);
  const std::string out = run_program(bin_dir() + "/perch-companion run --config " + dir +
                                      "/companion.yaml; echo status=$?");
  ::unsetenv("NOTIFY_SOCKET");
  EXPECT_NE(out.find("no such device"), std::string::npos) << out;
  EXPECT_NE(out.find("status=3"), std::string::npos) << out;
  EXPECT_EQ(sock.receive().rfind("READY=1", 0), 0u);
  const std::string ping = sock.receive();
  EXPECT_EQ(ping.rfind("WATCHDOG=1\nSTATUS=perch-companion run: camera /dev/video-perch-none", 0),
            0u)
      << ping;
  EXPECT_EQ(sock.receive(), "STOPPING=1");
  std::ifstream log(dir + "/perch-companion-run.log");
  std::stringstream text;
  text << log.rdbuf();
  EXPECT_NE(text.str().find("Z perch-companion run: camera /dev/video-perch-none"),
            std::string::npos)
      << text.str();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace perch::companion
