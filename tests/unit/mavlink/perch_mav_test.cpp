// SPDX-License-Identifier: BSD-3-Clause
// perch-mav, the real program: encode | dump round trips, byte-exact output,
// error messages, counters, and reading from a real pseudo-terminal.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/stat.h>

#include "json_codec.hpp"
#include "perch/mavlink/reflection.hpp"
#include "signed_reference_frames.hpp"
#include "signing_key_file.hpp"
#include "support.hpp"

namespace perch::mav {
namespace {

using test::Bytes;

std::string bin_dir() {
  const char* dir = std::getenv("PERCH_BIN_DIR");
  return dir ? dir : "build/bin";
}

struct ProgramRun {
  int status = -1;
  std::string out;
  std::string err;
};

std::string read_file(const std::string& path) {
  std::string out;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return out;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof(buf), f)) > 0;)
    out.append(buf, n);
  std::fclose(f);
  return out;
}

// Runs perch-mav with args, input on stdin; captures stdout and stderr.
ProgramRun perch_mav(const std::string& args, const std::string& input) {
  char dir[] = "/tmp/perch-mav-test-XXXXXX";
  EXPECT_NE(::mkdtemp(dir), nullptr);
  const std::string d = dir;
  std::ofstream(d + "/in", std::ios::binary) << input;
  // timeout: a program that hangs fails its test (status 124) instead of
  // blocking the suite.
  const std::string cmd = "timeout 60 '" + bin_dir() + "/perch-mav' " + args + " <" + d + "/in >" +
                          d + "/out 2>" + d + "/err";
  ProgramRun r;
  const int raw = std::system(cmd.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_file(d + "/out");
  r.err = read_file(d + "/err");
  std::system(("rm -rf " + d).c_str());
  return r;
}

std::vector<Json> json_lines(const std::string& text) {
  std::vector<Json> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    out.push_back(Json::parse(line));
  return out;
}

template <size_t N>
std::string as_string(const uint8_t (&a)[N]) {
  return std::string(reinterpret_cast<const char*>(a), N);
}

TEST(PerchMav, EncodeThenDumpRoundTripsEveryMessage) {
  std::mt19937 rng(11);
  std::string input;
  std::vector<Json> sent;
  int seq = 0;
  for (int round = 0; round < 4; ++round) {
    for (const MessageFields& m : kMessageFields) {
      const MessageInfo* info = find_message_info(m.id);
      uint8_t payload[kMaxPayloadLength];
      for (size_t i = 0; i < info->max_length; ++i)
        payload[i] = static_cast<uint8_t>(rng());
      // Text fields: printable ASCII, so that they are valid UTF-8 strings.
      for (size_t f = 0; f < m.count; ++f) {
        if (m.fields[f].type != FieldType::kChar) continue;
        for (size_t k = 0; k < m.fields[f].array_length; ++k) {
          payload[m.fields[f].offset + k] = static_cast<uint8_t>('a' + rng() % 26);
        }
      }
      Json line = Json::object();
      line["seq"] = seq++ % 256;
      line["sys"] = 7;
      line["comp"] = 9;
      line["msg"] = m.name;
      line["fields"] = payload_to_json(m, payload);
      input += line.dump() + "\n";
      sent.push_back(line);
    }
  }
  const ProgramRun enc = perch_mav("encode", input);
  ASSERT_EQ(enc.status, 0) << enc.err;
  const ProgramRun dump = perch_mav("dump -", enc.out);
  ASSERT_EQ(dump.status, 0) << dump.err;
  const auto got = json_lines(dump.out);
  ASSERT_EQ(got.size(), sent.size());
  for (size_t i = 0; i < sent.size(); ++i)
    EXPECT_EQ(got[i], sent[i]) << "line " << i + 1;
  EXPECT_NE(dump.err.find(std::to_string(sent.size()) + " frames"), std::string::npos) << dump.err;
}

// kLandingTargetV2 of reference_frames_test.cpp, derived by hand.
constexpr uint8_t kLandingTargetV2[] = {
    0xFD, 0x3C, 0x00, 0x00, 0x2A, 0x01, 0xBF, 0x95, 0x00, 0x00, 0x40, 0x42, 0x0F, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0x3E, 0x00, 0x00, 0x00, 0xBF, 0x00, 0x00, 0x00, 0x40,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x00, 0x00, 0x00, 0x3F, 0x00,
    0x00, 0x80, 0xBE, 0x00, 0x00, 0x00, 0x40, 0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x02, 0x01, 0xC1, 0x2C};
constexpr uint8_t kHeartbeatV2[] = {0xFD, 0x09, 0x00, 0x00, 0x00, 0x01, 0x01,
                                    0x00, 0x00, 0x00, 0x04, 0x00, 0x00, 0x00,
                                    0x02, 0x03, 0x51, 0x04, 0x03, 0x7B, 0xAE};

TEST(PerchMav, EncodeWritesTheReferenceBytes) {
  const ProgramRun r =
      perch_mav("encode --sys 1 --comp 191",
                R"({"seq":42,"msg":"LANDING_TARGET","fields":{"time_usec":1000000,)"
                R"("angle_x":0.25,"angle_y":-0.5,"distance":2,"frame":12,"x":0.5,)"
                R"("y":-0.25,"z":2,"q":[1,0,0,0],"type":2,"position_valid":1}})"
                "\n");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, as_string(kLandingTargetV2));
}

