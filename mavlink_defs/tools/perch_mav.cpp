// SPDX-License-Identifier: BSD-3-Clause
// perch-mav: MAVLink frames to JSON lines and back, like pymavlink's
// mavlogdump, with MAVLink 2 signing.
//
//   perch-mav dump [FILE|-] [signing]          frames from a file or stdin
//   perch-mav dump --serial DEV --baud B [signing]
//   perch-mav encode [--sys N --comp N] [signing] [--link-id N]
//   perch-mav keygen [--passphrase-stdin] KEYFILE
//
// dump writes one JSON object per good frame on stdout and the parser's
// counters on stderr at the end (or on SIGINT/SIGTERM). encode stops at the
// first bad line with an error naming the line and the field; frames of
// the lines before it have been written. With --signing-key, encode signs
// every frame and dump prints only frames that pass the signing check.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "json_codec.hpp"
#include "perch/mavlink/messages.hpp"
#include "serial_source.hpp"
#include "signing_key_file.hpp"

namespace {

using perch::mav::Json;

volatile std::sig_atomic_t g_stop = 0;

void on_signal(int) {
  g_stop = 1;
}

int usage(const char* problem) {
  if (problem) std::fprintf(stderr, "perch-mav: %s\n", problem);
  std::fprintf(stderr,
               "usage: perch-mav dump [FILE|-] [SIGNING]\n"
               "       perch-mav dump --serial DEV --baud B [SIGNING]\n"
               "       perch-mav encode [--sys N] [--comp N] [SIGNING] [--link-id N]\n"
               "       perch-mav keygen [--passphrase-stdin] KEYFILE\n"
               "SIGNING: --signing-key KEYFILE [--unsigned refuse|NAME,...] [--timestamp now|T]\n"
               "  --unsigned    dump: unsigned frames refused (default) or accepted for the\n"
               "                listed messages (names or ids), e.g. HEARTBEAT,RADIO_STATUS\n"
               "  --timestamp   local signing timestamp to start from [10 us since 2015-01-01]\n"
               "                (default: encode and dump --serial: now; dump of a file or\n"
               "                stdin: 0, so that old recordings pass)\n");
  return 2;
}

bool parse_number(const char* text, long lo, long hi, long& out) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || v < lo || v > hi) return false;
  out = v;
  return true;
}

void print_stats(const perch::mav::ParserStats& s) {
  std::fprintf(stderr,
               "perch-mav dump: %u frames (v1 %u, v2 %u, signed %u, longer than known %u); "
               "rejected: crc errors %u, unknown ids %u, bad incompat flags %u, rescan rejects "
               "%u, bad signatures %u, replayed timestamps %u, old timestamps %u, signing "
               "streams full %u, unsigned refused %u; unsigned accepted %u; %llu of %llu bytes "
               "discarded\n",
               s.frames(), s.frames_v1, s.frames_v2, s.signed_frames, s.long_payloads, s.crc_errors,
               s.unknown_ids, s.bad_incompat_flags, s.rescan_rejects, s.bad_signatures,
               s.replayed_timestamps, s.old_timestamps, s.signing_streams_full, s.unsigned_refused,
               s.unsigned_accepted, static_cast<unsigned long long>(s.bytes_discarded),
               static_cast<unsigned long long>(s.bytes_in));
}

// The signing options shared by dump and encode.
struct SigningOptions {
  std::string key_file;
  std::string unsigned_list;  // "" or "refuse": refuse every unsigned frame
  std::optional<uint64_t> timestamp;
  long link_id = 0;
};

