// SPDX-License-Identifier: BSD-3-Clause
#include "signing_key_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <optional>

#include "perch/mavlink/messages.hpp"
#include "perch/mavlink/sha256.hpp"

namespace perch::mav {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

const char* file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  return "not a regular file";
}

std::string trim(std::string_view s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const size_t e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

// Reads at most limit + 1 bytes of a regular file; "" or the problem.
std::string read_small_file(const std::string& path, size_t limit, std::string& text,
                            std::string& warning) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::string("cannot open: ") + std::strerror(errno);
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const std::string e = std::string("cannot stat: ") + std::strerror(errno);
    ::close(fd);
    return e;
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    return std::string("is ") + file_kind(st.st_mode) + ", not a regular file";
  }
  if ((st.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    warning = std::string("group or others may read it (mode ") + mode + "); chmod 600 " + path;
  }
  text.clear();
  char buf[1024];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string e = std::string("read error: ") + std::strerror(errno);
      ::close(fd);
      return e;
    }
    if (n == 0) break;
    text.append(buf, static_cast<size_t>(n));
    if (text.size() > limit) {
      ::close(fd);
      return "is larger than " + std::to_string(limit) + " bytes (a key file holds one line)";
    }
  }
  ::close(fd);
  return {};
}

}  // namespace

SigningKeyLoad load_signing_key_file(const std::string& path) {
  SigningKeyLoad out;
  const std::string where = "signing key file " + path + ": ";
  std::string text;
  if (std::string e = read_small_file(path, kMaxSigningKeyFileBytes, text, out.warning);
      !e.empty()) {
    out.error = where + e;
    out.warning.clear();
    return out;
  }
  if (!out.warning.empty()) out.warning = where + out.warning;
  size_t key_line = 0;
  size_t number = 0;
  for (size_t start = 0; start <= text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    ++number;
    const std::string line = trim(std::string_view(text).substr(start, end - start));
    start = end + 1;
    if (line.empty() || line[0] == '#') continue;
    const std::string at = where + "line " + std::to_string(number) + ": ";
    if (key_line != 0) {
      out.error = at + "a second key line (the first is line " + std::to_string(key_line) + ")";
      return out;
    }
    key_line = number;
    if (line.size() != 2 * kSigningKeyLength) {
      out.error = at + "expected 64 hexadecimal digits (a 32-byte key), got " +
                  std::to_string(line.size()) + " characters";
      return out;
    }
    for (size_t i = 0; i < line.size(); ++i) {
      if (hex_value(line[i]) < 0) {
        out.error = at + "character " + std::to_string(i + 1) + " is not a hexadecimal digit";
        return out;
      }
    }
    for (size_t i = 0; i < kSigningKeyLength; ++i) {
      out.key.bytes[i] =
          static_cast<uint8_t>(hex_value(line[2 * i]) * 16 + hex_value(line[2 * i + 1]));
    }
  }
  if (key_line == 0) {
    out.error = where + "no key line (expected 64 hexadecimal digits)";
    return out;
  }
  uint8_t any = 0;
  for (const uint8_t b : out.key.bytes)
    any = static_cast<uint8_t>(any | b);
  if (any == 0) out.error = where + "line " + std::to_string(key_line) + ": the key is all zeros";
  return out;
}

SigningKey signing_key_from_passphrase(std::string_view passphrase) {
  SigningKey key;
  sha256(reinterpret_cast<const uint8_t*>(passphrase.data()), passphrase.size(), key.bytes);
  return key;
}

std::string write_signing_key_file(const std::string& path, const SigningKey& key) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) return "cannot create " + path + ": " + std::strerror(errno);
  static const char kDigits[] = "0123456789abcdef";
  std::string text = "# MAVLink 2 signing key (perch-mav keygen); keep it secret\n";
  for (const uint8_t b : key.bytes) {
    text += kDigits[b >> 4];
    text += kDigits[b & 0xF];
  }
  text += '\n';
  const ssize_t n = ::write(fd, text.data(), text.size());
  const bool synced = ::fsync(fd) == 0;
  const bool closed = ::close(fd) == 0;
  if (n != static_cast<ssize_t>(text.size()) || !synced || !closed)
    return "cannot write " + path + ": " + std::strerror(errno);
  return {};
}

uint64_t signing_timestamp_now() {
  const auto since_epoch = std::chrono::system_clock::now().time_since_epoch();
  const auto us = std::chrono::duration_cast<std::chrono::microseconds>(since_epoch).count();
  return signing_timestamp_from_unix_us(us < 0 ? 0 : static_cast<uint64_t>(us));
}

namespace {

// The id of a message name of the table, of RADIO_STATUS / RADIO, or of a
// decimal id up to 2^24 - 1.
std::optional<uint32_t> unsigned_message_id(const std::string& word) {
  if (word == "RADIO_STATUS") return 109U;
  if (word == "RADIO") return 166U;
  for (size_t i = 0; i < kMessageTable.count; ++i) {
    if (word == kMessageTable.entries[i].name) return kMessageTable.entries[i].id;
  }
  if (word.empty() || word.size() > 8) return std::nullopt;
  uint32_t id = 0;
  for (const char c : word) {
    if (c < '0' || c > '9') return std::nullopt;
    id = id * 10 + static_cast<uint32_t>(c - '0');
  }
  if (id > 0xFFFFFF) return std::nullopt;
  return id;
}

}  // namespace

std::string accept_unsigned_list(std::string_view list, SigningConfig& config) {
  if (list.empty() || list == "refuse") return "";
  size_t start = 0;
  while (start <= list.size()) {
    size_t end = list.find(',', start);
    if (end == std::string_view::npos) end = list.size();
    const std::string word = trim(list.substr(start, end - start));
    start = end + 1;
    const std::optional<uint32_t> id = unsigned_message_id(word);
    if (!id) return "'" + word + "' is not a message name or id";
    if (!config.accept_unsigned(*id)) {
      return "more than " + std::to_string(SigningConfig::kMaxUnsignedIds) + " messages";
    }
  }
  return "";
}

}  // namespace perch::mav
