// SPDX-License-Identifier: BSD-3-Clause
// perch-hil-beam: simulates the relocated-sensor beam experiment and writes one CSV record per
// setup, truth.json (simulation ground truth) and registered_positions.json.
// Run through the dispatcher as `perch-hil beam ARGS`. See hil/structure/README.md.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "perch/modal/mission_log.hpp"
#include "perch/structure/experiment.hpp"
#include "perch/structure/record_csv.hpp"

namespace ps = perch::structure;

namespace {

constexpr const char* kUsage = R"(usage: perch-hil-beam --out DIR [options]
  --setups S              setups, '/'-separated lists of location ids (default 1,2/3,2: the paper's)
  --out DIR               output folder (created)
  --mission-log F         JSON-lines mission log: "landed" / "registered" positions per location
  --locations-m X,Y,...   nominal pad positions along the beam, m (default L/4,L/2,3L/4)
  --length-m L            beam length (default 1.825, the paper's beam)
  --support-m X,Y,...     intermediate supports (a continuous beam; use --modes 40 or more)
  --landing-error-m E     without a mission log: true = nominal + U(-E,E) (default 0)
  --registration-error-m R  registered = true + N(0,R^2) when not in the log (default 0.01)
  --seed N                random seed (default 1)
  --duration-s T          record length per setup (default 600)
  --damping Z             modal damping ratio (default 0.02)
  --excitation K          ambient | hammer | both (default ambient)
  --ambient-psd G         one-sided PSD of each generalised load, N^2/Hz (default 0.001)
  --ambient-band-hz B     band limit of the ambient load (default 60)
  --hammer-impulse-ns J   hammer impulse, N s (default 5)
  --hammer-pos-m X        hammer position (default 0.6)
  --uav-mass-kg M         added mass at each sensor position (default 0: none)
  --clock-offset-s D      node j's clock offset is j*D (default 0.0005)
  --noise-g N             sensor noise, g RMS (default 0.001)
  --anti-alias-hz F       anti-alias cutoff (default 45)
  --sim-rate-hz F         simulation rate (default 1000)
  --modes N               sine functions in the Ritz basis (default 12)
)";

int fail(const std::string& message) {
  std::cerr << "perch-hil-beam: " << message << "\n";
  return 2;
}

bool parse_double(const std::string& s, double* v) {
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size() && std::isfinite(*v);
}

bool parse_list(const std::string& s, std::vector<double>* out) {
  out->clear();
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double v = 0.0;
    if (!parse_double(item, &v)) return false;
    out->push_back(v);
  }
  return !out->empty();
}

nlohmann::json truth_json(const ps::ExperimentConfig& c, const ps::Experiment& ex) {
  nlohmann::json j;
  j["format"] = "perch-beam-truth v1";
  j["beam"] = {{"youngs_modulus_pa", c.beam.youngs_modulus_pa},
               {"second_moment_m4", c.beam.second_moment_m4},
               {"density_kgpm3", c.beam.density_kgpm3},
               {"area_m2", c.beam.area_m2},
               {"length_m", c.beam.length_m},
               {"support_pos_m", c.beam.support_pos_m}};
  j["damping_ratio"] = c.sim.damping_ratio;
  j["uav_mass_kg"] = c.uav_mass_kg;
  j["seed"] = c.seed;
  for (const ps::LocationTruth& lt : ex.locations) {
    j["locations"].push_back({{"location", lt.location},
                              {"nominal_pos_m", lt.nominal_pos_m},
                              {"true_pos_m", lt.true_pos_m},
                              {"registered_pos_m", lt.registered_pos_m}});
  }
  for (size_t s = 0; s < ex.records.size(); ++s) {
    nlohmann::json js;
    js["setup"] = ex.records[s].setup;
    js["file"] = "setup" + std::to_string(ex.records[s].setup) + ".csv";
    js["clipped_samples"] = ex.records[s].clipped_samples;
    for (const ps::SensorPlacement& p : ex.records[s].sensors) {
      js["sensors"].push_back({{"name", p.name},
                               {"location", p.location},
                               {"true_pos_m", p.true_pos_m},
                               {"clock_offset_s", p.clock_offset_s}});
    }
    const size_t n_report = std::min<size_t>(4, ex.truth[s].frequency_hz.size());
    for (size_t i = 0; i < n_report; ++i) {
      js["modes"].push_back({{"frequency_hz", ex.truth[s].frequency_hz[i]},
                             {"shape_at_sensors", ex.truth[s].shape_at_sensor[i]}});
    }
    j["setups"].push_back(js);
  }
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  ps::ExperimentConfig c;
  c.clock_offset_step_s = 0.0005;
  std::string out_dir;
  std::string mission_path;
  std::string setups_spec = "1,2/3,2";
  std::string excitation = "ambient";

  std::map<std::string, std::function<bool(const std::string&)>> options;
  auto number = [](double* target) {
    return [target](const std::string& v) { return parse_double(v, target); };
  };
  options["--setups"] = [&](const std::string& v) {
    setups_spec = v;
    return true;
  };
  options["--out"] = [&](const std::string& v) {
    out_dir = v;
    return !v.empty();
  };
  options["--mission-log"] = [&](const std::string& v) {
    mission_path = v;
    return !v.empty();
  };
  bool locations_given = false;
  options["--locations-m"] = [&](const std::string& v) {
    locations_given = true;
    return parse_list(v, &c.nominal_pos_m);
  };
  options["--length-m"] = number(&c.beam.length_m);
  options["--support-m"] = [&](const std::string& v) {
    return parse_list(v, &c.beam.support_pos_m);
  };
  options["--landing-error-m"] = number(&c.landing_error_m);
  options["--registration-error-m"] = number(&c.registration_error_m);
  options["--seed"] = [&](const std::string& v) {
    double s = 0.0;
    if (!parse_double(v, &s) || s < 0.0 || s != std::floor(s)) return false;
    c.seed = static_cast<uint64_t>(s);
    return true;
  };
  options["--duration-s"] = number(&c.sim.duration_s);
  options["--damping"] = number(&c.sim.damping_ratio);
  options["--excitation"] = [&](const std::string& v) {
    excitation = v;
    return v == "ambient" || v == "hammer" || v == "both";
  };
  options["--ambient-psd"] = number(&c.excitation.ambient_psd_n2phz);
  options["--ambient-band-hz"] = number(&c.excitation.ambient_band_hz);
  options["--hammer-impulse-ns"] = number(&c.excitation.hammer_impulse_ns);
  options["--hammer-pos-m"] = number(&c.excitation.hammer_pos_m);
  options["--uav-mass-kg"] = number(&c.uav_mass_kg);
  options["--clock-offset-s"] = number(&c.clock_offset_step_s);
  options["--noise-g"] = number(&c.node.noise_rms_g);
  options["--anti-alias-hz"] = number(&c.node.anti_alias_cutoff_hz);
  options["--sim-rate-hz"] = number(&c.sim.sim_rate_hz);
  double modes = c.basis_size;
  options["--modes"] = number(&modes);

  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (key == "-h" || key == "--help") {
      std::cout << kUsage;
      return 0;
    }
    const auto it = options.find(key);
    if (it == options.end()) return fail("unknown option " + key + "\n" + kUsage);
    if (i + 1 >= argc) return fail("option " + key + " needs a value");
    const std::string value = argv[++i];
    if (!it->second(value)) return fail("bad value \"" + value + "\" for " + key);
  }
  if (out_dir.empty()) return fail(std::string("--out is required\n") + kUsage);
  c.basis_size = static_cast<int>(modes);
  if (!locations_given) {
    const double l = c.beam.length_m;
    c.nominal_pos_m = {l / 4.0, l / 2.0, 3.0 * l / 4.0};
  }
  c.excitation.ambient = excitation != "hammer";
  c.excitation.hammer = excitation != "ambient";
  std::string error;
  if (!ps::parse_setups(setups_spec, &c.setups, &error)) return fail("--setups: " + error);

