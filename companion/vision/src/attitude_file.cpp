// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/attitude_file.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace perch::companion {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ','))
    out.push_back(trim(cell));
  return out;
}

Expected<double> degrees(const std::string& where, const std::string& name,
                         const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) {
    return make_error(where + ": " + name + " '" + text + "' is not a number");
  }
  if (std::abs(v) > 360.0) return make_error(where + ": " + name + " " + text + " is not degrees");
  return v * M_PI / 180.0;
}

bool skip(const std::string& line) {
  const std::string t = trim(line);
  return t.empty() || t[0] == '#';
}

}  // namespace

Eigen::Quaterniond FrameAttitude::world_from_body() const {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()));
}

Expected<AttitudeTable> load_attitude_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) return make_error(path + ": cannot open attitude file");
  std::string line;
  int n = 0;
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, line)) {
    ++n;
    if (!skip(line)) header = split(line);
  }
  if (header.empty()) return make_error(path + ": empty attitude file (no header line)");
  int col_frame = -1, col_roll = -1, col_pitch = -1, col_yaw = -1;
  for (int i = 0; i < static_cast<int>(header.size()); ++i) {
    if (header[i] == "frame") col_frame = i;
    if (header[i] == "roll_deg") col_roll = i;
    if (header[i] == "pitch_deg") col_pitch = i;
    if (header[i] == "yaw_deg") col_yaw = i;
  }
  const std::string hwhere = path + ":" + std::to_string(n);
  if (col_frame < 0 || col_roll < 0 || col_pitch < 0) {
    return make_error(hwhere + ": header must name the columns frame, roll_deg and pitch_deg");
  }
  AttitudeTable table;
  while (std::getline(in, line)) {
    ++n;
    if (skip(line)) continue;
    const std::string where = path + ":" + std::to_string(n);
    const auto cells = split(line);
    if (cells.size() != header.size()) {
      return make_error(where + ": " + std::to_string(cells.size()) + " columns, the header has " +
                        std::to_string(header.size()));
    }
    FrameAttitude a;
    auto roll = degrees(where, "roll_deg", cells[col_roll]);
    if (!roll) return make_error(roll.error());
    auto pitch = degrees(where, "pitch_deg", cells[col_pitch]);
    if (!pitch) return make_error(pitch.error());
    a.roll_rad = *roll;
    a.pitch_rad = *pitch;
    if (col_yaw >= 0) {
      auto yaw = degrees(where, "yaw_deg", cells[col_yaw]);
      if (!yaw) return make_error(yaw.error());
      a.yaw_rad = *yaw;
    }
    if (cells[col_frame].empty()) return make_error(where + ": empty frame name");
    if (!table.emplace(cells[col_frame], a).second) {
      return make_error(where + ": frame '" + cells[col_frame] + "' given twice");
    }
  }
  return table;
}

Expected<FrameAttitude> load_attitude_sidecar(const std::string& path) {
  std::ifstream in(path);
  if (!in) return make_error(path + ": cannot open attitude sidecar");
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (skip(line)) continue;
    const std::string where = path + ":" + std::to_string(n);
    const auto cells = split(line);
    if (cells.size() != 2 && cells.size() != 3) {
      return make_error(where + ": expected roll_deg,pitch_deg[,yaw_deg]");
    }
    FrameAttitude a;
    auto roll = degrees(where, "roll_deg", cells[0]);
    if (!roll) return make_error(roll.error());
    auto pitch = degrees(where, "pitch_deg", cells[1]);
    if (!pitch) return make_error(pitch.error());
    a.roll_rad = *roll;
    a.pitch_rad = *pitch;
    if (cells.size() == 3) {
      auto yaw = degrees(where, "yaw_deg", cells[2]);
      if (!yaw) return make_error(yaw.error());
      a.yaw_rad = *yaw;
    }
    return a;
  }
  return make_error(path + ": no attitude line");
}

}  // namespace perch::companion
