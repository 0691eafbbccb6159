// SPDX-License-Identifier: BSD-3-Clause
// perch-modal plan: choose the sensor layout (planner.hpp), print it and write it as JSON.
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "perch/modal/planner.hpp"

namespace perch::modal::cli {

namespace {

constexpr const char* kPlanUsage = R"(usage: perch-modal plan [options]
  --locations-m X,Y,...   candidate pads' positions along the structure, m (ids 1..N;
                          default the paper's three pads: L/4, L/2, 3L/4)
  --prior F               prior mode shapes (perch-mode-prior v1 CSV: pads, positions and
                          modes; e.g. a finite-element export), instead of the beam's
  --beam E,I,RHO,A,L      simply supported beam for the prior (default the paper's beam)
  --target-modes 1,2      the modes to identify (beam prior; default 1,2)
  --sensors N             sensors per setup (default 2)
  --entry-sigma S         standard error of a shape entry, relative to the max (default 0.003)
  --z-min Z               sign margin a mode needs to count as identifiable (default 5)
  --measured F            replan after the setups in perch-modal's modal.json F: their pads
                          are measured, their identified shapes replace the prior there, and
                          their largest entry standard error raises --entry-sigma
  --compare S             also forecast a fixed layout, e.g. 1,2/3,2 (repeatable)
  --out F                 write the plan as JSON (perch-layout-plan v1)
)";

std::string join(const std::vector<int>& v, const char* sep) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i)
    s += (i ? sep : "") + std::to_string(v[i]);
  return s;
}

std::string setups_arg(const std::vector<std::vector<int>>& setups) {
  std::string s;
  for (size_t k = 0; k < setups.size(); ++k)
    s += (k ? "/" : "") + join(setups[k], ",");
  return s;
}

void print_forecast(const std::vector<ModeForecast>& modes) {
  for (const ModeForecast& f : modes) {
    if (f.identifiable) {
      std::printf(
          "  mode %d: reference strength %.3f, sign margin %.1f, largest entry error "
          "%.4f -> identifiable\n",
          f.mode, f.reference_strength, f.sign_margin, f.max_entry_stderr);
    } else {
      std::printf(
          "  mode %d: reference strength %.3f, sign margin %.1f -> NOT identifiable: "
          "the sign of a setup's part cannot be told from the data\n",
          f.mode, f.reference_strength, f.sign_margin);
    }
  }
}

nlohmann::json to_json(const std::vector<ModeForecast>& modes) {
  nlohmann::json j = nlohmann::json::array();
  for (const ModeForecast& f : modes) {
    j.push_back({{"mode", f.mode},
                 {"reference_strength", f.reference_strength},
                 {"sign_margin", f.sign_margin},
                 {"max_entry_stderr",
                  f.identifiable ? nlohmann::json(f.max_entry_stderr) : nlohmann::json(nullptr)},
                 {"identifiable", f.identifiable}});
  }
  return j;
}

// Replanning input from a perch-modal report: the setups' pads, and per target mode the
// identified stitched shape at the measured pads, scaled onto the prior by least squares
// (the prior's scale is arbitrary) and put in its place. Undetermined entries keep the prior.
std::string apply_measured(const std::string& path, PlanRequest* r) {
  std::ifstream in(path);
  if (!in) return path + ": cannot open";
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    return path + ": not JSON (" + e.what() + ")";
  }
  if (!j.is_object() || !j.contains("format") || j["format"] != "perch-modal v1") {
    return path + ": key \"format\" must be \"perch-modal v1\"";
  }
  std::map<int, Eigen::Index> row;
  for (size_t i = 0; i < r->pads.size(); ++i)
    row[r->pads[i]] = static_cast<Eigen::Index>(i);
  try {
    if (j.at("modes").empty()) return path + ": no mode identified";
    for (const auto& s : j.at("modes").at(0).at("setups")) {
      std::vector<int> pads = s.at("locations").get<std::vector<int>>();
      for (int p : pads) {
        if (row.count(p) == 0) return path + ": pad " + std::to_string(p) + " is not a candidate";
      }
      r->already.push_back(pads);
    }
    for (const auto& m : j.at("modes")) {
      const int theory_mode = m.at("theory").at("mode").get<int>();
      for (const auto& s : m.at("setups")) {
        for (const auto& e : s.at("shape_stderr"))
          r->entry_sigma = std::max(r->entry_sigma, e.get<double>());
      }
      Eigen::Index col = -1;
      for (size_t c = 0; c < r->modes.size(); ++c) {
        if (r->modes[c] == theory_mode) col = static_cast<Eigen::Index>(c);
      }
      if (col < 0) continue;
      const auto& locs = m.at("stitched").at("locations");
      const auto& shape = m.at("stitched").at("shape");
      double num = 0.0, den = 0.0;
      std::vector<std::pair<Eigen::Index, double>> measured;
      for (size_t i = 0; i < locs.size(); ++i) {
        if (shape[i].is_null()) continue;
        const Eigen::Index k = row.at(locs[i].get<int>());
        const double v = shape[i].get<double>();
        num += v * r->prior(k, col);
        den += v * v;
        measured.emplace_back(k, v);
      }
      if (!(den > 0.0) || num == 0.0) continue;
      const double scale = num / den;
      for (const auto& [k, v] : measured)
        r->prior(k, col) = scale * v;
    }
  } catch (const std::exception& e) {
    return path + ": " + e.what();
  }
  return "";
}

}  // namespace

