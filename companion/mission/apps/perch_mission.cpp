// SPDX-License-Identifier: BSD-3-Clause
// perch-mission check FILE...: validate mission files and print the plan.
//
// Exit status: 0 when every file is valid, 1 when any has errors (printed as
// file:line: key: problem), 2 on bad usage.
#include <cmath>
#include <cstdio>
#include <string>
#include <variant>

#include "perch/mission/mission_yaml.hpp"
#include "perch/mission/path.hpp"

namespace {

using perch::mission::FleetLoad;
using perch::mission::VehicleMission;

float path_length_m(const std::vector<perch::mission::Vec3f>& points) {
  float sum = 0.0F;
  for (std::size_t i = 1; i < points.size(); ++i) {
    sum += perch::mission::distance_m(points[i - 1], points[i]);
  }
  return sum;
}

void print_plan(const VehicleMission& v) {
  const perch::mission::MissionConfig& c = v.config;
  std::printf("  vehicle %s (top tag %d), home (%.3f, %.3f, %.3f) m in the site frame\n",
              v.name.c_str(), v.top_tag_id, static_cast<double>(v.home_site_ned_m[0]),
              static_cast<double>(v.home_site_ned_m[1]), static_cast<double>(v.home_site_ned_m[2]));
  std::printf("  search %.2f m above home, %s +-%.2f m, lanes %.2f m; finish %s; pad failed: %s\n",
              static_cast<double>(c.search_height_m), to_string(c.search.pattern),
              static_cast<double>(c.search.half_width_m),
              static_cast<double>(c.search.lane_spacing_m), to_string(c.failsafe.finish),
              to_string(c.failsafe.location_failed));
  if (c.adaptive_layout) {
    std::printf(
        "  adaptive layout: after each dwell, REPLAN for the next setup's order (stay, move, "
        "finish); the first location first, the others when ordered (%.0f s limit, then in "
        "order)\n",
        static_cast<double>(c.limits.replan_s));
  }
  for (const perch::mission::Location& l : c.locations) {
    const auto pattern =
        perch::mission::search_waypoints(c.search, l.approx_pos_ned_m, c.search_height_m);
    std::string ids;
    for (int id : l.tag_ids)
      ids += (ids.empty() ? "" : ",") + std::to_string(id);
    std::printf(
        "    %-4s %-8s local (%.3f, %.3f, %.3f) m  tags [%s]  dwell %.0f s  search %.1f m "
        "(%.0f s at %.2f m/s)%s%s\n",
        l.name.c_str(), to_string(l.action), static_cast<double>(l.approx_pos_ned_m[0]),
        static_cast<double>(l.approx_pos_ned_m[1]), static_cast<double>(l.approx_pos_ned_m[2]),
        ids.c_str(), static_cast<double>(l.dwell_s), static_cast<double>(path_length_m(pattern)),
        static_cast<double>(path_length_m(pattern) / c.search_speed_mps),
        static_cast<double>(c.search_speed_mps), l.wait_for.empty() ? "" : "  after '",
        l.wait_for.empty() ? "" : (l.wait_for + "'").c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf("usage: perch-mission check FILE...\n");
    return 0;
  }
  if (argc < 3 || std::string(argv[1]) != "check") {
    std::fprintf(stderr, "usage: perch-mission check FILE...\n");
    return 2;
  }
  int status = 0;
  for (int i = 2; i < argc; ++i) {
    const FleetLoad r = perch::mission::load_fleet_file(argv[i]);
    if (const auto* errors = std::get_if<std::vector<perch::mission::ConfigError>>(&r)) {
      std::fputs(perch::mission::format_errors(*errors).c_str(), stderr);
      status = 1;
      continue;
    }
    std::printf("%s: ok\n", argv[i]);
    for (const VehicleMission& v : std::get<std::vector<VehicleMission>>(r))
      print_plan(v);
  }
  return status;
}
