// SPDX-License-Identifier: BSD-3-Clause
// The real-time HIL over a pty: the byte-fault relay core, then real landings
// with perch-hil-land and the real perch-companion as separate processes
// (a real pty, the real frame socket, rendered frames, libapriltag).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <sys/stat.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "perch/hil/byte_faults.hpp"

namespace perch::hil {
namespace {

std::vector<uint8_t> ramp(size_t n) {
  std::vector<uint8_t> v(n);
  for (size_t i = 0; i < n; ++i)
    v[i] = static_cast<uint8_t>(i * 7 + 1);
  return v;
}

TEST(ByteFaults, CleanLinkPassesEveryByteAtOnce) {
  ByteFaultLink link({}, 1, 1);
  const auto in = ramp(1000);
  link.push(in.data(), in.size(), 500);
  std::vector<uint8_t> out;
  link.pop_due(500, out);
  EXPECT_EQ(out, in);
  EXPECT_EQ(link.stats().bytes_out, 1000u);
}

TEST(ByteFaults, DropsAndCorruptsAtTheirRates) {
  ByteFaultConfig cfg;
  cfg.drop_rate = 0.05;
  cfg.corrupt_rate = 0.02;
  ByteFaultLink link(cfg, 7, 1);
  const auto in = ramp(100000);
  link.push(in.data(), in.size(), 0);
  std::vector<uint8_t> out;
  link.pop_due(0, out);
  const ByteFaultStats& st = link.stats();
  EXPECT_EQ(out.size(), in.size() - st.dropped);
  EXPECT_NEAR(static_cast<double>(st.dropped) / 1e5, 0.05, 0.005);
  EXPECT_NEAR(static_cast<double>(st.corrupted) / out.size(), 0.02, 0.003);
}

TEST(ByteFaults, AStallDelaysThatByteAndAllAfterItInOrder) {
  ByteFaultConfig cfg;
  cfg.delay_rate = 0.01;
  cfg.delay_us = 30000;
  ByteFaultLink link(cfg, 3, 1);
  const auto in = ramp(2000);
  for (size_t i = 0; i < in.size(); i += 100)
    link.push(in.data() + i, 100, i * 10);
  ASSERT_GT(link.stats().stalls, 0u);
  std::vector<uint8_t> out;
  link.pop_due(19000, out);  // every byte pushed by now, but stalls hold some back
  EXPECT_LT(out.size(), in.size());
  link.pop_due(19000 + 30000 * (link.stats().stalls + 1), out);
  EXPECT_EQ(out, in);  // nothing lost, nothing reordered
}

struct Landing {
  int exit_code = -1;
  nlohmann::json summary;
  std::string output;
};

// Runs perch-hil-land (which starts perch-companion) and reads its JSON.
Landing land(const std::string& extra, const std::string& flight = "--start-alt-m 3 --hold-s 2") {
  const char* dir = std::getenv("PERCH_BIN_DIR");
  const std::string bin = std::string(dir ? dir : "build/bin") + "/perch-hil-land";
  const std::string json = ::testing::TempDir() + "/rt_" + std::to_string(::getpid()) + "_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                           ".json";
  const std::string cmd = bin + " --scenario hil/scenarios/calm.yaml " + flight +
                          " --quiet --json " + json + " " + extra + " 2>&1";
  Landing l;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return l;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;)
    l.output.append(buf, n);
  const int st = ::pclose(p);
  l.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream f(json);
  if (f) l.summary = nlohmann::json::parse(f, nullptr, false);
  return l;
}

TEST(Realtime, LandsOverThePtyWithTheRealCompanion) {
  const Landing l = land("--tolerance-m 0.10");
  ASSERT_TRUE(l.summary.is_object()) << l.output;
  EXPECT_EQ(l.exit_code, 0) << l.output;
  EXPECT_EQ(l.summary["landed"], 1) << l.output;
  EXPECT_TRUE(l.summary["precision"].get<bool>()) << l.output;
  EXPECT_LT(l.summary["landing_error_m"]["max"].get<double>(), 0.10) << l.output;
  EXPECT_LT(l.summary["yaw_error_deg"]["p50"].get<double>(), 5.0) << l.output;
  // The vision came from the companion process: rendered frames in, fused
  // LANDING_TARGETs out.
  EXPECT_GT(l.summary["frames"]["sent"].get<int>(), 100) << l.output;
  EXPECT_GT(l.summary["fused"].get<int>(), 50) << l.output;
  EXPECT_EQ(l.summary["fc_parser"]["crc_errors"], 0) << l.output;
  EXPECT_EQ(l.summary["companion"]["exit"], 0) << l.output;  // clean SIGTERM stop
}

// The FC starts as a stock ArduCopter companion port: every stream rate 0.
// perch-companion run must ask for ATTITUDE (and LOCAL_POSITION_NED) itself.
TEST(Realtime, LandsAgainstAnFcWhoseStreamRatesAreAllZero) {
  const Landing l = land("--fc-streams-off --tolerance-m 0.10");
  ASSERT_TRUE(l.summary.is_object()) << l.output;
  EXPECT_EQ(l.exit_code, 0) << l.output;
  EXPECT_EQ(l.summary["landed"], 1) << l.output;
  EXPECT_TRUE(l.summary["precision"].get<bool>()) << l.output;
  EXPECT_LT(l.summary["landing_error_m"]["max"].get<double>(), 0.10) << l.output;
  EXPECT_GT(l.summary["fused"].get<int>(), 50) << l.output;
}

TEST(Realtime, CorruptedDroppedAndDelayedBytesAreCountedAndItStillLands) {
  const Landing l = land("--corrupt 0.001 --drop 0.0005 --delay 0.001 --delay-ms 15");
  ASSERT_TRUE(l.summary.is_object()) << l.output;
  const auto& f = l.summary["link_faults"];
  EXPECT_GT(f["to_fc"]["corrupted"].get<int>(), 0) << l.output;
  EXPECT_GT(f["to_companion"]["corrupted"].get<int>(), 0) << l.output;
  EXPECT_GT(f["to_fc"]["stalls"].get<int>(), 0) << l.output;
  EXPECT_GT(l.summary["fc_parser"]["crc_errors"].get<int>(), 0) << l.output;
  EXPECT_EQ(l.summary["landed"], 1) << l.output;
  EXPECT_LT(l.summary["landing_error_m"]["max"].get<double>(), 0.15) << l.output;
}

TEST(Realtime, CompanionKilledMidDescentHandsOverToTheLostPolicy) {
  // One retry, then PLND_FAILSAFE 1 (land vertically): the policy must take
  // the vehicle down in one piece (without a companion it cannot be precise).
  const Landing l = land(
      "--kill-companion-after-land 2 --param PLND_RET_MAX=1 --param PLND_FAILSAFE=1 "
      "--timeout-s 50 --tolerance-m 1.0");
  ASSERT_TRUE(l.summary.is_object()) << l.output;
  EXPECT_TRUE(l.summary["companion"]["killed"].get<bool>()) << l.output;
  EXPECT_EQ(l.summary["companion"]["exit"], -9) << l.output;  // SIGKILL
  EXPECT_EQ(l.summary["final_target_state"], "failsafe_land") << l.output;
  EXPECT_EQ(l.summary["landed"], 1) << l.output;
  EXPECT_LT(l.summary["landing_error_m"]["max"].get<double>(), 1.0) << l.output;
}

// MAVLink 2 signing over the pty: the FC signs and verifies as ArduPilot
// with a stored key (--fc-signing-key), the companion with --signing-key.

// A key file (64 hex digits, mode 0600) of a key derived from seed.
std::string key_file(const std::string& name, int seed) {
  const std::string path = ::testing::TempDir() + "/" + name + "_" + std::to_string(::getpid());
  std::ofstream f(path, std::ios::trunc);
  char hex[3];
  for (int i = 0; i < 32; ++i) {
    std::snprintf(hex, sizeof hex, "%02x", (seed * 31 + i * 7 + 1) & 0xFF);
    f << hex;
  }
  f << "\n";
  f.close();
  ::chmod(path.c_str(), 0600);
  return path;
}

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The companion's last signing counters, from its final line
// ("... | signing A authenticated[, U unsigned accepted], refused R (unsigned
// U, bad signature B, ...)" or "..., 0 refused").
struct CompanionSigning {
  long authenticated = -1, unsigned_accepted = 0, refused = 0, unsigned_refused = 0,
       bad_signatures = 0, landing_targets = -1;
};
// Parsed by hand: std::regex trips gcc 12's -Wmaybe-uninitialized inside
// libstdc++ under the ASan build's -O2 (a false positive, but -Werror).
CompanionSigning companion_signing(const std::string& log) {
  CompanionSigning c;
  const std::string head = "LANDING_TARGET ";
  for (std::size_t at = log.find(head); at != std::string::npos; at = log.find(head, at + 1)) {
    const char* p = log.c_str() + at + head.size();
    char* end = nullptr;
    const long landing_targets = std::strtol(p, &end, 10);
    if (end == p || std::strncmp(end, " | signing ", 11) != 0) continue;
    p = end + 11;
    const long authenticated = std::strtol(p, &end, 10);
    if (end == p || std::strncmp(end, " authenticated", 14) != 0) continue;
    p = end + 14;
    long unsigned_accepted = 0;
    if (std::strncmp(p, ", ", 2) == 0 && std::isdigit(static_cast<unsigned char>(p[2]))) {
      const long v = std::strtol(p + 2, &end, 10);
      if (std::strncmp(end, " unsigned accepted", 18) == 0) {
        unsigned_accepted = v;
        p = end + 18;
      }
    }
    if (std::strncmp(p, ", ", 2) != 0) continue;
    p += 2;
    long refused = 0, unsigned_refused = 0, bad_signatures = 0;
    if (std::strncmp(p, "0 refused", 9) != 0 &&
        std::sscanf(p, "refused %ld (unsigned %ld, bad signature %ld", &refused, &unsigned_refused,
                    &bad_signatures) != 3) {
      continue;
    }
    c.landing_targets = landing_targets;
    c.authenticated = authenticated;
    c.unsigned_accepted = unsigned_accepted;
    c.refused = refused;
    c.unsigned_refused = unsigned_refused;
    c.bad_signatures = bad_signatures;
  }
  return c;
}

TEST(RealtimeSigning, SignedBothWaysItLandsAndEveryFrameIsAuthenticated) {
  const std::string key = key_file("shared.key", 1);
  const Landing l =
      land("--fc-signing-key " + key + " --signing-key " + key + " --tolerance-m 0.10",
           "--start-alt-m 2 --hold-s 1");
  ASSERT_TRUE(l.summary.is_object()) << l.output;
  EXPECT_EQ(l.exit_code, 0) << l.output;
  EXPECT_EQ(l.summary["landed"], 1) << l.output;
  EXPECT_LT(l.summary["landing_error_m"]["max"].get<double>(), 0.10) << l.output;
  EXPECT_GT(l.summary["fused"].get<int>(), 30) << l.output;
  const auto& p = l.summary["fc_parser"];
  EXPECT_GT(p["signed_frames"].get<int>(), 100) << l.output;  // the companion signs
  EXPECT_EQ(p["bad_signatures"], 0) << l.output;
  EXPECT_EQ(p["unsigned_refused"], 0) << l.output;
  const std::string log = read_text(l.summary["companion"]["log"]);
  EXPECT_NE(log.find("signing on"), std::string::npos) << log;
  const CompanionSigning c = companion_signing(log);
  EXPECT_GT(c.authenticated, 500) << log;  // the FC signs (ATTITUDE at 50 Hz...)
  EXPECT_EQ(c.refused, 0) << log;
  EXPECT_GT(c.landing_targets, 30) << log;
  // The key is never printed.
  const std::string key_hex = read_text(key).substr(0, 64);
  EXPECT_EQ(log.find(key_hex), std::string::npos);
  EXPECT_EQ(l.output.find(key_hex), std::string::npos);
}

TEST(RealtimeSigning, AWrongKeyIsRefusedBothWaysNothingFliesAndBothSayWhy) {
  const Landing l = land("--fc-signing-key " + key_file("fc.key", 2) + " --signing-key " +
                         key_file("other.key", 3) + " --companion-wait-s 4");
  ASSERT_TRUE(l.summary.is_object()) << l.output;
  EXPECT_EQ(l.exit_code, 2) << l.output;
  // The FC refused the companion's frames: no HEARTBEAT, no LANDING_TARGET.
  EXPECT_NE(l.output.find("bad signature: another key?"), std::string::npos) << l.output;
  EXPECT_GT(l.summary["fc_parser"]["bad_signatures"].get<int>(), 0) << l.output;
  EXPECT_EQ(l.summary["landing_targets_in"], 0) << l.output;
  // The companion refused the FC's and said why.
  const std::string log = read_text(l.summary["companion"]["log"]);
  // "refused N frames with a bad signature: ..." ("1 frame" when the first
  // refusal is put into words before the next arrives, on a loaded machine).
  EXPECT_NE(log.find(" with a bad signature: signed with another key"), std::string::npos) << log;
  const CompanionSigning c = companion_signing(log);
  EXPECT_GT(c.bad_signatures, 0) << log;
  EXPECT_EQ(c.authenticated, 0) << log;
}

TEST(RealtimeSigning, AnUnsignedFcIsRefusedByASignedCompanion) {
  const Landing l = land("--signing-key " + key_file("mine.key", 4) + " --timeout-s 5");
  ASSERT_TRUE(l.summary.is_object()) << l.output;
  EXPECT_NE(l.exit_code, 0) << l.output;
  const std::string log = read_text(l.summary["companion"]["log"]);
  EXPECT_NE(log.find("unsigned frames: the flight controller does not sign"), std::string::npos)
      << log;
  const CompanionSigning c = companion_signing(log);
  EXPECT_GT(c.unsigned_refused, 100) << log;  // HEARTBEAT, ATTITUDE, ... all of them
  EXPECT_EQ(c.authenticated, 0) << log;
  EXPECT_EQ(c.unsigned_accepted, 0) << log;
}

TEST(RealtimeSigning, AcceptUnsignedLetsOnlyTheListedMessageThrough) {
  const Landing l = land("--signing-key " + key_file("mine2.key", 5) +
                         " --accept-unsigned HEARTBEAT --timeout-s 5");
  ASSERT_TRUE(l.summary.is_object()) << l.output;
  const std::string log = read_text(l.summary["companion"]["log"]);
  const CompanionSigning c = companion_signing(log);
  // HEARTBEAT at 1 Hz for ~5 s accepted; ATTITUDE, TIMESYNC, ... refused.
  EXPECT_GE(c.unsigned_accepted, 3) << log;
  EXPECT_LE(c.unsigned_accepted, 12) << log;
  EXPECT_GT(c.unsigned_refused, 100) << log;
  EXPECT_EQ(c.authenticated, 0) << log;
}

// Stock ArduCopter over the pty (--fc ardupilot): LAND flies ArduCopter's
// precision landing (hil/fc ac_precland.hpp: fused on arrival minus PLND_LAG,
// acquired after 2 s of updates), the FC identifies as a stock ArduPilot with
// every stream off and its PLND_* set as `perch-companion ardupilot-params`
// writes them. The companion must ask for its streams, hold its
// LANDING_TARGETs, and read the PLND_* values back over the pty.
TEST(RealtimeStockArduCopter, LandsOnThePadAndTheCompanionReadsItsPlndParameters) {
  // Hold 2.5 s: ArduCopter needs 2 s of LANDING_TARGETs before LAND. Bound
  // 3 cm: runs 0-2 land 0.7-1.1 cm off; the same flight with PLND_ENABLED=0
  // (a blind landing) 4.8 and 7.4 cm (hil/realtime/README.md).
  const Landing l = land("--fc ardupilot --tolerance-m 0.03", "--start-alt-m 2 --hold-s 2.5");
  ASSERT_TRUE(l.summary.is_object()) << l.output;
  EXPECT_EQ(l.summary["fc"], "ardupilot") << l.output;
  EXPECT_EQ(l.exit_code, 0) << l.output;
  EXPECT_EQ(l.summary["landed"], 1) << l.output;
  EXPECT_TRUE(l.summary["precision"].get<bool>()) << l.output;
  EXPECT_LT(l.summary["landing_error_m"]["max"].get<double>(), 0.03) << l.output;
  const auto& ac = l.summary["ardupilot_precland"];
  EXPECT_GE(ac["acquisitions"].get<int>(), 1) << l.output;
  EXPECT_EQ(ac["blind_lands"], 0) << l.output;
  EXPECT_GT(l.summary["fused"].get<int>(), 50) << l.output;
  // The companion's PLND_* check over the real pty: every value asked for and right.
  EXPECT_GE(l.summary["fc_parser"]["param_reads"].get<int>(), 11) << l.output;
  const std::string log = read_text(l.summary["companion"]["log"]);
  EXPECT_NE(log.find("PLND_* parameters: all 11 as perch needs them"), std::string::npos) << log;
  EXPECT_NE(log.find("hold 80 ms (PLND_LAG 0.081)"), std::string::npos) << log;
  // Each held LANDING_TARGET leaves at capture + 80 ms from the serial loop's
  // own poll timeout, not after the detection in progress (frame_worker.hpp):
  // release delay mean 0.7-1.1 ms over five runs; 1.9-3.2 ms when releases
  // waited for the next frame. The worst (2.7-10.5 ms now, 10-54 ms then)
  // is the machine's scheduling under load as much as ours: not asserted.
  const std::size_t at = log.rfind(" release +");
  ASSERT_NE(at, std::string::npos) << log;
  double mean_ms = -1, max_ms = -1;
  ASSERT_EQ(std::sscanf(log.c_str() + at, " release +%lf/%lf ms", &mean_ms, &max_ms), 2) << log;
  EXPECT_LT(mean_ms, 1.5) << log;
  std::printf("release delay mean %.2f ms, worst %.2f ms\n", mean_ms, max_ms);
}

TEST(RealtimeStockArduCopter, AWrongPlndValueOnTheFcIsNamedByTheCompanion) {
  // ArduPilot's default PLND_LAG and no land offset: the check names both
  // (a few seconds of link are enough; the flight is cut short).
  const Landing l = land("--fc ardupilot --param PLND_LAG=0.02 --param PLND_CAM_POS_X=0.05",
                         "--start-alt-m 2 --hold-s 2.5 --timeout-s 6");
  ASSERT_TRUE(l.summary.is_object()) << l.output;
  const std::string log = read_text(l.summary["companion"]["log"]);
  EXPECT_NE(log.find("PLND_LAG is 0.02 s on the flight controller, should be 0.081 s"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("PLND_CAM_POS_X is 0.05 m on the flight controller, should be 0 m"),
            std::string::npos)
      << log;
  EXPECT_EQ(log.find("PLND_* parameters: all"), std::string::npos) << log;
}

}  // namespace
}  // namespace perch::hil