int run_plan(int argc, char** argv) {
  PlanRequest r;
  BeamTheory beam;
  std::vector<double> locations_m;
  std::vector<int> target_modes = {1, 2};
  std::string prior_path, measured_path, out_path;
  std::vector<std::vector<std::vector<int>>> compare;
  std::map<std::string, std::function<bool(const std::string&)>> options;
  options["--locations-m"] = [&](const std::string& v) { return parse_doubles(v, &locations_m); };
  options["--prior"] = [&](const std::string& v) {
    prior_path = v;
    return !v.empty();
  };
  options["--beam"] = [&](const std::string& v) {
    std::vector<double> p;
    if (!parse_doubles(v, &p) || p.size() != 5) return false;
    for (double x : p) {
      if (!(x > 0.0)) return false;
    }
    beam = {p[0], p[1], p[2], p[3], p[4]};
    return true;
  };
  options["--target-modes"] = [&](const std::string& v) {
    target_modes.clear();
    if (!parse_ints(v, &target_modes)) return false;
    for (int m : target_modes) {
      if (m < 1) return false;
    }
    return true;
  };
  options["--sensors"] = [&](const std::string& v) {
    return parse_int(v, &r.sensors) && r.sensors >= 2;
  };
  options["--entry-sigma"] = [&](const std::string& v) {
    return parse_double(v, &r.entry_sigma) && r.entry_sigma > 0.0;
  };
  options["--z-min"] = [&](const std::string& v) {
    return parse_double(v, &r.z_min) && r.z_min > 0.0;
  };
  options["--measured"] = [&](const std::string& v) {
    measured_path = v;
    return !v.empty();
  };
  options["--compare"] = [&](const std::string& v) {
    std::vector<std::vector<int>> s;
    if (!parse_setups(v, &s)) return false;
    compare.push_back(s);
    return true;
  };
  options["--out"] = [&](const std::string& v) {
    out_path = v;
    return !v.empty();
  };
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (key == "-h" || key == "--help") {
      std::cout << kPlanUsage;
      return 0;
    }
    const auto it = options.find(key);
    if (it == options.end()) return fail("plan: unknown option " + key + "\n" + kPlanUsage);
    if (i + 1 >= argc) return fail("plan: option " + key + " needs a value");
    const std::string value = argv[++i];
    if (!it->second(value)) return fail("plan: bad value \"" + value + "\" for " + key);
  }

  if (!prior_path.empty()) {
    if (!locations_m.empty()) return fail("plan: give --prior or --locations-m, not both");
    Result<PriorFile> p = load_prior(prior_path);
    if (!p.ok()) return fail(p.error());
    r.pads = p.value().pads;
    r.pos_m = p.value().pos_m;
    r.modes = p.value().modes;
    r.prior = p.value().prior;
  } else {
    if (locations_m.empty()) {
      locations_m = {beam.length_m / 4, beam.length_m / 2, 3 * beam.length_m / 4};
    }
    for (size_t i = 0; i < locations_m.size(); ++i) {
      if (!(locations_m[i] > 0.0 && locations_m[i] < beam.length_m)) {
        return fail("plan: --locations-m: pad " + std::to_string(i + 1) + " at " +
                    std::to_string(locations_m[i]) + " m is not on the beam (0, " +
                    std::to_string(beam.length_m) + ")");
      }
      r.pads.push_back(static_cast<int>(i + 1));
    }
    r.pos_m = locations_m;
    r.modes = target_modes;
    r.prior = beam_prior(beam, r.pos_m, r.modes);
  }
  if (!measured_path.empty()) {
    const std::string e = apply_measured(measured_path, &r);
    if (!e.empty()) return fail(e);
  }

  const Result<LayoutPlan> plan = plan_layout(r);
  if (!plan.ok()) return fail("plan: " + plan.error());
  const LayoutPlan& p = plan.value();
  std::vector<std::vector<int>> setups;
  for (const PlannedSetup& s : p.setups)
    setups.push_back(s.pads);
  std::printf("plan: %zu setup%s%s, %d relocation%s, reference pad%s %s (%d sensors, modes %s)\n",
              setups.size(), setups.size() == 1 ? "" : "s",
              r.already.empty() ? "" : " after the measured ones", p.relocations,
              p.relocations == 1 ? "" : "s", p.references.size() == 1 ? "" : "s",
              join(p.references, ",").c_str(), r.sensors, join(r.modes, ",").c_str());
  for (size_t k = 0; k < setups.size(); ++k) {
    std::printf("  setup %zu: pads %s\n", r.already.size() + k + 1, join(setups[k], " ").c_str());
  }
  print_forecast(p.modes);
  std::printf("why: %s\n", p.reason.c_str());
  std::printf("as perch-hil beam setups: --setups %s\n", setups_arg(setups).c_str());

  nlohmann::json j;
  j["format"] = "perch-layout-plan v1";
  j["sensors"] = r.sensors;
  j["target_modes"] = r.modes;
  j["entry_sigma"] = r.entry_sigma;
  j["z_min"] = r.z_min;
  j["pads"] = r.pads;
  j["pos_m"] = r.pos_m;
  j["already_measured"] = r.already;
  j["setups"] = setups;
  j["references"] = p.references;
  j["relocations"] = p.relocations;
  j["forecast"] = to_json(p.modes);
  j["reason"] = p.reason;
  for (const auto& layout : compare) {
    const Result<std::vector<ModeForecast>> f = forecast_layout(r, layout);
    if (!f.ok()) return fail("plan: --compare " + setups_arg(layout) + ": " + f.error());
    std::printf("layout %s:\n", setups_arg(layout).c_str());
    print_forecast(f.value());
    j["compared"].push_back({{"setups", layout}, {"forecast", to_json(f.value())}});
  }
  if (!out_path.empty()) {
    std::ofstream out(out_path);
    out << j.dump(1) << "\n";
    if (!out) return fail("plan: cannot write " + out_path);
    std::printf("wrote %s\n", out_path.c_str());
  }
  return 0;
}

}  // namespace perch::modal::cli
