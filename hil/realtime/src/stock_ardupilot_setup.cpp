// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/stock_ardupilot_setup.hpp"

#include "perch/companion/latency_hold.hpp"
#include "perch/companion/link_core.hpp"
#include "perch/companion/plnd_check.hpp"

namespace perch::hil {

std::vector<std::string> apply_stock_ardupilot_params(fc::ParamStore& params,
                                                      const Eigen::Vector3d& lever_arm_body_m) {
  // What `run` and `mission` hold by default, on the pty's nominal baud.
  companion::LinkConfig link;
  link.hold_mode = companion::HoldMode::kAuto;
  link.hold.total_latency_us = companion::kDefaultHoldLatencyUs;
  const companion::PlndCheckConfig c = companion::plnd_check_config(lever_arm_body_m, link, 921600);
  std::vector<std::string> refused;
  for (const companion::PlndRule& r : companion::plnd_rules(c.expect)) {
    const fc::ParamSetResult set = params.set(r.name, r.expected);
    if (set != fc::ParamSetResult::ok)
      refused.push_back(r.name + ": " + std::string(fc::to_string(set)));
  }
  return refused;
}

}  // namespace perch::hil
