// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/scenario_params.hpp"

#include <string>

#include "perch/fc/ac_precland.hpp"
#include "perch/fc/precland_host.hpp"
#include "perch/fw/params.hpp"
#include "perch/hil/scenario_setup.hpp"

namespace perch::hil {
namespace {

/// The controller's table plus the precision landing's of `kind`.
struct Tables {
  fc::FlightController fc;
  fc::PrecLandHost perch{Eigen::Vector3d::Zero()};
  fc::AcPrecLand ardupilot;
  fc::ParamStore store;
  Tables(const Scenario& s, FcKind kind) : fc(fc_params(s)) {
    store.add(fc.param_source());
    store.add(kind == FcKind::ardupilot ? ardupilot.param_source() : perch.param_source());
  }
};

}  // namespace

std::vector<util::Error> apply_scenario_params(const Scenario& s, fc::ParamStore& store,
                                               FcKind kind) {
  std::vector<util::Error> errors;
  if (kind == FcKind::perch) store.set("PLND_EST_MODE", static_cast<double>(s.estimator));
  for (const ParamOverride& p : s.params) {
    if (const char* now = fw::renamed_param(p.name.c_str())) {
      // Refused, not mapped: a file written for the old name meant perch's
      // parameter, and PLND_YAW_ALIGN is also ArduCopter's (the sensor's yaw, cdeg).
      errors.push_back({s.source, p.line, "params." + p.name,
                        std::string("renamed to ") + now + " (perch's former name)"});
      continue;
    }
    const fc::ParamSetResult r = store.set(p.name, p.value);
    if (r == fc::ParamSetResult::ok) continue;
    std::string problem = std::string(fc::to_string(r));
    if (const auto i = store.find(p.name)) {
      const fc::ParamInfo& info = store.info(*i);
      problem += " (range " + std::to_string(info.min) + " to " + std::to_string(info.max) +
                 (info.unit.empty() ? "" : " " + info.unit) + ")";
    } else {
      const FcKind other = kind == FcKind::perch ? FcKind::ardupilot : FcKind::perch;
      if (Tables(s, other).store.find(p.name)) continue;  // the other kind's parameter
      problem =
          "unknown parameter (not in the flight controller's, the firmware library's or "
          "ArduCopter's PLND_* table)";
    }
    errors.push_back({s.source, p.line, "params." + p.name, problem});
  }
  return errors;
}

std::vector<util::Error> check_scenario_params(const Scenario& s) {
  std::vector<util::Error> errors;
  for (const FcKind kind : {FcKind::perch, FcKind::ardupilot}) {
    Tables t(s, kind);
    for (util::Error& e : apply_scenario_params(s, t.store, kind)) {
      bool seen = false;
      for (const util::Error& o : errors)
        seen = seen || (o.key == e.key && o.line == e.line);
      if (!seen) errors.push_back(std::move(e));
    }
  }
  return errors;
}

}  // namespace perch::hil
