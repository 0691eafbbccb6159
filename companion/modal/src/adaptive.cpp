// SPDX-License-Identifier: BSD-3-Clause
#include "perch/modal/adaptive.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

namespace perch::modal {

namespace {

std::string join(const std::vector<int>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i)
    s += (i ? "," : "") + std::to_string(v[i]);
  return s;
}

// The measured shapes in the prior's place (adaptive.hpp); returns the MAC per mode.
void apply_identified(const std::map<int, Eigen::Index>& row,
                      const std::vector<IdentifiedMode>& identified, PlanRequest* r) {
  for (const IdentifiedMode& m : identified) {
    r->entry_sigma = std::max(r->entry_sigma, m.max_entry_stderr);
    Eigen::Index col = -1;
    for (size_t c = 0; c < r->modes.size(); ++c) {
      if (r->modes[c] == m.mode) col = static_cast<Eigen::Index>(c);
    }
    if (col < 0) continue;
    double biggest = 0.0;
    std::vector<std::pair<Eigen::Index, double>> measured;
    for (size_t i = 0; i < m.pads.size(); ++i) {
      if (!m.shape[i] || row.count(m.pads[i]) == 0) continue;
      biggest = std::max(biggest, std::abs(*m.shape[i]));
      measured.emplace_back(row.at(m.pads[i]), *m.shape[i]);
    }
    if (!(biggest > 0.0)) continue;
    // Only magnitudes matter to the planner; the data's largest entry is the prior's largest.
    const double scale = r->prior.col(col).cwiseAbs().maxCoeff() / biggest;
    for (const auto& [k, v] : measured)
      r->prior(k, col) = scale * v;
  }
}

double prior_mac(const std::map<int, Eigen::Index>& row, const Eigen::MatrixXd& prior,
                 Eigen::Index col, const IdentifiedMode& m) {
  double pv = 0.0, pp = 0.0, vv = 0.0;
  for (size_t i = 0; i < m.pads.size(); ++i) {
    if (!m.shape[i] || row.count(m.pads[i]) == 0) continue;
    const double p = prior(row.at(m.pads[i]), col);
    pv += p * *m.shape[i];
    pp += p * p;
    vv += *m.shape[i] * *m.shape[i];
  }
  return pp > 0.0 && vv > 0.0 ? pv * pv / (pp * vv) : 0.0;
}

// Vehicles on pads outside the next setup move to its free pads, the nearest first.
std::vector<VehicleOrder> assign(const std::vector<int>& next, const PlanRequest& r,
                                 const std::map<int, Eigen::Index>& row,
                                 const std::map<std::string, int>& vehicle_pad) {
  std::set<int> free(next.begin(), next.end());
  std::vector<VehicleOrder> orders;
  for (const auto& [name, pad] : vehicle_pad) {
    VehicleOrder o;
    o.vehicle = name;
    o.from_pad = pad;
    if (free.count(pad) != 0) {
      o.action = VehicleOrder::Action::kStay;
      o.to_pad = pad;
      free.erase(pad);
    } else {
      o.action = VehicleOrder::Action::kFinish;
    }
    orders.push_back(o);
  }
  for (VehicleOrder& o : orders) {
    if (o.action != VehicleOrder::Action::kFinish || free.empty()) continue;
    const auto at = row.find(o.from_pad);
    const double here = at == row.end() ? 0.0 : r.pos_m[static_cast<size_t>(at->second)];
    int best = *free.begin();
    double best_d = 1e300;
    for (int pad : free) {
      const double d = std::abs(r.pos_m[static_cast<size_t>(row.at(pad))] - here);
      if (d < best_d) {
        best_d = d;
        best = pad;
      }
    }
    o.action = VehicleOrder::Action::kMove;
    o.to_pad = best;
    free.erase(best);
  }
  return orders;
}

}  // namespace

const char* to_string(VehicleOrder::Action action) {
  switch (action) {
    case VehicleOrder::Action::kStay:
      return "stay";
    case VehicleOrder::Action::kMove:
      return "move";
    case VehicleOrder::Action::kFinish:
      return "finish";
  }
  return "?";
}