TEST(PerchMav, DumpPrintsTheDocumentedLine) {
  const ProgramRun r = perch_mav("dump", as_string(kHeartbeatV2));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out,
            R"({"seq":0,"sys":1,"comp":1,"msg":"HEARTBEAT","fields":{"type":2,"autopilot":3,)"
            R"("base_mode":81,"custom_mode":4,"system_status":4,"mavlink_version":3}})"
            "\n");
}

TEST(PerchMav, DumpWritesNonFiniteFloatsAsNullAndEncodeReadsThemBack) {
  LandingTarget lt;
  lt.angle_x = std::numeric_limits<float>::quiet_NaN();
  lt.distance = 3.0F;
  Encoder encoder(1, 1);
  const Bytes frame = test::frame_of(lt, encoder);
  const ProgramRun r = perch_mav("dump", std::string(frame.begin(), frame.end()));
  ASSERT_EQ(r.status, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_TRUE(j["fields"]["angle_x"].is_null());
  EXPECT_EQ(j["fields"]["distance"], 3.0);
  const ProgramRun back = perch_mav("encode --sys 1 --comp 1", r.out);
  ASSERT_EQ(back.status, 0) << back.err;
  const auto frames = test::parse_all(Bytes(back.out.begin(), back.out.end()));
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_TRUE(std::isnan(decode<LandingTarget>(frames[0].frame)->angle_x));
}

TEST(PerchMav, DumpCountsBadAndUnknownFramesOnStderr) {
  std::string corrupted = as_string(kHeartbeatV2);
  corrupted[12] = static_cast<char>(corrupted[12] ^ 0x01);
  // A well-formed frame of message id 9999, which the XML does not define.
  const std::string unknown("\xFD\x01\x00\x00\x00\x01\x01\x0F\x27\x00\x05\x12\x34", 13);
  const ProgramRun r = perch_mav("dump -", corrupted + unknown + as_string(kHeartbeatV2));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json_lines(r.out).size(), 1U);
  EXPECT_NE(r.err.find("crc errors 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unknown ids 1"), std::string::npos) << r.err;
}

struct BadLine {
  const char* input;
  const char* expected_error;
};

