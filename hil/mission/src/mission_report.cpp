// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/mission_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace perch::hil {
namespace {

nlohmann::json opt(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json to_json(const SampleStats& s) {
  return {{"count", s.count}, {"p50", s.p50}, {"p95", s.p95}, {"max", s.max}, {"mean", s.mean}};
}

// Index (1-based) of the world pad nearest `along_m` on the structure axis.
int nearest_pad(const WorldConfig& w, double along_m) {
  const Eigen::Isometry3d structure_from_site = w.structure.site_from_structure().inverse();
  int best = 0;
  double best_d = 1e9;
  for (std::size_t k = 0; k < w.pads.size(); ++k) {
    const double d = std::abs((structure_from_site * w.pads[k].pos_site_ned_m).x() - along_m);
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(k) + 1;
    }
  }
  return best;
}

// "p50 / max" scaled (cm from m), or "-" without samples.
std::string p50_max(const SampleStats& s, double scale) {
  if (s.count == 0) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f / %.1f", s.p50 * scale, s.max * scale);
  return buf;
}

std::string p50(const SampleStats& s) {
  if (s.count == 0) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", s.p50);
  return buf;
}

}  // namespace

SampleStats stats_of(std::vector<double> v) {
  SampleStats s;
  s.count = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto q = [&](double p) {
    const double i = p * static_cast<double>(v.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(i));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (v[hi] - v[lo]) * (i - static_cast<double>(lo));
  };
  s.p50 = q(0.5);
  s.p95 = q(0.95);
  s.max = v.back();
  double sum = 0;
  for (double x : v)
    sum += x;
  s.mean = sum / static_cast<double>(v.size());
  return s;
}

nlohmann::json to_json(const MissionRunResult& r) {
  nlohmann::json j = {{"run", r.run},
                      {"seed", r.seed},
                      {"finished", r.finished},
                      {"hang", r.hang},
                      {"hang_reason", r.hang_reason},
                      {"sim_time_s", r.sim_time_s},
                      {"wall_time_s", r.wall_time_s},
                      {"cpu_s", r.cpu_s},
                      {"frames_rendered", r.frames_rendered}};
  nlohmann::json vs = nlohmann::json::array();
  for (const VehicleOutcome& v : r.vehicles) {
    nlohmann::json locs = nlohmann::json::array();
    for (const LocationTruth& l : v.locations) {
      locs.push_back({{"name", l.name},
                      {"action", l.action},
                      {"result", l.result},
                      {"reason", l.reason},
                      {"landing_attempts", l.landing_attempts},
                      {"landing_error_m", opt(l.landing_error_m)},
                      {"landing_error_n_m", opt(l.landing_error_n_m)},
                      {"landing_error_e_m", opt(l.landing_error_e_m)},
                      {"on_structure", l.on_structure},
                      {"sensor_along_m", opt(l.sensor_along_m)},
                      {"registered_vehicle", l.registered_vehicle},
                      {"registration_error_m", opt(l.registration_error_m)},
                      {"registered_along_m", opt(l.registered_along_m)},
                      {"true_along_m", opt(l.true_along_m)},
                      {"time_to_land_s", opt(l.time_to_land_s)},
                      {"time_on_location_s", opt(l.time_on_location_s)},
                      {"battery_used_pct", opt(l.battery_used_pct)}});
    }
    vs.push_back({{"name", v.name},
                  {"finished", v.finished},
                  {"final_state", v.final_state},
                  {"abort_reason", v.abort_reason},
                  {"duration_s", v.duration_s},
                  {"battery_start_pct", v.battery_start_pct},
                  {"battery_end_pct", v.battery_end_pct},
                  {"at_rest", v.at_rest},
                  {"max_tilt_deg", v.max_tilt_deg},
                  {"restarts", v.restarts},
                  {"focal_error_pct", v.focal_error_pct},
                  {"centre_error_px", v.centre_error_px},
                  {"fc", v.fc},
                  {"fc_precland",
                   {{"acquisitions", v.fc_acquisitions},
                    {"init_failures", v.fc_init_failures},
                    {"losses", v.fc_losses},
                    {"blind_lands", v.fc_blind_lands}}},
                  {"locations", locs}});
  }
  j["vehicles"] = vs;
  return j;
}