std::vector<IdentifiedMode> identified_modes(const ModalAnalysis& analysis,
                                             const std::vector<int>& target_modes) {
  std::vector<IdentifiedMode> out;
  for (size_t k = 0; k < analysis.modes.size() && k < target_modes.size(); ++k) {
    const ModeEstimate& e = analysis.modes[k];
    IdentifiedMode m;
    m.mode = target_modes[k];
    m.freq_hz = e.freq_hz;
    m.determined = e.comparison.determined;
    m.pads = e.stitched.locations;
    for (size_t i = 0; i < m.pads.size(); ++i) {
      const bool ok = i >= e.comparison.entry_determined.size() || e.comparison.entry_determined[i];
      m.shape.push_back(ok ? std::optional<double>(e.stitched.shape(static_cast<Eigen::Index>(i)))
                           : std::nullopt);
    }
    for (const SetupModeEstimate& s : e.per_setup) {
      if (s.shape_stderr.size() > 0)
        m.max_entry_stderr = std::max(m.max_entry_stderr, s.shape_stderr.maxCoeff());
    }
    out.push_back(m);
  }
  return out;
}

Result<LayoutDecision> decide_next_setup(const AdaptiveRequest& q) {
  PlanRequest r = q.plan;
  std::map<int, Eigen::Index> row;
  for (size_t i = 0; i < r.pads.size(); ++i)
    row[r.pads[i]] = static_cast<Eigen::Index>(i);
  if (r.pos_m.size() != r.pads.size() || r.prior.rows() != static_cast<Eigen::Index>(r.pads.size()))
    return make_error("the candidates' positions or prior do not match the pads");
  std::set<int> occupied;
  for (const auto& [name, pad] : q.vehicle_pad) {
    if (pad == 0) continue;  // at home
    if (row.count(pad) == 0)
      return make_error("vehicle " + name + " stands on pad " + std::to_string(pad) +
                        ", not a candidate");
    if (!occupied.insert(pad).second)
      return make_error("vehicle " + name + ": pad " + std::to_string(pad) + " has two vehicles");
  }
  if (static_cast<int>(q.vehicle_pad.size()) < r.sensors) {
    return make_error(std::to_string(q.vehicle_pad.size()) + " vehicles for " +
                      std::to_string(r.sensors) + " sensors per setup");
  }
  for (size_t k = 0; k < q.measured.size(); ++k) {
    for (int pad : q.measured[k]) {
      if (row.count(pad) == 0)
        return make_error("measured setup " + std::to_string(k + 1) + ": pad " +
                          std::to_string(pad) + " is not a candidate");
    }
  }

  LayoutDecision d;
  d.identified = q.identified;
  for (IdentifiedMode& m : d.identified) {
    for (size_t c = 0; c < r.modes.size(); ++c) {
      if (r.modes[c] == m.mode)
        m.prior_mac = prior_mac(row, r.prior, static_cast<Eigen::Index>(c), m);
    }
  }
  apply_identified(row, q.identified, &r);
  r.already = q.measured;
  d.entry_sigma = r.entry_sigma;

  std::set<int> measured;
  for (const auto& s : q.measured)
    measured.insert(s.begin(), s.end());
  std::vector<int> remaining;
  for (int pad : r.pads) {
    if (measured.count(pad) == 0) remaining.push_back(pad);
  }
  std::stable_sort(remaining.begin(), remaining.end(), [&](int a, int b) {
    return r.pos_m[static_cast<size_t>(row.at(a))] < r.pos_m[static_cast<size_t>(row.at(b))];
  });
  std::ostringstream why;
  if (!q.measured.empty() && remaining.empty()) {
    d.finished = true;
    d.orders = assign({}, r, row, q.vehicle_pad);
    const Result<std::vector<ModeForecast>> f = forecast_layout(r, q.measured);
    if (f.ok()) d.forecast = f.value();
    d.reason = "every candidate pad measured (" + std::to_string(measured.size()) + " pads in " +
               std::to_string(q.measured.size()) + " setups): finish";
    return d;
  }

  const Result<LayoutPlan> plan = plan_layout(r);
  if (plan.ok() && !plan.value().setups.empty()) {
    const LayoutPlan& p = plan.value();
    d.pads = p.setups.front().pads;
    d.references = q.measured.empty() ? std::vector<int>{} : p.references;
    for (size_t k = 1; k < p.setups.size(); ++k)
      d.rest.push_back(p.setups[k].pads);
    d.forecast = p.modes;
    why << p.reason;
  } else {
    // Fallback: the last setup's pad with the largest smallest (measured) amplitude.
    d.fallback = true;
    Eigen::MatrixXd phi = r.prior;
    for (Eigen::Index m = 0; m < phi.cols(); ++m) {
      const double big = phi.col(m).cwiseAbs().maxCoeff();
      if (big > 0.0) phi.col(m) /= big;
    }
    int ref = 0;
    double best = -1.0;
    for (int pad : q.measured.empty() ? r.pads : q.measured.back()) {
      const double a = phi.row(row.at(pad)).cwiseAbs().minCoeff();
      if (a > best) {
        best = a;
        ref = pad;
      }
    }
    d.pads = {ref};
    d.references = q.measured.empty() ? std::vector<int>{} : std::vector<int>{ref};
    for (int pad : remaining) {
      if (static_cast<int>(d.pads.size()) >= r.sensors) break;
      if (pad != ref) d.pads.push_back(pad);
    }
    std::vector<std::vector<int>> all = q.measured;
    all.push_back(d.pads);
    const Result<std::vector<ModeForecast>> f = forecast_layout(r, all);
    if (f.ok()) d.forecast = f.value();
    why << "no layout of the remaining pads makes every mode identifiable ("
        << (plan.ok() ? std::string("empty plan") : plan.error())
        << "); sweep goes on with reference pad " << ref << " (smallest amplitude " << best << ")";
  }
  d.setup = static_cast<int>(q.measured.size()) + 1;
  d.orders = assign(d.pads, r, row, q.vehicle_pad);
  for (const VehicleOrder& o : d.orders)
    d.relocations += o.action == VehicleOrder::Action::kMove ? 1 : 0;
  if (!d.identified.empty()) {
    why << "; measured at pads " << join(d.identified.front().pads) << ":";
    for (const IdentifiedMode& m : d.identified) {
      why << " mode " << m.mode << " (";
      for (size_t i = 0; i < m.shape.size(); ++i) {
        char cell[16];
        if (m.shape[i]) {
          std::snprintf(cell, sizeof cell, "%.2f", *m.shape[i]);
        } else {
          std::snprintf(cell, sizeof cell, "?");
        }
        why << (i ? " " : "") << cell;
      }
      why << ")";
    }
  }
  for (const IdentifiedMode& m : d.identified) {
    if (m.prior_mac < 0.9)
      why << "; mode " << m.mode << ": prior disagrees with the data (MAC " << m.prior_mac << " at "
          << m.pads.size() << " measured pads)";
  }
  d.reason = "setup " + std::to_string(d.setup) + ": pads " + join(d.pads) + "; " + why.str();
  return d;
}