TEST(PerchMav, EncodeErrorsNameTheLineAndTheField) {
  const std::string good = R"({"msg":"HEARTBEAT"})"
                           "\n";
  const BadLine cases[] = {
      {R"({"msg":"LANDING_TARGETS"})", "line 2: key 'msg': unknown message 'LANDING_TARGETS'"},
      {R"({"msg":"LANDING_TARGET","fields":{"angle":1}})",
       "line 2: field 'angle' of LANDING_TARGET: no such field"},
      {R"({"msg":"LANDING_TARGET","fields":{"frame":256}})",
       "line 2: field 'frame' of LANDING_TARGET: 256 is out of range for uint8_t"},
      {R"({"msg":"GLOBAL_POSITION_INT","fields":{"vx":-40000}})",
       "line 2: field 'vx' of GLOBAL_POSITION_INT: -40000 is out of range for int16_t"},
      {R"({"msg":"LANDING_TARGET","fields":{"x":"0.5"}})",
       "line 2: field 'x' of LANDING_TARGET: expected a number or null for float, got \"0.5\""},
      {R"({"msg":"COMMAND_LONG","fields":{"command":1.5}})",
       "line 2: field 'command' of COMMAND_LONG: expected an integer for uint16_t, got 1.5"},
      {R"({"msg":"LANDING_TARGET","fields":{"q":[1,0,0,0,0]}})",
       "line 2: field 'q' of LANDING_TARGET: array of 5 elements is longer than 4"},
      {R"({"msg":"STATUSTEXT","fields":{"text":1}})",
       "line 2: field 'text' of STATUSTEXT: expected a string for char[50], got 1"},
      {R"({"msg":"HEARTBEAT","sys":300})",
       "line 2: key 'sys': expected an integer 0..255, got 300"},
      {R"({"msg":"HEARTBEAT","colour":"red"})", "line 2: unknown key 'colour'"},
      {R"({"fields":{}})", "line 2: missing key 'msg'"},
      {R"({"msg":"HEARTBEAT")", "line 2: invalid JSON"},
      // Numbers beyond a double: nlohmann::json throws out_of_range for
      // them, which used to abort perch-mav.
      {R"({"msg":"LANDING_TARGET","fields":{"x":1e400}})",
       "line 2: field 'x': number out of range (beyond +-1.8e308, the range of a double)"},
      {R"({"msg":"LANDING_TARGET","fields":{"q":[1,-1e999]}})",
       "line 2: field 'q': number out of range"},
      {R"({"msg":"HEARTBEAT","seq":1e400})", "line 2: key 'seq': number out of range"},
      {R"([1e400])", "line 2: value: number out of range"},
      {R"({"msg":"LANDING_TARGET","fields":{"x":1e300}})",
       "line 2: field 'x' of LANDING_TARGET: 1e+300 is out of range for float"},
      {R"({"msg":"LANDING_TARGET","fields":{"q":[[[[1]]]]}})",
       "line 2: values nested more than 3 levels deep"},
      {R"({"msg":"LANDING_TARGET","fields":{"x":[1]}})",
       "line 2: field 'x' of LANDING_TARGET: expected a number or null for float, got [1]"},
  };
  for (const BadLine& c : cases) {
    const ProgramRun r = perch_mav("encode", good + c.input + "\n" + good);
    EXPECT_EQ(r.status, 1) << c.input;
    EXPECT_NE(r.err.find(std::string("perch-mav encode: ") + c.expected_error), std::string::npos)
        << "input: " << c.input << "\nstderr: " << r.err;
    // The line before the bad one was written, nothing after it.
    EXPECT_EQ(test::parse_all(Bytes(r.out.begin(), r.out.end())).size(), 1U) << c.input;
  }
}

TEST(PerchMav, EncodeSkipsBlankLinesAndCountsLinesFromOne) {
  const ProgramRun r = perch_mav("encode", "\n   \n{\"msg\":\"NOPE\"}\n");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("line 3:"), std::string::npos) << r.err;
}

TEST(PerchMav, DumpReadsFromASerialPseudoTerminal) {
  int master = -1;
  int slave = -1;
  char name[128] = {};
  ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
  termios tio{};
  ASSERT_EQ(::tcgetattr(slave, &tio), 0);
  ::cfmakeraw(&tio);
  ASSERT_EQ(::tcsetattr(slave, TCSANOW, &tio), 0);
  // The child must not inherit the master, or closing it would not hang up.
  ::fcntl(master, F_SETFD, FD_CLOEXEC);
  ::fcntl(slave, F_SETFD, FD_CLOEXEC);
  ::alarm(20);  // a hang fails the test instead of blocking the suite
  const std::string cmd = "'" + bin_dir() + "/perch-mav' dump --serial " + name + " --baud 921600";
  std::FILE* dump = ::popen(cmd.c_str(), "r");
  ASSERT_NE(dump, nullptr);
  Bytes stream;
  Encoder encoder(1, 1);
  for (int i = 0; i < 20; ++i) {
    LandingTarget lt;
    lt.time_usec = 1000U * static_cast<unsigned>(i);
    const Bytes f = test::frame_of(lt, encoder);
    stream.insert(stream.end(), f.begin(), f.end());
  }
  ASSERT_EQ(::write(master, stream.data(), stream.size()), static_cast<ssize_t>(stream.size()));
  char line[4096];
  for (int i = 0; i < 20; ++i) {
    ASSERT_NE(std::fgets(line, sizeof(line), dump), nullptr) << "frame " << i;
    const Json j = Json::parse(line);
    EXPECT_EQ(j["msg"], "LANDING_TARGET");
    EXPECT_EQ(j["fields"]["time_usec"], 1000 * i);
  }
  ::close(slave);
  ::close(master);  // hang-up: dump sees EIO, prints its counters and exits 0
  const int status = ::pclose(dump);
  ::alarm(0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
}

TEST(PerchMav, DumpRefusesAnEmptyDeviceOrFileNameInsteadOfReadingStdin) {
  const ProgramRun r = perch_mav("dump --serial '' --baud 9600", as_string(kHeartbeatV2));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("--serial needs a device path"), std::string::npos) << r.err;
  const ProgramRun f = perch_mav("dump ''", as_string(kHeartbeatV2));
  EXPECT_EQ(f.status, 2);
  EXPECT_EQ(f.out, "");
}

