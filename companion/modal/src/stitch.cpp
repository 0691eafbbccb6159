// SPDX-License-Identifier: BSD-3-Clause
#include "perch/modal/stitch.hpp"

#include <cmath>
#include <map>
#include <string>

namespace perch::modal {

const char* to_string(ScaleMethod method) {
  switch (method) {
    case ScaleMethod::kAnchor:
      return "anchor";
    case ScaleMethod::kReference:
      return "reference";
    case ScaleMethod::kModalPower:
      return "modal_power";
    case ScaleMethod::kCombined:
      return "combined";
  }
  return "?";
}

namespace {

struct Placed {
  std::vector<double> values;  // scaled values of the setups that measured the location
  std::vector<double> se;      // their standard errors (0: unknown)
  double mean() const {
    double s = 0.0;
    for (double v : values)
      s += v;
    return s / static_cast<double>(values.size());
  }
  double mean_se() const {
    double s = 0.0;
    for (double e : se)
      s += e * e;
    return std::sqrt(s) / static_cast<double>(se.size());
  }
};

// The reference fit of setup s against the placed locations (stitch.hpp, estimate 1).
struct ReferenceFit {
  bool shares = false;
  double num = 0.0, den = 0.0;
  double var_num = 0.0;    // variance of N
  double var_scale = 0.0;  // variance of N / D
};

ReferenceFit fit_reference(const SetupShape& s, const std::map<int, Placed>& global, bool has_se) {
  ReferenceFit r;
  for (size_t i = 0; i < s.locations.size(); ++i) {
    const auto it = global.find(s.locations[i]);
    if (it == global.end()) continue;
    r.shares = true;
    const double phi = s.shape(static_cast<Eigen::Index>(i));
    r.num += it->second.mean() * phi;
    r.den += phi * phi;
  }
  if (!has_se || !(r.den > 0.0)) return r;
  const double c = r.num / r.den;
  for (size_t i = 0; i < s.locations.size(); ++i) {
    const auto it = global.find(s.locations[i]);
    if (it == global.end()) continue;
    const double phi = s.shape(static_cast<Eigen::Index>(i));
    const double g = it->second.mean();
    const double se_phi = s.stderr_(static_cast<Eigen::Index>(i));
    const double se_g = it->second.mean_se();
    r.var_num += std::pow(g * se_phi, 2) + std::pow(phi * se_g, 2);
    r.var_scale += std::pow(phi * se_g, 2) + std::pow((g - 2.0 * c * phi) * se_phi, 2);
  }
  r.var_scale /= r.den * r.den;
  return r;
}

}  // namespace

Result<StitchedShape> stitch(const std::vector<SetupShape>& setups, double weak_reference) {
  if (setups.empty()) return make_error("no setup to stitch");
  const size_t n = setups.size();
  StitchedShape out;
  out.scale.assign(n, 0.0);
  out.scale_rel_stderr.assign(n, 0.0);
  out.reference_scale.assign(n, 0.0);
  out.power_scale.assign(n, 0.0);
  out.reference_weight.assign(n, 1.0);
  out.reference_strength.assign(n, 0.0);
  out.weak_reference.assign(n, false);
  out.method.assign(n, ScaleMethod::kReference);
  out.sign_undetermined.assign(n, false);
  out.method[0] = ScaleMethod::kAnchor;
  bool power_known = true, power_se_known = true, se_known = true;
  for (const SetupShape& s : setups) {
    if (static_cast<size_t>(s.shape.size()) != s.locations.size()) {
      return make_error("setup " + std::to_string(s.setup) +
                        ": shape and locations differ in size");
    }
    power_known = power_known && s.modal_amplitude > 0.0;
    power_se_known = power_se_known && s.log_amplitude_stderr > 0.0;
    se_known = se_known && s.stderr_.size() == s.shape.size() && s.stderr_.maxCoeff() > 0.0;
  }
  const bool combine = power_known && power_se_known && se_known;
  std::map<int, Placed> global;
  std::vector<bool> placed(n, false);
  std::vector<size_t> order;
  auto place = [&](size_t k, double c) {
    order.push_back(k);
    const SetupShape& s = setups[k];
    for (size_t i = 0; i < s.locations.size(); ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      Placed& p = global[s.locations[i]];
      p.values.push_back(c * s.shape(ii));
      p.se.push_back(se_known ? std::abs(c) * s.stderr_(ii) : 0.0);
    }
    out.scale[k] = c;
    placed[k] = true;
  };
  // a_k = m_k / ||phi_k||, the absolute size of setup k's unit-max shape.
  auto absolute = [&](size_t k) { return setups[k].modal_amplitude / setups[k].shape.norm(); };

  const double max0 = setups[0].shape.cwiseAbs().maxCoeff();
  if (!(max0 > 0.0)) return make_error("setup " + std::to_string(setups[0].setup) + ": zero shape");
  place(0, 1.0 / max0);
  out.reference_scale[0] = out.scale[0];
  out.reference_strength[0] = 1.0;

  // Chain: repeatedly place the first unplaced setup that shares a location with the placed.
  for (size_t round = 1; round < n; ++round) {
    bool progressed = false;
    for (size_t k = 1; k < n && !progressed; ++k) {
      if (placed[k]) continue;
      const ReferenceFit r = fit_reference(setups[k], global, se_known);
      if (!r.shares) continue;
      const double max_k = setups[k].shape.cwiseAbs().maxCoeff();
      out.reference_strength[k] = max_k > 0.0 ? std::sqrt(r.den) / max_k : 0.0;
      out.weak_reference[k] = out.reference_strength[k] < weak_reference;
      out.sign_undetermined[k] = se_known && r.num * r.num < 9.0 * r.var_num;
      if (!(r.den > 0.0) && !power_known) {
        return make_error("setup " + std::to_string(setups[k].setup) +
                          ": zero shape at the reference locations, cannot scale");
      }
      const double c_ref = r.den > 0.0 ? r.num / r.den : 0.0;
      const double sign = r.num < 0.0 ? -1.0 : 1.0;
      out.reference_scale[k] = c_ref;
      double c = c_ref;
      if (power_known) {
        const double c_pow = sign * absolute(k) / absolute(0) * out.scale[0];
        out.power_scale[k] = c_pow;
        const double var_pow = std::pow(setups[k].log_amplitude_stderr, 2) +
                               std::pow(setups[0].log_amplitude_stderr, 2);
        if (combine) {
          // var_ref = 0: the shared entries are the shapes' normalising entries (their
          // errors live in the other entries), so the reference scale is exact.
          const double var_ref = c_ref != 0.0 ? r.var_scale / (c_ref * c_ref) : 0.0;
          out.method[k] = ScaleMethod::kCombined;
          if (c_ref != 0.0 && !(var_ref > 0.0)) {
            out.reference_weight[k] = 1.0;
          } else {
            const double w_ref = c_ref != 0.0 ? 1.0 / var_ref : 0.0;
            const double w_pow = 1.0 / var_pow;
            const double log_c = (w_ref > 0.0 ? w_ref * std::log(std::abs(c_ref)) : 0.0) +
                                 w_pow * std::log(std::abs(c_pow));
            c = sign * std::exp(log_c / (w_ref + w_pow));
            out.reference_weight[k] = w_ref / (w_ref + w_pow);
            out.scale_rel_stderr[k] = 1.0 / std::sqrt(w_ref + w_pow);
          }
        } else if (out.weak_reference[k]) {
          c = c_pow;
          out.reference_weight[k] = 0.0;
          out.scale_rel_stderr[k] = std::sqrt(var_pow);
          out.method[k] = ScaleMethod::kModalPower;
        }
      }
      if (out.method[k] == ScaleMethod::kReference && se_known && c_ref != 0.0) {
        out.scale_rel_stderr[k] = std::sqrt(r.var_scale) / std::abs(c_ref);
      }
      place(k, c);
      progressed = true;
    }
    if (!progressed) {
      for (size_t k = 0; k < n; ++k) {
        if (!placed[k]) {
          return make_error("setup " + std::to_string(setups[k].setup) +
                            " shares no location with the other setups");
        }
      }
    }
  }

  AssembledShape a = assemble(setups, out.scale, order);
  out.locations = std::move(a.locations);
  out.shape = std::move(a.values);
  Eigen::Index big = 0;
  out.shape.cwiseAbs().maxCoeff(&big);
  out.shape /= out.shape(big);
  return out;
}

AssembledShape assemble(const std::vector<SetupShape>& setups, const std::vector<double>& scale,
                        const std::vector<size_t>& order) {
  std::map<int, Placed> global;
  for (size_t k : order) {
    const SetupShape& s = setups[k];
    for (size_t i = 0; i < s.locations.size(); ++i) {
      global[s.locations[i]].values.push_back(scale[k] * s.shape(static_cast<Eigen::Index>(i)));
    }
  }
  AssembledShape out;
  out.values.resize(static_cast<Eigen::Index>(global.size()));
  Eigen::Index i = 0;
  for (const auto& [loc, p] : global) {
    out.locations.push_back(loc);
    out.values(i++) = p.mean();
  }
  return out;
}

}  // namespace perch::modal
