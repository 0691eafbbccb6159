// Internal: typed, checked reads from a yaml-cpp tree that record a
// ConfigError (file, line, dotted key, problem) instead of throwing.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "perch/mission/config_error.hpp"

namespace perch::mission::detail {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  void error(const YAML::Node& at, const std::string& key, const std::string& problem);
  void error_at_line(int line, const std::string& key, const std::string& problem);

  // Report keys of `map` not in `allowed` (typos must not be silently ignored).
  void check_keys(const YAML::Node& map, const std::string& path,
                  std::initializer_list<const char*> allowed);

  // Read map[key] into out when present; `required` reports its absence.
  // `check` returns an empty string when the value is fine, else the problem.
  // T is float ("a number", must be finite) or int ("an integer").
  template <class T>
  bool scalar(const YAML::Node& map, const std::string& path, const char* key, T& out,
              bool required, const std::function<std::string(T)>& check = {});
  bool number(const YAML::Node& map, const std::string& path, const char* key, float& out,
              bool required, const std::function<std::string(float)>& check = {}) {
    return scalar(map, path, key, out, required, check);
  }
  bool integer(const YAML::Node& map, const std::string& path, const char* key, int& out,
               bool required, const std::function<std::string(int)>& check = {}) {
    return scalar(map, path, key, out, required, check);
  }
  bool boolean(const YAML::Node& map, const std::string& path, const char* key, bool& out);
  bool text(const YAML::Node& map, const std::string& path, const char* key, std::string& out,
            bool required);
  template <std::size_t N>
  bool vector(const YAML::Node& map, const std::string& path, const char* key,
              std::array<float, N>& out, bool required);
  bool int_list(const YAML::Node& map, const std::string& path, const char* key,
                std::vector<int>& out, bool required);

  const std::vector<ConfigError>& errors() const { return errors_; }
  std::vector<ConfigError>& errors() { return errors_; }
  static std::string join(const std::string& path, const char* key);

 private:
  std::string file_;
  std::vector<ConfigError> errors_;
};

std::string positive(float v);
std::string non_negative(float v);
std::string show(float v);

template <std::size_t N>
bool YamlReader::vector(const YAML::Node& map, const std::string& path, const char* key,
                        std::array<float, N>& out, bool required) {
  const YAML::Node n = map[key];
  const std::string where = join(path, key);
  if (!n) {
    if (required) error(map, where, "required key missing");
    return false;
  }
  if (!n.IsSequence() || n.size() != N) {
    error(n, where, "expected a list of " + std::to_string(N) + " numbers");
    return false;
  }
  std::array<float, N> v{};
  for (std::size_t i = 0; i < N; ++i) {
    try {
      v[i] = n[i].as<float>();
    } catch (const YAML::Exception&) {
      error(n[i], where + "[" + std::to_string(i) + "]",
            "expected a number, got '" + n[i].as<std::string>("?") + "'");
      return false;
    }
  }
  out = v;
  return true;
}

}  // namespace perch::mission::detail