TEST(PerchMav, DumpNamesAMissingDevice) {
  const ProgramRun r = perch_mav("dump --serial /dev/does-not-exist --baud 115200", "");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("cannot open /dev/does-not-exist"), std::string::npos) << r.err;
}

TEST(PerchMav, EncodedHeartbeatCarriesTheProtocolVersion) {
  const ProgramRun r = perch_mav("encode", R"({"msg":"HEARTBEAT","fields":{"type":2}})"
                                           "\n");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto frames = test::parse_all(Bytes(r.out.begin(), r.out.end()));
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_EQ(decode<Heartbeat>(frames[0].frame)->mavlink_version, 3);
  // An explicit value is written as given (to test a receiver with it).
  const ProgramRun zero =
      perch_mav("encode", R"({"msg":"HEARTBEAT","fields":{"mavlink_version":0}})"
                          "\n");
  ASSERT_EQ(zero.status, 0) << zero.err;
  const auto z = test::parse_all(Bytes(zero.out.begin(), zero.out.end()));
  ASSERT_EQ(z.size(), 1U);
  EXPECT_EQ(decode<Heartbeat>(z[0].frame)->mavlink_version, 0);
}

TEST(PerchMav, EncodeRefusesAnOverlongLineAndTheDeepestNesting) {
  const std::string longline =
      R"({"msg":"HEARTBEAT","fields":{}, "x":")" + std::string(70000, 'a') + "\"}\n";
  const ProgramRun r = perch_mav("encode", longline);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("line 1: longer than 65536 bytes"), std::string::npos) << r.err;
  // Thirty thousand nested arrays: refused without recursing into them.
  const std::string deep = R"({"msg":"HEARTBEAT","fields":{"type":)" + std::string(30000, '[') +
                           std::string(30000, ']') + "}}\n";
  const ProgramRun d = perch_mav("encode", deep);
  EXPECT_EQ(d.status, 1);
  EXPECT_NE(d.err.find("line 1: values nested more than 3 levels deep"), std::string::npos)
      << d.err;
}

// A scratch directory removed at the end of a test.
struct TempDir {
  std::string path;
  TempDir() {
    char d[] = "/tmp/perch-mav-keys-XXXXXX";
    path = ::mkdtemp(d) ? d : "";
  }
  ~TempDir() { std::system(("rm -rf '" + path + "'").c_str()); }
  std::string file(const std::string& name, const std::string& text, mode_t mode = 0600) const {
    const std::string p = path + "/" + name;
    std::ofstream(p, std::ios::binary) << text;
    ::chmod(p.c_str(), mode);
    return p;
  }
};

std::string key_hex() {
  std::string out;
  char b[3];
  for (const uint8_t byte : test::kKey) {
    std::snprintf(b, sizeof b, "%02x", byte);
    out += b;
  }
  return out;
}

TEST(PerchMav, DumpRefusesAFifoInsteadOfBlocking) {
  TempDir dir;
  const std::string fifo = dir.path + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // `timeout` bounds the test if the old behaviour (blocking in open) came
  // back; 124 would be its status.
  const ProgramRun r = perch_mav("dump '" + fifo + "'", "");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(fifo + " is a FIFO; FILE must be a regular file"), std::string::npos)
      << r.err;
  const ProgramRun dev = perch_mav("dump /dev/zero", "");
  EXPECT_EQ(dev.status, 1);
  EXPECT_NE(dev.err.find("/dev/zero is a character device"), std::string::npos) << dev.err;
  const ProgramRun d = perch_mav("dump '" + dir.path + "'", "");
  EXPECT_EQ(d.status, 1);
  EXPECT_NE(d.err.find("is a directory"), std::string::npos) << d.err;
}

TEST(PerchMav, EncodeSignsWithTheKeyFileByteForByte) {
  TempDir dir;
  const std::string key = dir.file("key", "# test key\n" + key_hex() + "\n");
  const ProgramRun r = perch_mav(
      "encode --sys 1 --comp 1 --signing-key '" + key + "' --timestamp " +
          std::to_string(test::kT0),
      R"({"msg":"HEARTBEAT","fields":{"type":2,"autopilot":3,"base_mode":81,"custom_mode":4,)"
      R"("system_status":4}})"
      "\n");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, as_string(test::kSignedHeartbeat));
  EXPECT_EQ(r.err, "");
}

