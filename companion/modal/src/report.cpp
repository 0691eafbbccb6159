// SPDX-License-Identifier: BSD-3-Clause
#include "perch/modal/report.hpp"

#include <cstdio>

namespace perch::modal {

namespace {
std::vector<double> to_vec(const Eigen::VectorXd& v) {
  return {v.data(), v.data() + v.size()};
}
}  // namespace

nlohmann::json to_json(const ModalAnalysis& a, const AnalysisOptions& o,
                       const std::vector<std::string>& record_paths, bool include_spectra) {
  nlohmann::json j;
  j["format"] = "perch-modal v1";
  j["records"] = record_paths;
  j["options"] = {{"segment_length", o.welch.segment_length},
                  {"overlap", o.welch.overlap},
                  {"window", to_string(o.welch.window)},
                  {"min_prominence_db", o.peaks.min_prominence_db},
                  {"max_modes", o.peaks.max_modes},
                  {"f_min_hz", o.peaks.f_min_hz},
                  {"extrapolate", o.extrapolate},
                  {"shape_average", o.shape_average},
                  {"beam_length_m", o.theory.length_m}};
  for (const auto& [lo, hi] : o.peaks.bands_hz)
    j["options"]["bands_hz"].push_back({lo, hi});
  j["sample_rate_hz"] = a.sample_rate_hz;
  j["resolution_hz"] = a.resolution_hz;
  j["warnings"] = a.warnings;
  for (const ModeEstimate& m : a.modes) {
    nlohmann::json jm;
    jm["mode"] = m.index;
    jm["frequency_hz"] = m.freq_hz;
    if (m.damping_setups > 0) jm["damping_ratio"] = m.damping_ratio;
    for (size_t k = 0; k < m.per_setup.size(); ++k) {
      const SetupModeEstimate& e = m.per_setup[k];
      nlohmann::json js = {
          {"setup", e.setup},
          {"frequency_hz", e.freq_hz},
          {"locations", e.locations},
          {"shape", to_vec(e.shape)},
          {"phase_scatter_deg", e.phase_scatter_deg},
          {"stitch_scale", m.stitched.scale[k]},
          {"reference_strength", m.stitched.reference_strength[k]},
          {"weak_reference", static_cast<bool>(m.stitched.weak_reference[k])},
          {"scale_method", to_string(m.stitched.method[k])},
          {"sign_undetermined", static_cast<bool>(m.stitched.sign_undetermined[k])},
          {"shape_stderr", to_vec(e.shape_stderr)},
          {"modal_level_mps2_sq_per_hz", e.modal_level},
          {"modal_level_log_stderr", e.log_level_stderr},
          {"stitch_scale_log_stderr", m.stitched.scale_rel_stderr[k]},
          {"reference_scale", m.stitched.reference_scale[k]},
          {"power_scale", m.stitched.power_scale[k]},
          {"reference_weight", m.stitched.reference_weight[k]}};
      js["peak_line_hz"] = a.setups[k].singular.freq_hz[static_cast<size_t>(e.peak_line)];
      if (e.damping.ok) {
        js["half_power_damping_ratio"] = e.damping.ratio;
        js["half_power_hz"] = {e.damping.f_lo_hz, e.damping.f_hi_hz};
      }
      if (e.fit.ok) {
        js["fit_frequency_hz"] = e.fit.freq_hz;
        js["fit_damping_ratio"] = e.fit.damping_ratio;
        js["fit_lines"] = e.fit.lines;
      }
      jm["setups"].push_back(js);
    }
    const TheoryComparison& c = m.comparison;
    // An undetermined entry has no value: null, never a number that looks measured.
    auto entry = [&](size_t i, double v) -> nlohmann::json {
      return c.entry_determined[i] ? nlohmann::json(v) : nlohmann::json(nullptr);
    };
    nlohmann::json stitched_shape = nlohmann::json::array();
    for (size_t i = 0; i < c.locations.size(); ++i)
      stitched_shape.push_back(entry(i, c.experiment(static_cast<Eigen::Index>(i))));
    jm["stitching"] = c.determined ? "determined" : "undetermined";
    jm["stitched"] = {{"locations", c.locations}, {"shape", stitched_shape}};
    jm["theory"] = {
        {"mode", c.theory_mode},
        {"frequency_hz", c.theory_freq_hz},
        {"frequency_error_pct", c.freq_error_pct},
        {"mac", c.determined ? nlohmann::json(c.mac) : nlohmann::json(nullptr)},
        {"max_abs_error", c.determined ? nlohmann::json(c.max_abs_error) : nlohmann::json(nullptr)},
        {"curve_scale", c.curve_scale}};
    for (size_t i = 0; i < c.locations.size(); ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      jm["table"].push_back({{"location", c.locations[i]},
                             {"pos_along_beam_m", c.pos_m[i]},
                             {"position_source", c.pos_source[i]},
                             {"experiment", entry(i, c.experiment(ii))},
                             {"theory", c.theory(ii)},
                             {"error", entry(i, c.error(ii))}});
    }
    if (!c.determined) {
      jm["undetermined_setups"] = c.undetermined_setups;
      jm["undetermined_reason"] = c.undetermined_reason;
      for (const SignOption& opt : c.sign_options) {
        jm["sign_options"].push_back({{"flipped_setups", opt.flipped_setups},
                                      {"shape", to_vec(opt.shape)},
                                      {"mac_vs_theory", opt.mac},
                                      {"max_abs_error_vs_theory", opt.max_abs_error}});
      }
    }
    j["modes"].push_back(jm);
  }
  if (include_spectra) {
    for (const SetupSpectrum& s : a.setups) {
      nlohmann::json js = {{"source", s.source}, {"setup", s.setup}, {"segments", s.segments}};
      js["frequency_hz"] = s.singular.freq_hz;
      for (Eigen::Index c = 0; c < s.singular.sv.cols(); ++c) {
        js["singular_values"].push_back(to_vec(s.singular.sv.col(c)));
      }
      j["spectra"].push_back(js);
    }
    j["s1_mean"] = to_vec(a.s1_mean);
  }
  return j;
}

namespace {

std::string option_name(const SignOption& opt) {
  if (opt.flipped_setups.empty()) return "as stitched";
  std::string s = "setup";
  for (int k : opt.flipped_setups)
    s += " " + std::to_string(k);
  return s + " flipped";
}

}  // namespace

std::string summary_table(const ModalAnalysis& a) {
  std::string out;
  char buf[256];
  for (const ModeEstimate& m : a.modes) {
    const TheoryComparison& c = m.comparison;
    char mac_text[32];
    if (c.determined) {
      std::snprintf(mac_text, sizeof mac_text, "MAC %.4f", c.mac);
    } else {
      std::snprintf(mac_text, sizeof mac_text, "MAC undetermined");
    }
    std::snprintf(
        buf, sizeof buf, "mode %d: %.3f Hz (theory mode %d %.3f Hz, %+.2f %%), damping %s, %s\n",
        m.index, m.freq_hz, c.theory_mode, c.theory_freq_hz, c.freq_error_pct,
        m.damping_setups > 0 ? (std::to_string(100.0 * m.damping_ratio).substr(0, 5) + " %").c_str()
                             : "n/a",
        mac_text);
    out += buf;
    if (!c.determined) out += "  stitching undetermined: " + c.undetermined_reason + "\n";
    out += "  location  pos_m    experiment  theory   error\n";
    for (size_t i = 0; i < c.locations.size(); ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      if (c.entry_determined[i]) {
        std::snprintf(buf, sizeof buf, "  %8d  %.4f  %+9.4f  %+7.4f  %+7.4f\n", c.locations[i],
                      c.pos_m[i], c.experiment(ii), c.theory(ii), c.error(ii));
      } else {
        std::snprintf(buf, sizeof buf, "  %8d  %.4f  %9s  %+7.4f  %7s\n", c.locations[i],
                      c.pos_m[i], "?", c.theory(ii), "-");
      }
      out += buf;
    }
    for (const SignOption& opt : c.sign_options) {
      std::string values;
      for (size_t i = 0; i < c.locations.size(); ++i) {
        if (c.entry_determined[i]) continue;
        std::snprintf(buf, sizeof buf, " L%d %+.4f", c.locations[i],
                      opt.shape(static_cast<Eigen::Index>(i)));
        values += buf;
      }
      std::snprintf(buf, sizeof buf, "  option %-18s:%s -> MAC vs theory %.4f, max error %.4f\n",
                    option_name(opt).c_str(), values.c_str(), opt.mac, opt.max_abs_error);
      out += buf;
    }
  }
  for (const std::string& w : a.warnings)
    out += "warning: " + w + "\n";
  return out;
}

}  // namespace perch::modal