std::string to_json_line(const LayoutDecision& d) {
  nlohmann::json j;
  j["setup"] = d.setup;
  j["pads"] = d.pads;
  j["references"] = d.references;
  j["rest"] = d.rest;
  j["finished"] = d.finished;
  j["fallback"] = d.fallback;
  j["relocations"] = d.relocations;
  j["entry_sigma"] = d.entry_sigma;
  j["reason"] = d.reason;
  nlohmann::json orders = nlohmann::json::array();
  for (const VehicleOrder& o : d.orders) {
    orders.push_back({{"vehicle", o.vehicle},
                      {"action", to_string(o.action)},
                      {"from_pad", o.from_pad},
                      {"to_pad", o.to_pad}});
  }
  j["orders"] = orders;
  nlohmann::json modes = nlohmann::json::array();
  for (const IdentifiedMode& m : d.identified) {
    nlohmann::json shape = nlohmann::json::array();
    for (const auto& v : m.shape)
      shape.push_back(v ? nlohmann::json(std::round(*v * 1e4) / 1e4) : nlohmann::json(nullptr));
    modes.push_back({{"mode", m.mode},
                     {"freq_hz", std::round(m.freq_hz * 1e3) / 1e3},
                     {"pads", m.pads},
                     {"shape", shape},
                     {"determined", m.determined},
                     {"max_entry_stderr", m.max_entry_stderr},
                     {"prior_mac", std::round(m.prior_mac * 1e4) / 1e4}});
  }
  j["identified"] = modes;
  nlohmann::json forecast = nlohmann::json::array();
  for (const ModeForecast& f : d.forecast) {
    forecast.push_back(
        {{"mode", f.mode},
         {"sign_margin",
          std::isfinite(f.sign_margin) ? nlohmann::json(f.sign_margin) : nlohmann::json(nullptr)},
         {"max_entry_stderr", std::isfinite(f.max_entry_stderr) ? nlohmann::json(f.max_entry_stderr)
                                                                : nlohmann::json(nullptr)},
         {"identifiable", f.identifiable}});
  }
  j["forecast"] = forecast;
  return j.dump();
}

}  // namespace perch::modal
