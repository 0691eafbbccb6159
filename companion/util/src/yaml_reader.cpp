// SPDX-License-Identifier: BSD-3-Clause
#include "perch/util/yaml_reader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <type_traits>

namespace perch::util {

Expected<std::string> read_text_file(const std::string& path, std::size_t max_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return make_error(path, 0, "", std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) {
    ::close(fd);
    return make_error(path, 0, "", "cannot read: not a file");
  }
  if (S_ISREG(st.st_mode) && static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    ::close(fd);
    return make_error(path, 0, "",
                      std::to_string(st.st_size) + " bytes: larger than the limit of " +
                          std::to_string(max_bytes) + " bytes for an input file");
  }
  // A FIFO or device: read, but never more than the cap (and never block
  // forever on an empty FIFO: O_NONBLOCK, then blocking reads).
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      return make_error(path, 0, "", "cannot read: " + why);
    }
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) {
      ::close(fd);
      return make_error(
          path, 0, "",
          "larger than the limit of " + std::to_string(max_bytes) + " bytes for an input file");
    }
  }
  ::close(fd);
  return text;
}

std::string show(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string positive(double v) {
  return v > 0.0 ? "" : "must be > 0, got " + show(v);
}

std::string non_negative(double v) {
  return v >= 0.0 ? "" : "must be >= 0, got " + show(v);
}

Check<double> within(double lo, double hi, std::string unit) {
  return [lo, hi, unit](double v) -> std::string {
    if (v >= lo && v <= hi) return "";
    const std::string u = unit.empty() ? "" : " " + unit;
    return "must be within [" + show(lo) + ", " + show(hi) + "]" + u + ", got " + show(v);
  };
}

Check<double> above(double lo, double hi, std::string unit) {
  return [lo, hi, unit](double v) -> std::string {
    if (v > lo && v <= hi) return "";
    const std::string u = unit.empty() ? "" : " " + unit;
    return "must be > " + show(lo) + " and <= " + show(hi) + u + ", got " + show(v);
  };
}

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string closest_key(const std::string& key, const std::vector<std::string>& known) {
  if (key.size() > 64) return "";
  std::string best;
  std::size_t best_d = 0;
  for (const std::string& k : known) {
    const std::size_t d = edit_distance(key, k);
    if (best.empty() || d < best_d) {
      best = k;
      best_d = d;
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, key.size() / 3);
  return !best.empty() && best_d <= limit ? best : "";
}

std::string YamlReader::join(const std::string& path, const char* key) {
  return path.empty() ? std::string(key) : path + "." + key;
}

void YamlReader::error(const YAML::Node& at, const std::string& key, const std::string& problem) {
  error_at_line(at ? line_of(at) : 0, key, problem);
}

void YamlReader::error_at_line(int line, const std::string& key, const std::string& problem) {
  // A file with a systematic mistake (one pad for 5000 locations) gets the
  // first kMaxErrors errors and a count, not millions of lines.
  if (errors_.size() < kMaxErrors) {
    errors_.push_back(Error{file_, line, key, problem});
    return;
  }
  ++suppressed_;
  if (errors_.size() == kMaxErrors) errors_.push_back(Error{file_, 0, "", ""});
  errors_.back().problem = std::to_string(suppressed_) + " more errors not shown";
}

void YamlReader::absorb(const YamlReader& other, const std::string& key_prefix) {
  const std::size_t shown = std::min(other.errors_.size(), kMaxErrors);
  for (std::size_t i = 0; i < shown; ++i) {
    const Error& e = other.errors_[i];
    error_at_line(e.line, e.key.empty() ? e.key : key_prefix + e.key, e.problem);
  }
  for (std::size_t i = 0; i < other.suppressed_; ++i)
    error_at_line(0, "", "");
}

std::string YamlReader::message() const {
  std::string s;
  for (const Error& e : errors_)
    s += (s.empty() ? "" : "\n") + e.message();
  return s;
}

// Duplicate keys and depth, everywhere in the tree. Iterating a yaml-cpp
// map yields every pair, duplicates included (lookups see only the first).
void YamlReader::check_tree(const YAML::Node& n, const std::string& path, int depth) {
  if (depth > kMaxYamlDepth) {
    error(n, path, "nested deeper than " + std::to_string(kMaxYamlDepth) + " levels");
    return;
  }
  if (n.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : n) {
      const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "(a non-scalar key)";
      if (!seen.insert(k).second)
        error(kv.first, join(path, k.c_str()), "duplicate key (each key once per mapping)");
      check_tree(kv.second, join(path, k.c_str()), depth + 1);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i)
      check_tree(n[i], path + "[" + std::to_string(i) + "]", depth + 1);
  }
}

std::optional<YAML::Node> YamlReader::load_text(const std::string& text, std::size_t max_bytes) {
  if (text.size() > max_bytes) {
    error_at_line(0, "",
                  std::to_string(text.size()) + " bytes: larger than the limit of " +
                      std::to_string(max_bytes) + " bytes for an input file");
    return std::nullopt;
  }
  // yaml-cpp recurses per nesting level while parsing: refuse deep flow
  // nesting ("[[[[...") before it sees it.
  int depth = 0, max_depth = 0;
  for (char c : text) {
    if (c == '[' || c == '{') max_depth = std::max(max_depth, ++depth);
    if ((c == ']' || c == '}') && depth > 0) --depth;
  }
  if (max_depth > kMaxYamlDepth) {
    error_at_line(0, "", "nested deeper than " + std::to_string(kMaxYamlDepth) + " levels");
    return std::nullopt;
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    error_at_line(e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "not valid YAML: " + e.msg);
    return std::nullopt;
  }
  if (!root.IsMap()) {
    error_at_line(0, "", "expected a mapping at the top level");
    return std::nullopt;
  }
  const std::size_t before = errors_.size();
  check_tree(root, "", 0);
  if (errors_.size() != before) return std::nullopt;
  return root;
}

std::optional<YAML::Node> YamlReader::load_file(std::size_t max_bytes) {
  auto text = read_text_file(file_, max_bytes);
  if (!text) {
    errors_.push_back(text.error_detail());
    return std::nullopt;
  }
  return load_text(*text, max_bytes);
}

void YamlReader::check_keys(const YAML::Node& map, const std::string& path,
                            std::initializer_list<const char*> allowed) {
  check_keys(map, path, std::vector<std::string>(allowed.begin(), allowed.end()));
}

void YamlReader::check_keys(const YAML::Node& map, const std::string& path,
                            const std::vector<std::string>& allowed) {
  if (!map.IsMap()) return;
  for (const auto& kv : map) {
    // A flow list or map used as a key is not a name anyone meant.
    if (!kv.first.IsScalar()) {
      error(kv.first, path, "a key must be a plain name");
      continue;
    }
    const std::string k = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
    const std::string near = closest_key(k, allowed);
    error(kv.first, join(path, k.c_str()),
          near.empty() ? "unknown key" : "unknown key (did you mean '" + near + "'?)");
  }
}

bool YamlReader::section(const YAML::Node& map, const std::string& path, const char* key,
                         YAML::Node& out, bool required) {
  const YAML::Node n = map.IsMap() ? map[key] : YAML::Node();
  const std::string where = join(path, key);
  if (!n) {
    if (required) error(map, where, "required key missing");
    return false;
  }
  if (!n.IsMap()) {
    error(n, where, "expected a mapping");
    return false;
  }
  out = n;
  return true;
}

bool YamlReader::sequence(const YAML::Node& map, const std::string& path, const char* key,
                          YAML::Node& out, bool required) {
  const YAML::Node n = map.IsMap() ? map[key] : YAML::Node();
  const std::string where = join(path, key);
  if (!n) {
    if (required) error(map, where, "required key missing");
    return false;
  }
  if (!n.IsSequence()) {
    error(n, where, "expected a list");
    return false;
  }
  out = n;
  return true;
}

template <class T>
bool YamlReader::element(const YAML::Node& n, const std::string& where, T& out,
                         const Check<T>& check) {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double> || std::is_same_v<T, int>);
  constexpr const char* kWhat = std::is_same_v<T, int> ? "an integer" : "a number";
  T v{};
  bool parsed = false;
  if (n.IsScalar()) {
    try {
      if constexpr (std::is_same_v<T, int>) {
        v = n.as<int>();
      } else {
        // Through double, so that 1e300 is "out of range" and not "not a
        // number" for a float.
        const double d = n.as<double>();
        if (!std::isfinite(d)) {
          error(n, where, "must be finite, got " + n.Scalar());
          return false;
        }
        if constexpr (std::is_same_v<T, float>) {
          if (std::abs(d) > 3.0e38) {
            error(n, where, "must be within +-3e38, got " + n.Scalar());
            return false;
          }
        }
        v = static_cast<T>(d);
      }
      parsed = true;
    } catch (const YAML::Exception&) {
    }
  }
  if (!parsed) {
    const std::string seen = n.IsScalar() ? "'" + n.Scalar() + "'" : "a list or mapping";
    error(n, where, std::string("expected ") + kWhat + ", got " + seen);
    return false;
  }
  if (check) {
    const std::string problem = check(v);
    if (!problem.empty()) {
      error(n, where, problem);
      return false;
    }
  }
  out = v;
  return true;
}