// Consumes a signing option at argv[i]; returns "" if argv[i] is none,
// "ok" if consumed, or the problem.
std::string take_signing_option(int argc, char** argv, int& i, SigningOptions& o) {
  const std::string a = argv[i];
  const bool has_value = i + 1 < argc;
  if (a == "--signing-key" || a == "--unsigned" || a == "--timestamp" || a == "--link-id") {
    if (!has_value) return a + " needs a value";
    const std::string v = argv[++i];
    if (a == "--signing-key") {
      o.key_file = v;
    } else if (a == "--unsigned") {
      o.unsigned_list = v;
    } else if (a == "--link-id") {
      if (!parse_number(v.c_str(), 0, 255, o.link_id)) return "--link-id needs a number 0..255";
    } else if (v == "now") {
      o.timestamp = perch::mav::signing_timestamp_now();
    } else {
      char* end = nullptr;
      errno = 0;
      const unsigned long long t = std::strtoull(v.c_str(), &end, 10);
      if (errno != 0 || end == v.c_str() || *end != '\0' || v[0] == '-' ||
          t > perch::mav::kSigningTimestampMax) {
        return "--timestamp needs 'now' or a number 0..2^48-1 (10 us units since 2015-01-01)";
      }
      o.timestamp = t;
    }
    return "ok";
  }
  return "";
}

// Builds the signing configuration; prints the problem and returns false.
bool make_signing_config(const char* command, const SigningOptions& o,
                         perch::mav::SigningConfig& config) {
  const perch::mav::SigningKeyLoad load = perch::mav::load_signing_key_file(o.key_file);
  if (!load.ok()) {
    std::fprintf(stderr, "perch-mav %s: %s\n", command, load.error.c_str());
    return false;
  }
  if (!load.warning.empty())
    std::fprintf(stderr, "perch-mav %s: warning: %s\n", command, load.warning.c_str());
  config.key = load.key;
  config.link_id = static_cast<uint8_t>(o.link_id);
  const std::string problem = perch::mav::accept_unsigned_list(o.unsigned_list, config);
  if (!problem.empty()) {
    std::fprintf(stderr, "perch-mav %s: --unsigned: %s\n", command, problem.c_str());
    return false;
  }
  return true;
}

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  return "not a regular file";
}

// Opens FILE for dump: regular files only, without blocking on a FIFO.
int open_dump_file(const std::string& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    std::fprintf(stderr, "perch-mav dump: cannot open %s: %s\n", file.c_str(),
                 std::strerror(errno));
    return -1;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    std::fprintf(stderr,
                 "perch-mav dump: %s is %s; FILE must be a regular file (read a pipe or FIFO "
                 "from stdin: perch-mav dump - < %s; a serial port with --serial)\n",
                 file.c_str(), kind_of(st.st_mode), file.c_str());
    ::close(fd);
    return -1;
  }
  // Regular files never block: back to blocking reads.
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return fd;
}

