#include "perch/hil/scenario_params.hpp"

#include <string>

#include "perch/fc/precland_host.hpp"
#include "perch/hil/scenario_setup.hpp"

namespace perch::hil {

std::vector<ScenarioError> apply_scenario_params(const Scenario& s, fc::ParamStore& store) {
  std::vector<ScenarioError> errors;
  store.set("PLND_EST_MODE", static_cast<double>(s.estimator));
  for (const ParamOverride& p : s.params) {
    const fc::ParamSetResult r = store.set(p.name, p.value);
    if (r == fc::ParamSetResult::ok) continue;
    std::string problem = std::string(fc::to_string(r));
    if (const auto i = store.find(p.name)) {
      const fc::ParamInfo& info = store.info(*i);
      problem += " (range " + std::to_string(info.min) + " to " + std::to_string(info.max) +
                 (info.unit.empty() ? "" : " " + info.unit) + ")";
    } else {
      problem = "unknown parameter (not in the flight controller's or PLND_* table)";
    }
    errors.push_back({s.source, p.line, "params." + p.name, problem});
  }
  return errors;
}

std::vector<ScenarioError> check_scenario_params(const Scenario& s) {
  fc::FlightController fc(fc_params(s));
  fc::PrecLandHost precland(Eigen::Vector3d::Zero());
  fc::ParamStore store;
  store.add(fc.param_source());
  store.add(precland.param_source());
  return apply_scenario_params(s, store);
}

}  // namespace perch::hil
