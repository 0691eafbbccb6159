// SPDX-License-Identifier: BSD-3-Clause
// Command-line options "--key value" and "--flag", with errors naming the
// option. Small on purpose: the programs have a handful of options each.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "perch/companion/expected.hpp"

namespace perch::companion::cli {

struct Args {
  std::map<std::string, std::string> values;
  std::set<std::string> flags;

  bool has(const std::string& key) const { return values.count(key) || flags.count(key); }
  std::string get(const std::string& key, const std::string& fallback = "") const {
    const auto it = values.find(key);
    return it == values.end() ? fallback : it->second;
  }
  Expected<double> number(const std::string& key, double fallback) const {
    const auto it = values.find(key);
    if (it == values.end()) return fallback;
    try {
      std::size_t used = 0;
      const double v = std::stod(it->second, &used);
      if (used == it->second.size()) return v;
    } catch (const std::exception&) {
    }
    return make_error("--" + key + ": '" + it->second + "' is not a number");
  }
};

// known_values take an argument, known_flags do not; anything else is an
// error naming it.
inline Expected<Args> parse(int argc, char** argv, int first,
                            const std::set<std::string>& known_values,
                            const std::set<std::string>& known_flags) {
  Args a;
  for (int i = first; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0) return make_error("unexpected argument '" + arg + "'");
    const std::string key = arg.substr(2);
    if (known_flags.count(key)) {
      a.flags.insert(key);
    } else if (known_values.count(key)) {
      if (i + 1 >= argc) return make_error(arg + " needs a value");
      a.values[key] = argv[++i];
    } else {
      return make_error("unknown option " + arg);
    }
  }
  return a;
}

}  // namespace perch::companion::cli