TEST(PerchMav, DumpVerifiesSignaturesAndCountsEveryRefusal) {
  TempDir dir;
  const std::string key = dir.file("key", key_hex() + "\n");
  LandingTarget lt;
  lt.z = 1.0F;
  Encoder encoder(1, 191);
  const Bytes unsigned_lt = test::frame_of(lt, encoder);
  const std::string stream = as_string(test::kSignedHeartbeat) + as_string(test::kForgedHeartbeat) +
                             as_string(test::kSignedHeartbeat) +  // replayed
                             std::string(unsigned_lt.begin(), unsigned_lt.end()) +
                             as_string(test::kSignedLandingTarget);
  const ProgramRun r = perch_mav("dump --signing-key '" + key + "'", stream);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 2U) << r.out;
  EXPECT_EQ(lines[0]["msg"], "HEARTBEAT");
  EXPECT_EQ(lines[1]["msg"], "LANDING_TARGET");
  for (const char* counter :
       {"bad signatures 1", "replayed timestamps 1", "unsigned refused 1", "signed 2"}) {
    EXPECT_NE(r.err.find(counter), std::string::npos) << counter << "\n" << r.err;
  }
  // The policy lets the unsigned LANDING_TARGET through, and, as in the
  // references, listed messages whose signature check fails (the forged
  // and the replayed heartbeat): all five, three unauthenticated.
  const ProgramRun listed =
      perch_mav("dump --signing-key '" + key + "' --unsigned HEARTBEAT,LANDING_TARGET", stream);
  ASSERT_EQ(listed.status, 0) << listed.err;
  EXPECT_EQ(json_lines(listed.out).size(), 5U) << listed.out;
  EXPECT_NE(listed.err.find("unsigned accepted 3"), std::string::npos) << listed.err;
  // A wrong key refuses every signed frame.
  const std::string other = dir.file("other", std::string(63, '1') + "2\n");
  const ProgramRun wrong = perch_mav("dump --signing-key '" + other + "'", stream);
  EXPECT_EQ(json_lines(wrong.out).size(), 0U);
  EXPECT_NE(wrong.err.find("bad signatures 4"), std::string::npos) << wrong.err;
  // A receiver whose clock is two minutes on refuses the old new streams.
  const ProgramRun late = perch_mav(
      "dump --signing-key '" + key + "' --timestamp " + std::to_string(test::kT0 + 12000000),
      stream);
  EXPECT_EQ(json_lines(late.out).size(), 0U);
  EXPECT_NE(late.err.find("old timestamps 3"), std::string::npos) << late.err;
}

TEST(PerchMav, EncodeThenDumpSignedRoundTrip) {
  TempDir dir;
  const std::string key = dir.file("key", key_hex());  // no final newline
  const ProgramRun enc = perch_mav("encode --signing-key '" + key + "' --link-id 7",
                                   "{\"msg\":\"HEARTBEAT\"}\n{\"msg\":\"TIMESYNC\"}\n");
  ASSERT_EQ(enc.status, 0) << enc.err;
  const auto frames = test::parse_all(Bytes(enc.out.begin(), enc.out.end()));
  ASSERT_EQ(frames.size(), 2U);
  EXPECT_TRUE(frames[0].frame.is_signed);
  EXPECT_EQ(frames[1].frame.link_id, 7);
  EXPECT_EQ(frames[1].frame.signature_timestamp, frames[0].frame.signature_timestamp + 1);
  // Starts from wall time: within a minute of now.
  const uint64_t now = signing_timestamp_now();
  EXPECT_LE(frames[0].frame.signature_timestamp, now);
  EXPECT_GT(frames[0].frame.signature_timestamp + kSigningNewStreamWindow, now);
  const ProgramRun dump = perch_mav("dump --signing-key '" + key + "' -", enc.out);
  EXPECT_EQ(json_lines(dump.out).size(), 2U) << dump.err;
}

struct BadKey {
  const char* name;
  std::string text;
  const char* problem;
};