int dump(int argc, char** argv) {
  std::string file = "-";
  std::string serial;
  long baud = 0;
  SigningOptions so;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    const std::string taken = take_signing_option(argc, argv, i, so);
    if (taken == "ok") continue;
    if (!taken.empty()) return usage(taken.c_str());
    if (a == "--link-id") return usage("--link-id is an encode option");
    if (a == "--serial" && i + 1 < argc) {
      serial = argv[++i];
      // An empty device name must not fall back to stdin.
      if (serial.empty()) return usage("--serial needs a device path, got ''");
    } else if (a == "--baud" && i + 1 < argc) {
      if (!parse_number(argv[++i], 1, 100000000, baud))
        return usage("--baud needs a positive number");
    } else if (a.size() > 1 && a[0] == '-' && a != "-") {
      return usage(("unknown option " + a).c_str());
    } else {
      if (a.empty()) return usage("FILE is empty (use - for stdin)");
      file = a;
    }
  }
  if (so.key_file.empty() && (!so.unsigned_list.empty() || so.timestamp))
    return usage("--unsigned and --timestamp need --signing-key");
  std::optional<perch::mav::Signing> signing;
  if (!so.key_file.empty()) {
    perch::mav::SigningConfig config;
    config.sign_outgoing = false;
    if (!make_signing_config("dump", so, config)) return 1;
    // A recording (a file, a pipe) may be old: its first timestamps must
    // not count as "more than a minute behind" unless asked for. A serial
    // port is a live link: local time is the wall clock.
    const uint64_t start =
        so.timestamp.value_or(serial.empty() ? 0 : perch::mav::signing_timestamp_now());
    signing.emplace(config, start);
  }
  int fd = STDIN_FILENO;
  if (!serial.empty()) {
    if (baud == 0) return usage("--serial needs --baud");
    const auto opened = perch::mav::open_serial(serial, baud);
    if (!opened.error.empty()) {
      std::fprintf(stderr, "perch-mav dump: %s\n", opened.error.c_str());
      return 1;
    }
    fd = opened.fd;
  } else if (file != "-") {
    fd = open_dump_file(file);
    if (fd < 0) return 1;
  }
  struct sigaction sa {};
  sa.sa_handler = on_signal;  // no SA_RESTART: read() returns EINTR
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  perch::mav::Parser parser;
  if (signing) parser.set_signing(&*signing);
  std::vector<uint8_t> buf(4096);
  std::string out;
  int status = 0;
  while (!g_stop) {
    const ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno != EIO) {  // EIO: the other end of a pty went away
        std::fprintf(stderr, "perch-mav dump: read error: %s\n", std::strerror(errno));
        status = 1;
      }
      break;
    }
    out.clear();
    parser.feed(buf.data(), static_cast<size_t>(n), [&](const perch::mav::Frame& frame) {
      out += perch::mav::frame_to_json(frame).dump(-1, ' ', false, Json::error_handler_t::replace);
      out += '\n';
    });
    if (!out.empty() && std::fwrite(out.data(), 1, out.size(), stdout) != out.size()) break;
    std::fflush(stdout);
  }
  print_stats(parser.stats());
  return status;
}

// Reads one line of at most limit bytes (without the newline). Returns
// false at the end of input; sets too_long (and skips the rest of that
// line) if it is longer.
bool read_line(std::istream& in, std::string& line, size_t limit, bool& too_long) {
  line.clear();
  too_long = false;
  std::streambuf* sb = in.rdbuf();
  for (;;) {
    const int c = sb->sbumpc();
    if (c == std::char_traits<char>::eof()) return !line.empty() || too_long;
    if (c == '\n') return true;
    if (line.size() < limit) {
      line.push_back(static_cast<char>(c));
    } else {
      too_long = true;
    }
  }
}

int encode(int argc, char** argv) {
  long sys = 255;
  long comp = 190;  // MAV_COMP_ID_MISSIONPLANNER: a ground tool by default
  SigningOptions so;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    const std::string taken = take_signing_option(argc, argv, i, so);
    if (taken == "ok") continue;
    if (!taken.empty()) return usage(taken.c_str());
    if ((a == "--sys" || a == "--comp") && i + 1 < argc) {
      if (!parse_number(argv[++i], 0, 255, a == "--sys" ? sys : comp)) {
        return usage((a + " needs a number 0..255").c_str());
      }
    } else {
      return usage(("unknown argument " + a).c_str());
    }
  }
  if (!so.unsigned_list.empty()) return usage("--unsigned is a dump option");
  if (so.key_file.empty() && (so.timestamp || so.link_id != 0))
    return usage("--timestamp and --link-id need --signing-key");
  std::optional<perch::mav::Signing> signing;
  if (!so.key_file.empty()) {
    perch::mav::SigningConfig config;
    if (!make_signing_config("encode", so, config)) return 1;
    signing.emplace(config, so.timestamp.value_or(perch::mav::signing_timestamp_now()));
  }
  perch::mav::Encoder encoder(static_cast<uint8_t>(sys), static_cast<uint8_t>(comp));
  std::string line;
  uint8_t frame[perch::mav::kMaxFrameLength];
  bool too_long = false;
  for (long number = 1; read_line(std::cin, line, perch::mav::kMaxEncodeLineBytes, too_long);
       ++number) {
    if (too_long) {
      std::fflush(stdout);
      std::fprintf(stderr, "perch-mav encode: line %ld: longer than %zu bytes\n", number,
                   perch::mav::kMaxEncodeLineBytes);
      return 1;
    }
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    perch::mav::EncodeRequest req;
    if (auto err = perch::mav::parse_encode_line(line, req)) {
      std::fflush(stdout);
      std::fprintf(stderr, "perch-mav encode: line %ld: %s\n", number, err->c_str());
      return 1;
    }
    if (req.seq) encoder.set_sequence(*req.seq);
    const perch::mav::FrameHeader header{encoder.sequence(), req.sys.value_or(encoder.system_id()),
                                         req.comp.value_or(encoder.component_id()), req.info->id};
    const size_t n =
        perch::mav::encode_frame(header, req.info->crc_extra, req.payload, req.info->max_length,
                                 frame, sizeof(frame), signing ? &*signing : nullptr);
    encoder.set_sequence(static_cast<uint8_t>(header.sequence + 1));
    if (std::fwrite(frame, 1, n, stdout) != n) {
      std::fprintf(stderr, "perch-mav encode: write error: %s\n", std::strerror(errno));
      return 1;
    }
  }
  return std::fflush(stdout) == 0 ? 0 : 1;
}

