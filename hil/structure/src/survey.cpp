// SPDX-License-Identifier: BSD-3-Clause
#include "perch/structure/survey.hpp"

#include <sstream>

#include "perch/modal/record.hpp"
#include "perch/structure/record_csv.hpp"

namespace perch::structure {

Survey::Survey(SurveyConfig config)
    : config_(std::move(config)), modes_(BeamModes::build(config_.beam, config_.basis_size, {})) {
  config_.analysis.peaks.max_modes = 0;  // every prominent peak: the targets are the lowest
}

void Survey::set_position(int pad, double true_pos_m, double registered_pos_m) {
  true_pos_m_.emplace(pad, true_pos_m);
  registered_pos_m_.emplace(pad, registered_pos_m);
}

modal::Result<int> Survey::measure(const std::vector<int>& pads) {
  const int n = static_cast<int>(config_.nominal_pos_m.size());
  std::vector<SensorPlacement> sensors;
  for (size_t j = 0; j < pads.size(); ++j) {
    const int pad = pads[j];
    if (pad < 1 || pad > n)
      return modal::make_error("pad " + std::to_string(pad) + " is not a candidate");
    const auto it = true_pos_m_.find(pad);
    if (it == true_pos_m_.end())
      return modal::make_error("pad " + std::to_string(pad) + ": no sensor position");
    SensorPlacement p;
    p.name = "s" + std::to_string(j + 1);
    p.location = pad;
    p.nominal_pos_m = config_.nominal_pos_m[static_cast<size_t>(pad - 1)];
    p.true_pos_m = it->second;
    sensors.push_back(p);
  }
  const int setup = static_cast<int>(setups_.size()) + 1;
  const SetupRecord rec =
      simulate_setup(setup, modes_, sensors, config_.node, config_.excitation, config_.sim,
                     config_.seed * 1000003ULL + static_cast<std::uint64_t>(setup));
  std::stringstream csv;
  write_record_csv(csv, rec);
  modal::Result<modal::Record> parsed =
      modal::parse_record(csv, "setup" + std::to_string(setup) + ".csv");
  if (!parsed.ok()) return parsed.error_detail();
  setups_.push_back(pads);
  records_.push_back(std::move(parsed).value());
  return setup;
}

modal::Result<modal::ModalAnalysis> Survey::analyse() const {
  if (records_.empty()) return modal::make_error("no setup measured");
  modal::AnalysisOptions o = config_.analysis;
  o.theory.length_m = config_.beam.length_m;
  o.positions_source = "registered";
  return modal::analyse(records_, registered_pos_m_, o);
}

modal::Result<modal::LayoutDecision> Survey::decide(
    const std::map<std::string, int>& vehicle_pad) const {
  modal::AdaptiveRequest q;
  modal::BeamTheory prior;
  prior.length_m = config_.beam.length_m;
  for (size_t i = 0; i < config_.nominal_pos_m.size(); ++i)
    q.plan.pads.push_back(static_cast<int>(i + 1));
  q.plan.pos_m = config_.nominal_pos_m;
  q.plan.modes = config_.target_modes;
  q.plan.sensors = config_.sensors;
  q.plan.entry_sigma = config_.entry_sigma;
  q.plan.z_min = config_.z_min;
  q.plan.prior = modal::beam_prior(prior, q.plan.pos_m, q.plan.modes);
  q.measured = setups_;
  q.vehicle_pad = vehicle_pad;
  std::string note;
  if (!records_.empty()) {
    const modal::Result<modal::ModalAnalysis> a = analyse();
    if (a.ok()) {
      q.identified = modal::identified_modes(a.value(), config_.target_modes);
    } else {
      note = "; identification failed (" + a.error() + "): prior only";
    }
  }
  modal::Result<modal::LayoutDecision> d = modal::decide_next_setup(q);
  if (!d.ok() || note.empty()) return d;
  modal::LayoutDecision out = std::move(d).value();
  out.reason += note;
  return out;
}

}  // namespace perch::structure
