// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/layout_station.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include <nlohmann/json.hpp>

namespace perch::hil {
namespace {

structure::SurveyConfig survey_config(const WorldConfig& world, const LayoutStationOptions& o,
                                      const std::vector<double>& along_m, std::uint64_t seed) {
  structure::SurveyConfig c;
  c.beam.length_m = world.structure.length_m;
  c.beam.support_pos_m = o.support_m;
  if (!o.support_m.empty()) c.basis_size = 40;
  c.nominal_pos_m = along_m;
  c.target_modes = o.target_modes;
  c.sim.duration_s = o.record_s;
  c.analysis.welch.segment_length = o.segment_length;
  c.seed = seed;
  return c;
}

std::vector<std::pair<double, std::string>> pads_along(const WorldConfig& world) {
  const Eigen::Isometry3d structure_from_site = world.structure.site_from_structure().inverse();
  std::vector<std::pair<double, std::string>> pads;
  for (const WorldPad& p : world.pads)
    pads.emplace_back((structure_from_site * p.pos_site_ned_m).x(), p.name);
  std::sort(pads.begin(), pads.end());
  return pads;
}

std::vector<double> firsts(const std::vector<std::pair<double, std::string>>& v) {
  std::vector<double> out;
  for (const auto& p : v)
    out.push_back(p.first);
  return out;
}

}  // namespace

LayoutStation::LayoutStation(const WorldConfig& world, const LayoutStationOptions& options,
                             std::uint64_t seed)
    : along_m_(firsts(pads_along(world))),
      survey_(survey_config(world, options, along_m_, seed)),
      rng_(seed * 7919ULL + 23ULL) {
  for (const auto& p : pads_along(world))
    names_.push_back(p.second);
  registration_sigma_m_ = options.registration_error_m;
}

std::map<std::string, mission::LayoutOrder> LayoutStation::poll(
    const std::vector<StationVehicle>& vehicles) {
  std::map<std::string, mission::LayoutOrder> orders;
  if (done_) return orders;
  // The last round's vehicles must have acted on their orders first.
  waiting_.erase(std::remove_if(waiting_.begin(), waiting_.end(),
                                [&](const std::string& name) {
                                  for (const StationVehicle& v : vehicles) {
                                    if (v.name == name) return !v.in_replan || v.finished;
                                  }
                                  return true;
                                }),
                 waiting_.end());
  if (!waiting_.empty()) return orders;
  std::map<std::string, int> vehicle_pad;
  for (const StationVehicle& v : vehicles) {
    if (v.finished) continue;
    if (!v.in_replan) return orders;
    const auto it = std::find(names_.begin(), names_.end(), v.location);
    const int pad = it == names_.end() ? 0 : static_cast<int>(it - names_.begin()) + 1;
    vehicle_pad[v.name] = pad;
    if (pad > 0) {
      const double truth = v.true_along_m.value_or(along_m_[static_cast<size_t>(pad - 1)]);
      std::normal_distribution<double> reg(0.0, registration_sigma_m_);
      survey_.set_position(pad, truth, truth + reg(rng_));
    }
  }
  if (vehicle_pad.empty()) return orders;

  std::vector<int> setup;
  for (const auto& [name, pad] : vehicle_pad) {
    if (pad > 0) setup.push_back(pad);
  }
  std::sort(setup.begin(), setup.end());
  std::string error;
  const modal::Result<int> measured = survey_.measure(setup);
  if (!measured.ok())
    error = "setup " + std::to_string(survey_.setups().size() + 1) + ": " + measured.error();
  modal::Result<modal::LayoutDecision> decision =
      error.empty() ? survey_.decide(vehicle_pad)
                    : modal::Result<modal::LayoutDecision>(modal::make_error(error));
  nlohmann::json line;
  if (!decision.ok()) {
    // Nothing sensible to plan: every vehicle finishes, and the log says why.
    done_ = true;
    line = {{"setup", 0}, {"finished", true}, {"error", decision.error()}};
    text_.push_back("layout: every vehicle finishes: " + decision.error());
    for (const auto& [name, pad] : vehicle_pad) {
      mission::LayoutOrder o;
      o.action = mission::LayoutOrder::Action::kFinish;
      o.reason = "layout station: " + decision.error();
      o.plan_json = line.dump();
      orders[name] = o;
    }
  } else {
    const modal::LayoutDecision& d = decision.value();
    done_ = d.finished;
    std::string t = "layout after " + std::to_string(survey_.setups().size()) + " setup(s):";
    for (const modal::VehicleOrder& vo : d.orders) {
      t += " " + vo.vehicle + " " + modal::to_string(vo.action);
      if (vo.action == modal::VehicleOrder::Action::kMove)
        t += " " + (vo.from_pad > 0 ? names_[static_cast<size_t>(vo.from_pad - 1)] : "home") +
             "->" + names_[static_cast<size_t>(vo.to_pad - 1)];
    }
    text_.push_back(t + "; why: " + d.reason);
    const std::string plan = modal::to_json_line(d);
    line = nlohmann::json::parse(plan);
    for (const modal::VehicleOrder& vo : d.orders) {
      mission::LayoutOrder o;
      o.setup = d.setup;
      o.reason = d.reason;
      o.plan_json = plan;
      switch (vo.action) {
        case modal::VehicleOrder::Action::kStay:
          o.action = mission::LayoutOrder::Action::kStay;
          break;
        case modal::VehicleOrder::Action::kMove:
          o.action = mission::LayoutOrder::Action::kMove;
          o.location = names_[static_cast<size_t>(vo.to_pad - 1)];
          break;
        case modal::VehicleOrder::Action::kFinish:
          o.action = mission::LayoutOrder::Action::kFinish;
          break;
      }
      orders[vo.vehicle] = o;
    }
  }
  line["measured_setups"] = survey_.setups();
  decisions_.push_back(line.dump());
  for (const auto& [name, o] : orders)
    waiting_.push_back(name);
  return orders;
}

std::vector<std::string> LayoutStation::text() const {
  std::vector<std::string> out = text_;
  const modal::Result<modal::ModalAnalysis> a = survey_.analyse();
  if (!a.ok()) {
    out.push_back("identification: " + a.error());
    return out;
  }
  for (const modal::ModeEstimate& m : a.value().modes) {
    const modal::TheoryComparison& c = m.comparison;
    const double f_true = survey_.true_frequency_hz(m.index - 1);
    char buf[200];
    if (c.determined) {
      std::snprintf(buf, sizeof buf,
                    "identified mode %d: %.3f Hz (model %.3f, %+.2f %%), MAC %.4f, max shape "
                    "error %.3f (registered positions, theory of the simply supported beam)",
                    m.index, m.freq_hz, f_true, (m.freq_hz / f_true - 1.0) * 100.0, c.mac,
                    c.max_abs_error);
    } else {
      std::snprintf(buf, sizeof buf, "identified mode %d: %.3f Hz, stitching undetermined: %s",
                    m.index, m.freq_hz, c.undetermined_reason.c_str());
    }
    out.push_back(buf);
  }
  return out;
}

std::string LayoutStation::final_identification() const {
  nlohmann::json j;
  j["setups"] = survey_.setups();
  j["true_pos_m"] = survey_.true_pos_m();
  j["registered_pos_m"] = survey_.registered_pos_m();
  const modal::Result<modal::ModalAnalysis> a = survey_.analyse();
  if (!a.ok()) {
    j["error"] = a.error();
    return j.dump();
  }
  nlohmann::json modes = nlohmann::json::array();
  for (const modal::ModeEstimate& m : a.value().modes) {
    const modal::TheoryComparison& c = m.comparison;
    const int k = static_cast<int>(modes.size());
    const double f_true = survey_.true_frequency_hz(k);
    modes.push_back({{"mode", m.index},
                     {"freq_hz", m.freq_hz},
                     {"model_freq_hz", f_true},
                     {"freq_error_pct", (m.freq_hz / f_true - 1.0) * 100.0},
                     {"determined", c.determined},
                     {"mac", c.determined ? nlohmann::json(c.mac) : nlohmann::json(nullptr)},
                     {"max_shape_error",
                      c.determined ? nlohmann::json(c.max_abs_error) : nlohmann::json(nullptr)},
                     {"locations", c.locations}});
  }
  j["modes"] = modes;
  return j.dump();
}

}  // namespace perch::hil
