// SPDX-License-Identifier: BSD-3-Clause
#include "perch/mission/durable_log.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>

namespace perch::mission {

DurableLineBuf::~DurableLineBuf() {
  close();
}

bool DurableLineBuf::open(const std::string& path, bool truncate) {
  close();
  const int flags = O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (truncate ? O_TRUNC : 0);
  fd_ = ::open(path.c_str(), flags, 0644);
  error_ = fd_ < 0 ? errno : 0;
  return fd_ >= 0;
}

void DurableLineBuf::close() {
  if (fd_ < 0) return;
  if (!line_.empty()) write_line();  // a last line without newline: as it is
  sync();
  ::close(fd_);
  fd_ = -1;
}

// One write(2) for the whole line; a short write (disk full, signal) is
// completed by further writes, and an error is kept for the caller.
bool DurableLineBuf::write_line() {
  std::size_t done = 0;
  while (done < line_.size()) {
    const ssize_t n = ::write(fd_, line_.data() + done, line_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (error_ == 0) error_ = n < 0 ? errno : EIO;
      line_.clear();
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  line_.clear();
  ++lines_;
  return true;
}

DurableLineBuf::int_type DurableLineBuf::overflow(int_type c) {
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  const char ch = traits_type::to_char_type(c);
  return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
}

std::streamsize DurableLineBuf::xsputn(const char* s, std::streamsize n) {
  if (fd_ < 0) return 0;
  for (std::streamsize i = 0; i < n; ++i) {
    line_.push_back(s[i]);
    if (s[i] == '\n' && !write_line()) return 0;
  }
  return n;
}

int DurableLineBuf::sync() {
  if (fd_ < 0) return -1;
  if (::fsync(fd_) != 0) {
    if (error_ == 0) error_ = errno;
    return -1;
  }
  ++fsyncs_;
  return 0;
}

namespace {

bool starts_with(const std::string& s, std::string_view prefix) {
  return s.size() >= prefix.size() && std::string_view(s).substr(0, prefix.size()) == prefix;
}

int index_of(const MissionConfig& c, std::string_view name) {
  for (std::size_t i = 0; i < c.locations.size(); ++i)
    if (c.locations[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string names(const MissionConfig& c, const std::vector<char>& finished, bool want) {
  std::string out;
  for (std::size_t i = 0; i < c.locations.size() && i < finished.size(); ++i) {
    if ((finished[i] != 0) != want) continue;
    out += (out.empty() ? "" : ", ") + c.locations[i].name;
  }
  return out;
}

std::string string_field(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j.at(key).is_string() ? j.at(key).get<std::string>() : std::string();
}

}  // namespace

std::variant<ResumePlan, std::string> plan_resume(std::string_view log,
                                                  const MissionConfig& config) {
  ResumePlan plan;
  const std::size_t n = config.locations.size();
  plan.finished = std::vector<char>(n, 0);
  plan.finished_as = std::vector<std::string>(n);
  std::vector<char> registered_event(n, 0), registration_record(n, 0);
  std::size_t pos = 0;
  while (pos < log.size()) {
    const std::size_t nl = log.find('\n', pos);
    const bool complete = nl != std::string_view::npos;
    const std::string_view line = log.substr(pos, complete ? nl - pos : std::string_view::npos);
    const int line_no = plan.lines + 1;
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (!complete) {
      // The record a kill cut short. A whole object that only lacks its
      // newline is kept (the newline is added before appending).
      if (!j.is_object()) {
        plan.torn = "line " + std::to_string(line_no) + ": " + std::to_string(line.size()) +
                    " bytes without a newline (cut short by a kill)";
        break;
      }
      plan.complete_bytes = log.size();
    } else {
      plan.complete_bytes = nl + 1;
    }
    ++plan.lines;
    pos = complete ? nl + 1 : log.size();
    if (line.empty()) continue;
    if (!j.is_object()) return "line " + std::to_string(line_no) + ": not a JSON object";
    const std::string type = string_field(j, "type");
    if (type == "registration") {
      const int k = index_of(config, string_field(j, "location"));
      if (k >= 0) registration_record[static_cast<std::size_t>(k)] = 1;
      continue;
    }
    if (type != "event") continue;
    const std::string event = string_field(j, "event");
    for (const char* verb : {"left ", "registered ", "skipped "}) {
      if (!starts_with(event, verb)) continue;
      const int k = index_of(config, std::string_view(event).substr(std::strlen(verb)));
      if (k < 0) continue;
      if (std::strcmp(verb, "registered ") == 0) {
        registered_event[static_cast<std::size_t>(k)] = 1;
      } else {
        plan.finished[static_cast<std::size_t>(k)] = 1;
        if (plan.finished_as[static_cast<std::size_t>(k)].empty())
          plan.finished_as[static_cast<std::size_t>(k)] =
              std::strcmp(verb, "left ") == 0 ? "landed" : "skipped";
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!registered_event[k]) continue;
    if (registration_record[k]) {
      plan.finished[k] = 1;
      plan.finished_as[k] = "registered";  // also when it was left afterwards
    } else if (!plan.finished[k]) {
      plan.warnings.push_back(config.locations[k].name +
                              ": registered, but its registration record is not in the log: "
                              "flown again");
    }
  }
  while (plan.first_location < static_cast<int>(n) &&
         plan.finished[static_cast<std::size_t>(plan.first_location)])
    ++plan.first_location;
  for (std::size_t k = static_cast<std::size_t>(plan.first_location) + 1; k < n; ++k) {
    if (plan.finished[k])
      plan.warnings.push_back(config.locations[k].name + ": finished after " +
                              config.locations[static_cast<std::size_t>(plan.first_location)].name +
                              ", which is not: flown again");
  }
  return plan;
}

std::string describe(const ResumePlan& plan, const MissionConfig& config) {
  const std::size_t n = config.locations.size();
  std::string out;
  if (plan.first_location >= static_cast<int>(n)) {
    out = "all " + std::to_string(n) + " locations finished in the previous log (" +
          names(config, plan.finished, true) + "): nothing left to fly";
  } else {
    const std::vector<char> before(plan.finished.begin(),
                                   plan.finished.begin() + plan.first_location);
    out = "resuming at location " + std::to_string(plan.first_location + 1) + " of " +
          std::to_string(n) + " (" +
          config.locations[static_cast<std::size_t>(plan.first_location)].name + ")";
    out += plan.first_location == 0 ? ": none finished"
                                    : ": " + std::to_string(plan.first_location) + " finished (" +
                                          names(config, before, true) + ")";
  }
  if (plan.torn) out += "; " + *plan.torn + ": dropped";
  for (const std::string& w : plan.warnings)
    out += "; " + w;
  return out;
}

std::variant<ResumePlan, std::string> prepare_resume(const std::string& path,
                                                     const MissionConfig& config) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) return plan_resume("", config);  // nothing flown yet
    return path + ": " + std::strerror(errno);
  }
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t r = ::read(fd, buf, sizeof buf);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      return path + ": " + why;
    }
    if (r == 0) break;
    text.append(buf, static_cast<std::size_t>(r));
  }
  auto plan = plan_resume(text, config);
  if (auto* p = std::get_if<ResumePlan>(&plan)) {
    bool ok = true;
    if (p->complete_bytes < text.size()) {  // a torn last line: cut it off
      ok = ::ftruncate(fd, static_cast<off_t>(p->complete_bytes)) == 0;
    } else if (!text.empty() && text.back() != '\n') {  // a whole last record: end its line
      ok = ::lseek(fd, 0, SEEK_END) >= 0 && ::write(fd, "\n", 1) == 1;
    }
    ok = ok && ::fsync(fd) == 0;
    if (!ok) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      return path + ": cannot repair the last line: " + why;
    }
  } else {
    plan = path + ": " + std::get<std::string>(plan);
  }
  ::close(fd);
  return plan;
}

}  // namespace perch::mission
