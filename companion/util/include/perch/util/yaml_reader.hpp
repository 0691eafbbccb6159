// SPDX-License-Identifier: BSD-3-Clause
// The one YAML reader of perch: typed, located reads from a yaml-cpp tree
// that record an Error (file, line, dotted key, problem) instead of
// throwing, with one rule for every input file:
//   - the file is at most max_bytes (kMaxYamlBytes by default) and nested
//     at most kMaxYamlDepth deep: larger input is refused before parsing;
//   - a key twice in one mapping is an error (yaml-cpp keeps both);
//   - a key the loader does not know is an error, with "did you mean" when
//     a known key is close;
//   - numbers are finite, and within the range the loader gives (physical
//     ranges: a 1e300 m tag or a 1e-9 m lane is refused, not flown);
//   - every message is "file:line: key: problem", at most kMaxErrors of them.
// Reads go on after an error so that one pass reports every problem.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "perch/util/expected.hpp"

namespace perch::util {

constexpr std::size_t kMaxYamlBytes = std::size_t{4} << 20;  // 4 MiB
constexpr int kMaxYamlDepth = 64;
constexpr std::size_t kMaxErrors = 100;  // then "N more errors not shown"

// Reads a whole regular file (or FIFO) of at most `max_bytes`; errors name
// the file and say why (missing, a folder, too large).
Expected<std::string> read_text_file(const std::string& path, std::size_t max_bytes);

// A value check: "" when fine, else the problem ("must be > 0, got -1").
template <class T>
using Check = std::function<std::string(T)>;

std::string show(double v);
std::string positive(double v);
std::string non_negative(double v);
// lo <= v <= hi, with the unit in the message ("m", "deg", "").
Check<double> within(double lo, double hi, std::string unit = "");
// lo < v <= hi (a strictly positive quantity with a physical upper bound).
Check<double> above(double lo, double hi, std::string unit = "");

// The closest of `known` to `key` when it is a likely typo, else "".
std::string closest_key(const std::string& key, const std::vector<std::string>& known);

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  // Parse text / the file itself. The top level must be a mapping. Returns
  // nullopt (with the error recorded) on a syntax error, size or depth over
  // the cap, a duplicate key, or a top level that is not a mapping.
  std::optional<YAML::Node> load_text(const std::string& text,
                                      std::size_t max_bytes = kMaxYamlBytes);
  std::optional<YAML::Node> load_file(std::size_t max_bytes = kMaxYamlBytes);

  void error(const YAML::Node& at, const std::string& key, const std::string& problem);
  void error_at_line(int line, const std::string& key, const std::string& problem);
  bool ok() const { return errors_.empty(); }
  const std::vector<Error>& errors() const { return errors_; }
  std::vector<Error>& errors() { return errors_; }
  // The first error (for loaders that return one Expected).
  Error first_error() const { return errors_.empty() ? Error{} : errors_.front(); }
  // Every error, one a line.
  std::string message() const;
  // Takes `other`'s errors (and its count of those not shown), their keys
  // prefixed (e.g. "vehicles[1].").
  void absorb(const YamlReader& other, const std::string& key_prefix);

  // Report keys of `map` not in `allowed` (with a "did you mean").
  void check_keys(const YAML::Node& map, const std::string& path,
                  std::initializer_list<const char*> allowed);
  void check_keys(const YAML::Node& map, const std::string& path,
                  const std::vector<std::string>& allowed);

  // map[key] as a mapping (or sequence). `required` reports its absence.
  bool section(const YAML::Node& map, const std::string& path, const char* key, YAML::Node& out,
               bool required);
  bool sequence(const YAML::Node& map, const std::string& path, const char* key, YAML::Node& out,
                bool required);

  // Read map[key] into out when present; `required` reports its absence.
  // T is float or double ("a number", must be finite) or int ("an integer").
  // `check` returns an empty string when the value is fine, else the problem.
  template <class T>
  bool scalar(const YAML::Node& map, const std::string& path, const char* key, T& out,
              bool required, const Check<T>& check = {});
  bool number(const YAML::Node& map, const std::string& path, const char* key, float& out,
              bool required, const Check<float>& check = {}) {
    return scalar(map, path, key, out, required, check);
  }
  bool real(const YAML::Node& map, const std::string& path, const char* key, double& out,
            bool required, const Check<double>& check = {}) {
    return scalar(map, path, key, out, required, check);
  }
  bool integer(const YAML::Node& map, const std::string& path, const char* key, int& out,
               bool required, const Check<int>& check = {}) {
    return scalar(map, path, key, out, required, check);
  }
  bool boolean(const YAML::Node& map, const std::string& path, const char* key, bool& out);
  bool text(const YAML::Node& map, const std::string& path, const char* key, std::string& out,
            bool required);
  // A fixed-length list of numbers; `each` checks every element.
  template <class T, std::size_t N>
  bool vector(const YAML::Node& map, const std::string& path, const char* key,
              std::array<T, N>& out, bool required, const Check<T>& each = {});
  // A list of numbers of length min_n..max_n.
  template <class T>
  bool list(const YAML::Node& map, const std::string& path, const char* key, std::vector<T>& out,
            bool required, std::size_t min_n, std::size_t max_n, const Check<T>& each = {});
  bool int_list(const YAML::Node& map, const std::string& path, const char* key,
                std::vector<int>& out, bool required) {
    return list(map, path, key, out, required, 1, 100000);
  }

  static std::string join(const std::string& path, const char* key);
  static int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

 private:
  template <class T>
  bool element(const YAML::Node& n, const std::string& where, T& out, const Check<T>& check);
  void check_tree(const YAML::Node& n, const std::string& path, int depth);

  std::string file_;
  std::vector<Error> errors_;
  std::size_t suppressed_ = 0;
};

template <class T, std::size_t N>
bool YamlReader::vector(const YAML::Node& map, const std::string& path, const char* key,
                        std::array<T, N>& out, bool required, const Check<T>& each) {
  const YAML::Node n = map.IsMap() ? map[key] : YAML::Node();
  const std::string where = join(path, key);
  if (!n) {
    if (required) error(map, where, "required key missing");
    return false;
  }
  if (!n.IsSequence() || n.size() != N) {
    error(n, where, "expected a list of " + std::to_string(N) + " numbers");
    return false;
  }
  std::array<T, N> v{};
  for (std::size_t i = 0; i < N; ++i) {
    if (!element(n[i], where + "[" + std::to_string(i) + "]", v[i], each)) return false;
  }
  out = v;
  return true;
}

template <class T>
bool YamlReader::list(const YAML::Node& map, const std::string& path, const char* key,
                      std::vector<T>& out, bool required, std::size_t min_n, std::size_t max_n,
                      const Check<T>& each) {
  const YAML::Node n = map.IsMap() ? map[key] : YAML::Node();
  const std::string where = join(path, key);
  if (!n) {
    if (required) error(map, where, "required key missing");
    return false;
  }
  if (!n.IsSequence() || n.size() < min_n || n.size() > max_n) {
    error(n, where,
          min_n == max_n ? "expected a list of " + std::to_string(min_n) + " values"
                         : "expected a list of " + std::to_string(min_n) + " to " +
                               std::to_string(max_n) + " values");
    return false;
  }
  std::vector<T> v(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!element(n[i], where + "[" + std::to_string(i) + "]", v[i], each)) return false;
  }
  out = std::move(v);
  return true;
}

}  // namespace perch::util
