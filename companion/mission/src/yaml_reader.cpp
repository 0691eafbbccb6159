#include "yaml_reader.hpp"

#include <cmath>
#include <cstdio>
#include <type_traits>

namespace perch::mission {

std::string ConfigError::message() const {
  std::string m = file;
  if (line > 0) m += ":" + std::to_string(line);
  m += ": ";
  if (!key.empty()) m += key + ": ";
  return m + problem;
}

std::string format_errors(const std::vector<ConfigError>& errors) {
  std::string s;
  for (const ConfigError& e : errors)
    s += e.message() + "\n";
  return s;
}

namespace detail {

std::string show(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", static_cast<double>(v));
  return buf;
}

std::string positive(float v) {
  return v > 0.0F ? "" : "must be > 0, got " + show(v);
}
std::string non_negative(float v) {
  return v >= 0.0F ? "" : "must be >= 0, got " + show(v);
}

std::string YamlReader::join(const std::string& path, const char* key) {
  return path.empty() ? std::string(key) : path + "." + key;
}

void YamlReader::error(const YAML::Node& at, const std::string& key, const std::string& problem) {
  const int line = at.Mark().line >= 0 ? at.Mark().line + 1 : 0;
  error_at_line(line, key, problem);
}

void YamlReader::error_at_line(int line, const std::string& key, const std::string& problem) {
  errors_.push_back(ConfigError{file_, line, key, problem});
}

void YamlReader::check_keys(const YAML::Node& map, const std::string& path,
                            std::initializer_list<const char*> allowed) {
  if (!map.IsMap()) return;
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>("");
    bool known = false;
    for (const char* a : allowed)
      known = known || k == a;
    if (!known) error(kv.first, join(path, k.c_str()), "unknown key");
  }
}

template <class T>
bool YamlReader::scalar(const YAML::Node& map, const std::string& path, const char* key, T& out,
                        bool required, const std::function<std::string(T)>& check) {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, int>);
  constexpr const char* kWhat = std::is_same_v<T, float> ? "a number" : "an integer";
  const YAML::Node n = map[key];
  const std::string where = join(path, key);
  if (!n) {
    if (required) error(map, where, "required key missing");
    return false;
  }
  T v{};
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not a scalar");
    v = n.as<T>();
  } catch (const YAML::Exception&) {
    error(n, where,
          std::string("expected ") + kWhat + ", got '" + n.as<std::string>("(not a scalar)") + "'");
    return false;
  }
  if constexpr (std::is_same_v<T, float>) {
    if (!std::isfinite(v)) {
      error(n, where, "must be finite, got " + show(v));
      return false;
    }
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

template bool YamlReader::scalar<float>(const YAML::Node&, const std::string&, const char*, float&,
                                        bool, const std::function<std::string(float)>&);
template bool YamlReader::scalar<int>(const YAML::Node&, const std::string&, const char*, int&,
                                      bool, const std::function<std::string(int)>&);

bool YamlReader::boolean(const YAML::Node& map, const std::string& path, const char* key,
                         bool& out) {
  const YAML::Node n = map[key];
  if (!n) return false;
  try {
    out = n.as<bool>();
    return true;
  } catch (const YAML::Exception&) {
    error(n, join(path, key), "expected true or false, got '" + n.as<std::string>("?") + "'");
    return false;
  }
}

bool YamlReader::text(const YAML::Node& map, const std::string& path, const char* key,
                      std::string& out, bool required) {
  const YAML::Node n = map[key];
  const std::string where = join(path, key);
  if (!n) {
    if (required) error(map, where, "required key missing");
    return false;
  }
  if (!n.IsScalar() || n.as<std::string>().empty()) {
    error(n, where, "expected a non-empty string");
    return false;
  }
  out = n.as<std::string>();
  return true;
}

bool YamlReader::int_list(const YAML::Node& map, const std::string& path, const char* key,
                          std::vector<int>& out, bool required) {
  const YAML::Node n = map[key];
  const std::string where = join(path, key);
  if (!n) {
    if (required) error(map, where, "required key missing");
    return false;
  }
  if (!n.IsSequence() || n.size() == 0) {
    error(n, where, "expected a non-empty list of integers");
    return false;
  }
  std::vector<int> v;
  for (std::size_t i = 0; i < n.size(); ++i) {
    try {
      v.push_back(n[i].as<int>());
    } catch (const YAML::Exception&) {
      error(n[i], where + "[" + std::to_string(i) + "]",
            "expected an integer, got '" + n[i].as<std::string>("?") + "'");
      return false;
    }
  }
  out = v;
  return true;
}

}  // namespace detail
}  // namespace perch::mission