  ps::MissionPositions mission;
  const ps::MissionPositions* mission_ptr = nullptr;
  if (!mission_path.empty()) {
    const auto log = perch::modal::load_mission_logs({mission_path});
    if (!log.ok()) return fail(log.error());
    std::map<int, double> pads;  // location -> the pad's landing point (nominal)
    for (size_t i = 0; i < c.nominal_pos_m.size(); ++i)
      pads[static_cast<int>(i + 1)] = c.nominal_pos_m[i];
    const auto registered = perch::modal::registered_positions(log.value(), pads);
    if (!registered.ok()) return fail(mission_path + ": " + registered.error());
    mission.true_pos_m = log.value().landed;
    mission.registered_pos_m = registered.value();
    mission_ptr = &mission;
  }
  if (const std::string why = ps::validate(c, mission_ptr); !why.empty()) return fail(why);

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) return fail("cannot create " + out_dir + ": " + ec.message());

  const ps::Experiment ex = ps::run_experiment(c, mission_ptr);
  for (const ps::SetupRecord& r : ex.records) {
    const std::string path = out_dir + "/setup" + std::to_string(r.setup) + ".csv";
    std::ofstream out(path);
    ps::write_record_csv(out, r);
    if (!out) return fail("cannot write " + path);
    std::cout << "wrote " << path << " (" << r.acc_mps2.front().size() << " samples, "
              << r.clipped_samples << " clipped)\n";
  }
  {
    std::ofstream out(out_dir + "/truth.json");
    out << truth_json(c, ex).dump(2) << "\n";
  }
  // Two position files in the format perch-modal reads: what registration measured, and the
  // ground truth (for scoring the identification with the true positions).
  for (const bool registered : {true, false}) {
    nlohmann::json j;
    j["format"] = "perch-positions v1";
    for (const ps::LocationTruth& lt : ex.locations) {
      j["positions"].push_back(
          {{"location", lt.location},
           {"pos_along_beam_m", registered ? lt.registered_pos_m : lt.true_pos_m}});
    }
    const std::string path =
        out_dir + (registered ? "/registered_positions.json" : "/true_positions.json");
    std::ofstream out(path);
    out << j.dump(2) << "\n";
    if (!out) return fail("cannot write " + path);
  }
  std::cout << "wrote " << out_dir
            << "/truth.json, registered_positions.json, true_positions.json\n";
  return 0;
}