int keygen(int argc, char** argv) {
  bool from_passphrase = false;
  std::string path;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--passphrase-stdin") {
      from_passphrase = true;
    } else if (a.size() > 1 && a[0] == '-') {
      return usage(("unknown option " + a).c_str());
    } else if (path.empty()) {
      path = a;
    } else {
      return usage("keygen takes one KEYFILE");
    }
  }
  if (path.empty()) return usage("keygen needs a KEYFILE to create");
  perch::mav::SigningKey key;
  if (from_passphrase) {
    // The first line of stdin, without its line end: MAVProxy hashes the
    // passphrase as typed.
    std::string passphrase;
    std::getline(std::cin, passphrase);
    if (!passphrase.empty() && passphrase.back() == '\r') passphrase.pop_back();
    if (passphrase.empty()) {
      std::fprintf(stderr, "perch-mav keygen: empty passphrase on stdin\n");
      return 1;
    }
    key = perch::mav::signing_key_from_passphrase(passphrase);
  } else {
    const int fd = ::open("/dev/urandom", O_RDONLY | O_CLOEXEC);
    const bool ok = fd >= 0 && ::read(fd, key.bytes, sizeof key.bytes) ==
                                   static_cast<ssize_t>(sizeof key.bytes);
    if (fd >= 0) ::close(fd);
    if (!ok) {
      std::fprintf(stderr, "perch-mav keygen: cannot read /dev/urandom: %s\n",
                   std::strerror(errno));
      return 1;
    }
  }
  const std::string error = perch::mav::write_signing_key_file(path, key);
  if (!error.empty()) {
    std::fprintf(stderr, "perch-mav keygen: %s\n", error.c_str());
    return 1;
  }
  std::fprintf(stderr, "perch-mav keygen: wrote %s (mode 0600)\n", path.c_str());
  return 0;
}

int run(int argc, char** argv) {
  if (argc < 2) return usage(nullptr);
  const std::string command = argv[1];
  if (command == "dump") return dump(argc - 2, argv + 2);
  if (command == "encode") return encode(argc - 2, argv + 2);
  if (command == "keygen") return keygen(argc - 2, argv + 2);
  if (command == "--help" || command == "-h") {
    usage(nullptr);
    return 0;
  }
  return usage(("unknown command " + command).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  // Every expected problem is reported where it happens; this is the last
  // line against an unexpected exception (e.g. out of memory) aborting.
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "perch-mav: internal error: %s\n", e.what());
    return 1;
  }
}