TEST(PerchMav, KeyFileErrorsNameTheFileAndTheLineNeverTheKey) {
  TempDir dir;
  const std::string hex = key_hex();
  const BadKey cases[] = {
      {"short", "# comment\n" + hex.substr(1) + "\n",
       "line 2: expected 64 hexadecimal digits (a 32-byte key), got 63 characters"},
      {"nonhex", hex.substr(0, 10) + "g" + hex.substr(11),
       "line 1: character 11 is not a hexadecimal digit"},
      {"two", hex + "\n\n" + hex + "\n", "line 3: a second key line (the first is line 1)"},
      {"empty", "# nothing\n\n", "no key line (expected 64 hexadecimal digits)"},
      {"zeros", std::string(64, '0'), "line 1: the key is all zeros"},
      {"big", std::string(5000, '#'), "is larger than 4096 bytes"},
  };
  for (const BadKey& c : cases) {
    const std::string path = dir.file(c.name, c.text);
    const ProgramRun r = perch_mav("encode --signing-key '" + path + "'", "");
    EXPECT_EQ(r.status, 1) << c.name;
    EXPECT_NE(r.err.find("perch-mav encode: signing key file " + path + ": " + c.problem),
              std::string::npos)
        << c.name << ": " << r.err;
    EXPECT_EQ(r.err.find(hex.substr(12, 16)), std::string::npos) << "key printed: " << r.err;
  }
  const ProgramRun missing = perch_mav("dump --signing-key /nonexistent/key", "");
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("signing key file /nonexistent/key: cannot open: No such file"),
            std::string::npos)
      << missing.err;
  const std::string fifo = dir.path + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const ProgramRun f = perch_mav("encode --signing-key '" + fifo + "'", "");
  EXPECT_EQ(f.status, 1);
  EXPECT_NE(f.err.find("signing key file " + fifo + ": is a FIFO, not a regular file"),
            std::string::npos)
      << f.err;
  // Readable by others: loaded, with a warning naming the fix.
  const std::string open_key = dir.file("open", hex + "\n", 0644);
  const SigningKeyLoad load = load_signing_key_file(open_key);
  ASSERT_TRUE(load.ok()) << load.error;
  EXPECT_EQ(Bytes(load.key.bytes, load.key.bytes + 32), Bytes(test::kKey, test::kKey + 32));
  EXPECT_NE(load.warning.find("group or others may read it (mode 0644); chmod 600"),
            std::string::npos)
      << load.warning;
}

TEST(PerchMav, KeygenFromAPassphraseGivesMavproxysKeyAndNeverOverwrites) {
  TempDir dir;
  const std::string path = dir.path + "/key";
  const ProgramRun r =
      perch_mav("keygen --passphrase-stdin '" + path + "'", "perch signing test\n");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");  // the key goes to the file only
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600U);
  const SigningKeyLoad load = load_signing_key_file(path);
  ASSERT_TRUE(load.ok()) << load.error;
  EXPECT_TRUE(load.warning.empty());
  EXPECT_EQ(Bytes(load.key.bytes, load.key.bytes + 32), Bytes(test::kKey, test::kKey + 32));
  const ProgramRun again = perch_mav("keygen '" + path + "'", "");
  EXPECT_EQ(again.status, 1);
  EXPECT_NE(again.err.find("cannot create " + path + ": File exists"), std::string::npos)
      << again.err;
  // A random key: loads, and differs from another random key.
  ASSERT_EQ(perch_mav("keygen '" + dir.path + "/r1'", "").status, 0);
  ASSERT_EQ(perch_mav("keygen '" + dir.path + "/r2'", "").status, 0);
  const SigningKeyLoad r1 = load_signing_key_file(dir.path + "/r1");
  const SigningKeyLoad r2 = load_signing_key_file(dir.path + "/r2");
  ASSERT_TRUE(r1.ok() && r2.ok());
  EXPECT_NE(Bytes(r1.key.bytes, r1.key.bytes + 32), Bytes(r2.key.bytes, r2.key.bytes + 32));
}

TEST(PerchMav, SigningOptionsAreChecked) {
  EXPECT_EQ(perch_mav("encode --timestamp 5", "").status, 2);
  EXPECT_EQ(perch_mav("dump --unsigned HEARTBEAT", "").status, 2);
  EXPECT_EQ(perch_mav("encode --signing-key", "").status, 2);
  EXPECT_EQ(perch_mav("encode --link-id 256 --signing-key x", "").status, 2);
  TempDir dir;
  const std::string key = dir.file("key", key_hex());
  const ProgramRun r = perch_mav("dump --signing-key '" + key + "' --unsigned NOPE", "");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--unsigned: 'NOPE' is not a message name or id"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace perch::mav
