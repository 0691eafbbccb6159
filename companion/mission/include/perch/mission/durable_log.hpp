// SPDX-License-Identifier: BSD-3-Clause
// The mission log on disk, so that a companion killed at any instant loses
// nothing it acted on and its restart flies exactly what is left.
//
// Writing (DurableLineFile): the file is opened O_APPEND; every complete
// line goes to the kernel in one write(2) the moment its '\n' is written, so
// a killed process leaves every record it finished, and at most the one it
// was writing torn (a prefix without its newline). flush() -- MissionLog
// calls it after every state-change record: transition, event (landed, left,
// registered, skipped), registration, summary -- also fsync(2)s, so those
// survive a power cut too. MissionSession writes the record before it
// returns the bytes that act on the change, so the log never lags the
// vehicle.
//
// Reading back (plan_resume): a last line without its newline is the torn
// record of a kill: reported, and dropped from the file before appending
// (prepare_resume) so that the next record starts on its own line. Any
// other line that is not a JSON object is an error naming its line.
// A location is finished when the log shows "left L", "skipped L" or
// "registered L" with its registration record; a location landed on but
// not left is flown again (its dwell is completed). The first unfinished
// location is where the restart begins.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <streambuf>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "perch/mission/config.hpp"

namespace perch::mission {

class DurableLineBuf : public std::streambuf {
 public:
  DurableLineBuf() = default;
  ~DurableLineBuf() override;
  DurableLineBuf(const DurableLineBuf&) = delete;
  DurableLineBuf& operator=(const DurableLineBuf&) = delete;

  // Opens (creating) `path` for appending; `truncate` empties it first.
  bool open(const std::string& path, bool truncate);
  void close();
  bool is_open() const { return fd_ >= 0; }
  std::uint64_t lines_written() const { return lines_; }
  std::uint64_t fsyncs() const { return fsyncs_; }
  // errno of the first failed write or fsync (0: none).
  int first_error() const { return error_; }

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;
  int sync() override;

 private:
  bool write_line();
  int fd_ = -1;
  std::string line_;
  std::uint64_t lines_ = 0, fsyncs_ = 0;
  int error_ = 0;
};

// An ostream over DurableLineBuf: what MissionLog is given.
class DurableLineFile : public std::ostream {
 public:
  DurableLineFile() : std::ostream(&buf_) {}
  bool open(const std::string& path, bool truncate) {
    clear();
    const bool ok = buf_.open(path, truncate);
    if (!ok) setstate(std::ios::failbit);
    return ok;
  }
  void close() { buf_.close(); }
  bool is_open() const { return buf_.is_open(); }
  const DurableLineBuf& buffer() const { return buf_; }

 private:
  DurableLineBuf buf_;
};

struct ResumePlan {
  int first_location = 0;      // index of the first unfinished location
  std::vector<char> finished;  // per location of the config: 1 = finished
  // Per location, how it finished: "landed" (left after landing),
  // "registered", "skipped", or "" when not finished. Handed to the resumed
  // Mission so that its summary tells the earlier locations' results.
  std::vector<std::string> finished_as;
  int lines = 0;                      // complete lines read
  std::uint64_t complete_bytes = 0;   // bytes up to the last newline (keep these)
  std::optional<std::string> torn;    // "line N: B bytes without a newline" (dropped)
  std::vector<std::string> warnings;  // e.g. a location finished after an unfinished one
};

// Pure: reads a previous log's text.
std::variant<ResumePlan, std::string> plan_resume(std::string_view log,
                                                  const MissionConfig& config);
// One line for the console, e.g. "resuming at location 2 of 2 (L2): 1 finished (L1)"
// or "all 2 locations finished in the previous log (L1, L2): nothing left to fly".
std::string describe(const ResumePlan& plan, const MissionConfig& config);

// Adapter: reads `path` (missing: nothing flown yet), plans, and cuts a torn
// last line off the file so appending starts on a fresh line. Errors name
// the file and line.
std::variant<ResumePlan, std::string> prepare_resume(const std::string& path,
                                                     const MissionConfig& config);

}  // namespace perch::mission
