// SPDX-License-Identifier: BSD-3-Clause
// Shared command-line helpers of perch-modal and its `plan` sub-command.
#pragma once

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace perch::modal::cli {

inline int fail(const std::string& message) {
  std::cerr << "perch-modal: " << message << "\n";
  return 2;
}

inline bool parse_double(const std::string& s, double* v) {
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size() && std::isfinite(*v);
}

inline bool parse_int(const std::string& s, int* v) {
  double d = 0.0;
  if (!parse_double(s, &d) || d != std::floor(d) || std::abs(d) > 1e9) return false;
  *v = static_cast<int>(d);
  return true;
}

// "a,b,c" into numbers; false on any bad or empty item.
inline bool parse_doubles(const std::string& s, std::vector<double>* out) {
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double v = 0.0;
    if (!parse_double(item, &v)) return false;
    out->push_back(v);
  }
  return !out->empty();
}

inline bool parse_ints(const std::string& s, std::vector<int>* out) {
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    int v = 0;
    if (!parse_int(item, &v)) return false;
    out->push_back(v);
  }
  return !out->empty();
}

// "1,2/3,2" (or ';'-separated) into setups of pad ids.
inline bool parse_setups(const std::string& s, std::vector<std::vector<int>>* out) {
  std::string t = s;
  for (char& c : t) {
    if (c == ';') c = '/';
  }
  std::stringstream ss(t);
  std::string item;
  while (std::getline(ss, item, '/')) {
    std::vector<int> pads;
    if (!parse_ints(item, &pads)) return false;
    out->push_back(pads);
  }
  return !out->empty();
}

int run_plan(int argc, char** argv);

}  // namespace perch::modal::cli