template bool YamlReader::element<float>(const YAML::Node&, const std::string&, float&,
                                         const Check<float>&);
template bool YamlReader::element<double>(const YAML::Node&, const std::string&, double&,
                                          const Check<double>&);
template bool YamlReader::element<int>(const YAML::Node&, const std::string&, int&,
                                       const Check<int>&);

template <class T>
bool YamlReader::scalar(const YAML::Node& map, const std::string& path, const char* key, T& out,
                        bool required, const Check<T>& check) {
  const YAML::Node n = map.IsMap() ? map[key] : YAML::Node();
  const std::string where = join(path, key);
  if (!n) {
    if (required) error(map, where, "required key missing");
    return false;
  }
  return element(n, where, out, check);
}

template bool YamlReader::scalar<float>(const YAML::Node&, const std::string&, const char*, float&,
                                        bool, const Check<float>&);
template bool YamlReader::scalar<double>(const YAML::Node&, const std::string&, const char*,
                                         double&, bool, const Check<double>&);
template bool YamlReader::scalar<int>(const YAML::Node&, const std::string&, const char*, int&,
                                      bool, const Check<int>&);

bool YamlReader::boolean(const YAML::Node& map, const std::string& path, const char* key,
                         bool& out) {
  const YAML::Node n = map.IsMap() ? map[key] : YAML::Node();
  if (!n) return false;
  bool v = false;
  if (n.IsScalar() && YAML::convert<bool>::decode(n, v)) {
    out = v;
    return true;
  }
  error(n, join(path, key),
        "expected true or false, got " + (n.IsScalar() ? "'" + n.Scalar() + "'" : "a list"));
  return false;
}

bool YamlReader::text(const YAML::Node& map, const std::string& path, const char* key,
                      std::string& out, bool required) {
  const YAML::Node n = map.IsMap() ? map[key] : YAML::Node();
  const std::string where = join(path, key);
  if (!n) {
    if (required) error(map, where, "required key missing");
    return false;
  }
  if (!n.IsScalar() || n.Scalar().empty()) {
    error(n, where, "expected a non-empty string");
    return false;
  }
  out = n.Scalar();
  return true;
}

}  // namespace perch::util