namespace {

std::optional<double> opt_number(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

}  // namespace

companion::Expected<MissionRunResult> run_from_json(const nlohmann::json& j) {
  try {
    MissionRunResult r;
    r.run = j.at("run").get<std::uint32_t>();
    r.seed = j.at("seed").get<std::uint64_t>();
    r.finished = j.at("finished").get<bool>();
    r.hang = j.at("hang").get<bool>();
    r.hang_reason = j.at("hang_reason").get<std::string>();
    r.sim_time_s = j.at("sim_time_s").get<double>();
    r.wall_time_s = j.at("wall_time_s").get<double>();
    r.cpu_s = j.at("cpu_s").get<double>();
    r.frames_rendered = j.at("frames_rendered").get<std::uint64_t>();
    for (const nlohmann::json& v : j.at("vehicles")) {
      VehicleOutcome o;
      o.name = v.at("name").get<std::string>();
      o.finished = v.at("finished").get<bool>();
      o.final_state = v.at("final_state").get<std::string>();
      o.abort_reason = v.at("abort_reason").get<std::string>();
      o.duration_s = v.at("duration_s").get<double>();
      o.battery_start_pct = v.at("battery_start_pct").get<double>();
      o.battery_end_pct = v.at("battery_end_pct").get<double>();
      o.at_rest = v.at("at_rest").get<bool>();
      o.max_tilt_deg = v.at("max_tilt_deg").get<double>();
      o.restarts = v.at("restarts").get<int>();
      o.focal_error_pct = v.value("focal_error_pct", 0.0);  // absent before camera_error
      o.centre_error_px = v.value("centre_error_px", 0.0);
      o.fc = v.value("fc", std::string("perch"));  // absent before --fc
      if (const auto p = v.find("fc_precland"); p != v.end() && p->is_object()) {
        o.fc_acquisitions = p->value("acquisitions", 0U);
        o.fc_init_failures = p->value("init_failures", 0U);
        o.fc_losses = p->value("losses", 0U);
        o.fc_blind_lands = p->value("blind_lands", 0U);
      }
      for (const nlohmann::json& l : v.at("locations")) {
        LocationTruth t;
        t.name = l.at("name").get<std::string>();
        t.action = l.at("action").get<std::string>();
        t.result = l.at("result").get<std::string>();
        t.reason = l.at("reason").get<std::string>();
        t.landing_attempts = l.at("landing_attempts").get<int>();
        t.landing_error_m = opt_number(l, "landing_error_m");
        t.landing_error_n_m = opt_number(l, "landing_error_n_m");
        t.landing_error_e_m = opt_number(l, "landing_error_e_m");
        t.on_structure = l.at("on_structure").get<bool>();
        t.sensor_along_m = opt_number(l, "sensor_along_m");
        t.registered_vehicle = l.at("registered_vehicle").get<std::string>();
        t.registration_error_m = opt_number(l, "registration_error_m");
        t.registered_along_m = opt_number(l, "registered_along_m");
        t.true_along_m = opt_number(l, "true_along_m");
        t.time_to_land_s = opt_number(l, "time_to_land_s");
        t.time_on_location_s = opt_number(l, "time_on_location_s");
        t.battery_used_pct = opt_number(l, "battery_used_pct");
        o.locations.push_back(t);
      }
      r.vehicles.push_back(o);
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    return companion::make_error(std::string("run record: ") + e.what());
  }
}

nlohmann::json to_json(const WorldConfig& w) {
  auto v3 = [](const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
  nlohmann::json pads = nlohmann::json::array();
  for (const WorldPad& p : w.pads)
    pads.push_back({{"name", p.name},
                    {"pos_ned_m", v3(p.pos_site_ned_m)},
                    {"yaw_deg", p.yaw_rad * 180 / M_PI}});
  return {{"name", w.name},
          {"structure",
           {{"name", w.structure.name},
            {"origin_ned_m", v3(w.structure.origin_site_ned_m)},
            {"yaw_deg", w.structure.yaw_rad * 180 / M_PI},
            {"length_m", w.structure.length_m},
            {"width_m", w.structure.width_m}}},
          {"pads", pads},
          {"camera_error",
           {{"focal_sigma_pct", w.camera_error.focal_sigma_pct},
            {"centre_sigma_px", w.camera_error.centre_sigma_px}}}};
}

bool MissionCampaignSummary::pass() const {
  if (hangs > 0 || crashes > 0 || finished != runs) return false;
  if (landings_within_5cm != landings || landings_on_structure != landings) return false;
  if (registrations_within_2cm != registrations) return false;
  for (const LocationCampaignStats& l : locations)
    if (l.skipped > 0 || l.landed + l.registered + l.unplanned != l.runs) return false;
  return true;
}

MissionCampaignSummary summarize_missions(const std::string& mission,
                                          const std::vector<MissionRunResult>& runs) {
  MissionCampaignSummary s;
  s.mission = mission;
  s.runs = runs.size();
  std::map<std::pair<std::string, std::string>, std::size_t> index;
  struct Samples {
    std::vector<double> err, reg, ttl, tol, bat;
  };
  std::vector<Samples> samples;
  std::vector<double> mission_time, cpu, wall;
  for (const MissionRunResult& r : runs) {
    s.hangs += r.hang;
    s.finished += r.finished;
    cpu.push_back(r.cpu_s);
    wall.push_back(r.wall_time_s);
    double longest = 0;
    for (const VehicleOutcome& v : r.vehicles) {
      longest = std::max(longest, v.duration_s);
      s.crashes += v.max_tilt_deg > 60.0;
      for (const LocationTruth& l : v.locations) {
        const auto key = std::make_pair(v.name, l.name);
        auto it = index.find(key);
        if (it == index.end()) {
          it = index.emplace(key, s.locations.size()).first;
          LocationCampaignStats fresh;
          fresh.vehicle = v.name;
          fresh.location = l.name;
          fresh.action = l.action;
          s.locations.push_back(fresh);
          samples.emplace_back();
        }
        LocationCampaignStats& ls = s.locations[it->second];
        Samples& sm = samples[it->second];
        ++ls.runs;
        if (l.result == "landed") {
          ++ls.landed;
          ++s.landings;
          if (l.on_structure) {
            ++ls.on_structure;
            ++s.landings_on_structure;
          }
          if (l.landing_error_m) {
            sm.err.push_back(*l.landing_error_m);
            if (*l.landing_error_m <= 0.05) {
              ++ls.within_5cm;
              ++s.landings_within_5cm;
            }
          }
        } else if (l.result == "registered") {
          ++ls.registered;
        } else if (l.reason == "not in the layout plan") {
          ++ls.unplanned;
        } else {
          ++ls.skipped;
        }
        if (l.registration_error_m) {
          ++s.registrations;
          sm.reg.push_back(*l.registration_error_m);
          if (*l.registration_error_m <= 0.02) {
            ++ls.registration_within_2cm;
            ++s.registrations_within_2cm;
          }
        } else if (l.result == "registered") {
          ++s.registrations;  // registered without a truth to compare: counts as a miss
        }
        if (l.time_to_land_s) sm.ttl.push_back(*l.time_to_land_s);
        if (l.time_on_location_s) sm.tol.push_back(*l.time_on_location_s);
        if (l.battery_used_pct) sm.bat.push_back(*l.battery_used_pct);
      }
    }
    mission_time.push_back(longest);
  }
  for (std::size_t k = 0; k < s.locations.size(); ++k) {
    s.locations[k].landing_error_m = stats_of(samples[k].err);
    s.locations[k].registration_error_m = stats_of(samples[k].reg);
    s.locations[k].time_to_land_s = stats_of(samples[k].ttl);
    s.locations[k].time_on_location_s = stats_of(samples[k].tol);
    s.locations[k].battery_used_pct = stats_of(samples[k].bat);
  }
  s.mission_time_s = stats_of(mission_time);
  s.cpu_s = stats_of(cpu);
  s.wall_s = stats_of(wall);
  return s;
}

nlohmann::json to_json(const MissionCampaignSummary& s) {
  nlohmann::json locs = nlohmann::json::array();
  for (const LocationCampaignStats& l : s.locations) {
    locs.push_back({{"vehicle", l.vehicle},
                    {"location", l.location},
                    {"action", l.action},
                    {"runs", l.runs},
                    {"landed", l.landed},
                    {"registered", l.registered},
                    {"skipped", l.skipped},
                    {"unplanned", l.unplanned},
                    {"on_structure", l.on_structure},
                    {"within_5cm", l.within_5cm},
                    {"registration_within_2cm", l.registration_within_2cm},
                    {"landing_error_m", to_json(l.landing_error_m)},
                    {"registration_error_m", to_json(l.registration_error_m)},
                    {"time_to_land_s", to_json(l.time_to_land_s)},
                    {"time_on_location_s", to_json(l.time_on_location_s)},
                    {"battery_used_pct", to_json(l.battery_used_pct)}});
  }
  return {{"mission", s.mission},
          {"runs", s.runs},
          {"finished", s.finished},
          {"hangs", s.hangs},
          {"crashes", s.crashes},
          {"landings", s.landings},
          {"landings_within_5cm", s.landings_within_5cm},
          {"landings_on_structure", s.landings_on_structure},
          {"registrations", s.registrations},
          {"registrations_within_2cm", s.registrations_within_2cm},
          {"mission_time_s", to_json(s.mission_time_s)},
          {"cpu_s", to_json(s.cpu_s)},
          {"wall_s", to_json(s.wall_s)},
          {"pass", s.pass()},
          {"locations", locs}};
}

std::string summary_table(const MissionCampaignSummary& s) {
  std::ostringstream o;
  char line[256];
  std::snprintf(line, sizeof line, "%-8s %-4s %-9s %6s %6s %6s %14s %14s %12s %12s %12s\n",
                "vehicle", "loc", "action", "landed", "reg", "skip", "err_cm p50/max",
                "reg_cm p50/max", "land_s p50", "on_loc_s p50", "battery_%");
  o << line;
  for (const LocationCampaignStats& l : s.locations) {
    std::snprintf(line, sizeof line,
                  "%-8s %-4s %-9s %3zu/%-2zu %6zu %6zu %14s %14s %12s %12s %12s\n",
                  l.vehicle.c_str(), l.location.c_str(), l.action.c_str(), l.landed, l.runs,
                  l.registered, l.skipped, p50_max(l.landing_error_m, 100).c_str(),
                  p50_max(l.registration_error_m, 100).c_str(), p50(l.time_to_land_s).c_str(),
                  p50(l.time_on_location_s).c_str(), p50(l.battery_used_pct).c_str());
    o << line;
  }
  std::snprintf(line, sizeof line,
                "runs %zu, finished %zu, hangs %zu, crashes %zu; landings %zu (on the structure "
                "%zu, within 5 cm "
                "%zu); registrations %zu (within 2 cm %zu); mission time p50 %.1f s, max %.1f s; "
                "CPU p50 %.1f s per run: %s\n",
                s.runs, s.finished, s.hangs, s.crashes, s.landings, s.landings_on_structure,
                s.landings_within_5cm, s.registrations, s.registrations_within_2cm,
                s.mission_time_s.p50, s.mission_time_s.max, s.cpu_s.p50,
                s.pass() ? "PASS" : "FAIL");
  o << line;
  std::size_t unplanned = 0;
  for (const LocationCampaignStats& l : s.locations)
    unplanned += l.unplanned;
  if (unplanned > 0) {
    o << "adaptive layout: " << unplanned
      << " listed locations never ordered (\"not in the layout plan\"; not failures)\n";
  }
  return o.str();
}

void write_modal_positions(const WorldConfig& world, const MissionRunResult& run,
                           std::ostream& out) {
  for (const VehicleOutcome& v : run.vehicles) {
    for (const LocationTruth& l : v.locations) {
      if (l.result == "landed" && l.on_structure && l.sensor_along_m) {
        out << nlohmann::json({{"event", "landed"},
                               {"location", nearest_pad(world, *l.sensor_along_m)},
                               {"vehicle", v.name},
                               {"true_pos_along_beam_m", *l.sensor_along_m}})
                   .dump()
            << '\n';
      }
      if (l.registered_along_m) {
        out << nlohmann::json({{"event", "registered"},
                               {"location", nearest_pad(world, *l.registered_along_m)},
                               {"vehicle", l.registered_vehicle},
                               {"pos_along_beam_m", *l.registered_along_m}})
                   .dump()
            << '\n';
      }
    }
  }
}

}  // namespace perch::hil
