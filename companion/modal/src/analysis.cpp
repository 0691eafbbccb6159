// SPDX-License-Identifier: BSD-3-Clause
#include "perch/modal/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <iomanip>
#include <map>
#include <sstream>

namespace perch::modal {

namespace {

using PositionTable = std::map<int, std::pair<double, std::string>>;

// Shape against the beam's mode nearest in frequency, at the locations' positions; theory
// scaled to unit max magnitude over the locations and sign-aligned on the entries in `use`
// (all when empty).
TheoryComparison compare(const std::vector<int>& locations, const Eigen::VectorXd& shape,
                         double freq_hz, const PositionTable& pos, const BeamTheory& theory,
                         const std::vector<bool>& use = {}) {
  TheoryComparison c;
  c.theory_mode = theory.nearest_mode(freq_hz);
  c.theory_freq_hz = theory.frequency_hz(c.theory_mode);
  c.freq_error_pct = 100.0 * (freq_hz - c.theory_freq_hz) / c.theory_freq_hz;
  c.locations = locations;
  c.experiment = shape;
  c.theory.resize(shape.size());
  for (size_t i = 0; i < locations.size(); ++i) {
    const auto& [x, source] = pos.at(locations[i]);
    c.pos_m.push_back(x);
    c.pos_source.push_back(source);
    c.theory(static_cast<Eigen::Index>(i)) = theory.shape(c.theory_mode, x);
  }
  c.entry_determined = use.empty() ? std::vector<bool>(locations.size(), true) : use;
  const double big = c.theory.cwiseAbs().maxCoeff();
  c.curve_scale = big > 0.0 ? 1.0 / big : 1.0;
  double dot = 0.0;
  for (Eigen::Index i = 0; i < shape.size(); ++i) {
    if (c.entry_determined[static_cast<size_t>(i)]) dot += c.theory(i) * shape(i);
  }
  if (dot < 0.0) c.curve_scale = -c.curve_scale;
  c.theory *= c.curve_scale;
  c.error = c.experiment - c.theory;
  c.mac = mac(c.experiment, c.theory);
  c.max_abs_error = c.error.cwiseAbs().maxCoeff();
  return c;
}

// The comparison of an undetermined stitch (analysis.hpp, TheoryComparison::determined): the
// determined entries are those some setup of known sign measured; the shape is normalised on
// the largest of them, and each of the 2^u sign choices of the u undetermined setups (u <= 4)
// is assembled and compared with theory.
TheoryComparison compare_undetermined(const std::vector<SetupShape>& setups,
                                      const StitchedShape& st, double freq_hz,
                                      const PositionTable& pos, const BeamTheory& theory) {
  std::vector<size_t> order(setups.size());
  for (size_t k = 0; k < order.size(); ++k)
    order[k] = k;
  std::vector<size_t> undetermined;
  for (size_t k = 0; k < setups.size(); ++k) {
    if (st.sign_undetermined[k]) undetermined.push_back(k);
  }
  const AssembledShape raw = assemble(setups, st.scale, order);
  std::vector<bool> determined(raw.locations.size(), false);
  for (size_t k = 0; k < setups.size(); ++k) {
    if (st.sign_undetermined[k]) continue;
    for (int loc : setups[k].locations) {
      for (size_t i = 0; i < raw.locations.size(); ++i) {
        if (raw.locations[i] == loc) determined[i] = true;
      }
    }
  }
  Eigen::Index big = -1;
  for (Eigen::Index i = 0; i < raw.values.size(); ++i) {
    if (determined[static_cast<size_t>(i)] &&
        (big < 0 || std::abs(raw.values(i)) > std::abs(raw.values(big)))) {
      big = i;
    }
  }
  const double norm = big >= 0 && raw.values(big) != 0.0 ? raw.values(big) : 1.0;
  TheoryComparison c = compare(raw.locations, raw.values / norm, freq_hz, pos, theory, determined);
  c.determined = false;
  std::ostringstream why;
  for (size_t k : undetermined) {
    c.undetermined_setups.push_back(setups[k].setup);
    std::vector<int> only;
    for (int loc : setups[k].locations) {
      for (size_t i = 0; i < raw.locations.size(); ++i) {
        if (raw.locations[i] == loc && !determined[i]) only.push_back(loc);
      }
    }
    why << (why.tellp() > 0 ? "; " : "") << "setup " << setups[k].setup;
    if (!only.empty()) {
      why << " (location";
      for (int loc : only)
        why << " " << loc;
      why << ")";
    }
    why << ": its reference entries are within 3 standard errors of zero (reference strength "
        << std::setprecision(2) << st.reference_strength[k] << "), so its sign relative to setup "
        << setups[0].setup << " cannot be told from the data";
  }
  c.undetermined_reason = why.str();
  const size_t u = std::min<size_t>(undetermined.size(), 4);
  for (size_t mask = 0; mask < (size_t{1} << u); ++mask) {
    std::vector<double> scale = st.scale;
    SignOption option;
    for (size_t b = 0; b < u; ++b) {
      if ((mask >> b) & 1U) {
        scale[undetermined[b]] = -scale[undetermined[b]];
        option.flipped_setups.push_back(setups[undetermined[b]].setup);
      }
    }
    const AssembledShape a = assemble(setups, scale, order);
    const TheoryComparison oc =
        compare(a.locations, a.values / norm, freq_hz, pos, theory, determined);
    option.shape = oc.experiment;
    option.mac = mac(oc.experiment, c.theory);
    option.max_abs_error = (oc.experiment - c.theory).cwiseAbs().maxCoeff();
    c.sign_options.push_back(std::move(option));
  }
  return c;
}

// The mode's spectral level per setup (analysis.hpp): geometric mean of s_1 - s_2 over the
// common band, and the standard error of its logarithm from the lines' scatter about the
// setups' mean curve (lag-1..3 autocovariances for the window's line correlation).
void modal_levels(const std::vector<SetupSpectrum>& setups, const std::vector<double>& f,
                  double f_hz, double half_width_hz, std::vector<SetupModeEstimate>* est) {
  std::vector<int> lines;
  for (int m = 0; m < static_cast<int>(f.size()); ++m) {
    if (std::abs(f[static_cast<size_t>(m)] - f_hz) <= half_width_hz) lines.push_back(m);
  }
  const auto n_lines = static_cast<Eigen::Index>(lines.size());
  const auto n_setups = static_cast<Eigen::Index>(setups.size());
  Eigen::MatrixXd y(n_lines, n_setups);  // ln(s_1 - s_2)
  for (Eigen::Index k = 0; k < n_setups; ++k) {
    const Eigen::MatrixXd& sv = setups[static_cast<size_t>(k)].singular.sv;
    for (Eigen::Index i = 0; i < n_lines; ++i) {
      const int m = lines[static_cast<size_t>(i)];
      const double noise = sv.cols() > 1 ? sv(m, 1) : 0.0;
      // The floor keeps a line where the background exceeds the mode finite (never binding
      // inside the band of a mode that was picked as a peak).
      y(i, k) = std::log(std::max(sv(m, 0) - noise, 1e-3 * sv(m, 0)) + 1e-300);
    }
  }
  const Eigen::VectorXd curve = y.rowwise().mean();
  for (Eigen::Index k = 0; k < n_setups; ++k) {
    SetupModeEstimate& e = (*est)[static_cast<size_t>(k)];
    e.level_lines = static_cast<int>(n_lines);
    if (n_lines == 0) continue;
    e.modal_level = std::exp(y.col(k).mean());
    if (n_setups < 2 || n_lines < 8) continue;
    const Eigen::VectorXd d = y.col(k) - curve;
    const Eigen::VectorXd r = d.array() - d.mean();
    double var_mean = 0.0;
    for (Eigen::Index lag = 0; lag <= 3; ++lag) {
      const double gamma =
          r.head(n_lines - lag).dot(r.tail(n_lines - lag)) / static_cast<double>(n_lines);
      var_mean += (lag == 0 ? 1.0 : 2.0) * gamma;
    }
    var_mean = std::max(var_mean, 0.5 * r.squaredNorm() / static_cast<double>(n_lines)) /
               static_cast<double>(n_lines);
    // d_k is relative to a curve that contains setup k itself: K / (K - 1) undoes the shrink.
    const double kk = static_cast<double>(n_setups);
    e.log_level_stderr = std::sqrt(var_mean * kk / (kk - 1.0));
  }
}

}  // namespace

Result<ModalAnalysis> analyse(const std::vector<Record>& records, const PositionMap& positions,
                              const AnalysisOptions& o) {
  if (records.empty()) return make_error("no record given");
  ModalAnalysis out;
  out.sample_rate_hz = records.front().sample_rate_hz;
  std::map<int, std::pair<double, std::string>> pos;
  for (const Record& r : records) {
    if (std::abs(r.sample_rate_hz - out.sample_rate_hz) > 1e-6 * out.sample_rate_hz) {
      std::ostringstream os;
      os << r.source << ": sample rate " << r.sample_rate_hz << " Hz differs from "
         << records.front().source << " (" << out.sample_rate_hz << " Hz)";
      return make_error(os.str());
    }
    for (const SensorInfo& s : r.sensors) {
      if (pos.count(s.location) == 0) pos[s.location] = {s.pos_along_beam_m, "record header"};
    }
  }
  for (const auto& [loc, x] : positions) {
    if (pos.count(loc) != 0) pos[loc] = {x, o.positions_source};
  }
  for (const auto& [loc, p] : pos) {
    if (positions.count(loc) == 0 && !positions.empty()) {
      out.warnings.push_back("location " + std::to_string(loc) + ": not in the " +
                             o.positions_source + ", using the record header's position");
    }
    if (!(p.first > 0.0 && p.first < o.theory.length_m)) {
      std::ostringstream os;
      os << "location " << loc << ": position " << p.first << " m (" << p.second
         << ") is outside the beam (0, " << o.theory.length_m << ")";
      return make_error(os.str());
    }
  }

  for (const Record& r : records) {
    Result<CrossSpectrum> csd = welch_csd(r.acc_mps2, r.sample_rate_hz, o.welch);
    if (!csd.ok())
      return make_error(r.source + ":" + std::to_string(r.last_line) + ": " + csd.error());
    SetupSpectrum s;
    s.source = r.source;
    s.setup = r.setup;
    s.segments = csd.value().segments;
    s.singular = decompose(csd.value());
    s.csd = csd.value();
    out.resolution_hz = csd.value().resolution_hz;
    out.setups.push_back(std::move(s));
  }
  const std::vector<double>& f = out.setups.front().singular.freq_hz;
  out.s1_mean = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(f.size()));
  for (const SetupSpectrum& s : out.setups)
    out.s1_mean += s.singular.sv.col(0);
  out.s1_mean /= static_cast<double>(out.setups.size());

  const std::vector<Peak> peaks = pick_peaks(f, out.s1_mean, o.peaks);
  if (peaks.empty()) return make_error("no spectral peak found (check bands and prominence)");

  // Pass 1: per setup and mode, frequency, damping, bell fit and the peak vector.
  const double df = out.resolution_hz;
  std::vector<std::vector<SetupModeEstimate>> est(peaks.size());
  std::vector<std::vector<Eigen::VectorXcd>> peak_vec(peaks.size());
  for (size_t p = 0; p < peaks.size(); ++p) {
    for (size_t k = 0; k < out.setups.size(); ++k) {
      const SingularSpectrum& ss = out.setups[k].singular;
      const Eigen::VectorXd s1 = ss.sv.col(0);
      const double half = std::max(2.0 * df, o.match_halfwidth * peaks[p].freq_hz);
      const int line = local_peak_line(f, s1, peaks[p].freq_hz, half);
      SetupModeEstimate e;
      e.setup = records[k].setup;
      e.peak_line = line;
      e.freq_hz = refine_peak_hz(f, s1, line);
      e.damping = half_power_damping(f, s1, line, e.freq_hz);
      double zeta = e.damping.ok ? e.damping.ratio : 0.02;
      double centre = e.freq_hz;
      for (int pass = 0; pass < 2; ++pass) {
        const double hw = std::max(4.0 * df, o.fit_bandwidths * zeta * centre);
        const SdofFit fit = fit_sdof_bell(f, s1, centre, hw);
        if (!fit.ok || std::abs(fit.freq_hz - e.freq_hz) > hw) break;
        e.fit = fit;
        zeta = fit.damping_ratio;
        centre = fit.freq_hz;
      }
      if (e.fit.ok) e.freq_hz = e.fit.freq_hz;
      e.band_zeta = zeta;
      e.peak_s1 = s1(line);
      for (const SensorInfo& si : records[k].sensors)
        e.locations.push_back(si.location);
      peak_vec[p].push_back(ss.u1.col(line));
      est[p].push_back(e);
    }
  }

  // Pass 2: the modal levels over one common band, and the shapes over each setup's band.
  for (size_t p = 0; p < peaks.size(); ++p) {
    double f_common = 0.0, z_common = 0.0;
    for (const SetupModeEstimate& e : est[p]) {
      f_common += e.freq_hz / static_cast<double>(est[p].size());
      z_common += e.band_zeta / static_cast<double>(est[p].size());
    }
    const double hw_common = std::max(2.0 * df, o.power_bandwidths * z_common * f_common);
    modal_levels(out.setups, f, f_common, hw_common, &est[p]);
    for (size_t k = 0; k < out.setups.size(); ++k) {
      SetupModeEstimate& e = est[p][k];
      const SingularSpectrum& ss = out.setups[k].singular;
      const Eigen::VectorXcd& u_peak = peak_vec[p][k];
      Eigen::Index big = 0;
      u_peak.cwiseAbs().maxCoeff(&big);
      const double hw = std::max(2.0 * df, o.shape_bandwidths * e.band_zeta * e.freq_hz);
      // v_m = u_1(f_m) / u_1(f_m)[big], regressed on x_m = s_1(peak) / s_1(f_m).
      std::vector<Eigen::VectorXcd> v;
      std::vector<double> x;
      for (int m = 0; m < static_cast<int>(f.size()); ++m) {
        if (m != e.peak_line && std::abs(f[static_cast<size_t>(m)] - e.freq_hz) > hw) continue;
        const Eigen::VectorXcd um = ss.u1.col(m);
        if (std::abs(um(big)) < 1e-12) continue;
        v.push_back(um / um(big));
        x.push_back(e.peak_s1 / ss.sv(m, 0));
      }
      Eigen::VectorXcd u = u_peak / u_peak(big);
      e.shape_lines = static_cast<int>(v.size());
      if (o.shape_average && v.size() >= 3) {
        // Weighted least squares, weight 1 / x_m = s_1(f_m) / s_1(peak): the scatter of a
        // line's vector grows as the mode's power over the background falls.
        double s0 = 0.0, sx = 0.0, sxx = 0.0;
        Eigen::VectorXcd sv = Eigen::VectorXcd::Zero(u.size()), sxv = sv;
        for (size_t i = 0; i < v.size(); ++i) {
          const double w = 1.0 / x[i];
          s0 += w;
          sx += w * x[i];
          sxx += w * x[i] * x[i];
          sv += w * v[i];
          sxv += w * x[i] * v[i];
        }
        const double n = static_cast<double>(v.size());
        const double det = s0 * sxx - sx * sx;
        const bool line_fit = o.extrapolate && det > 1e-9 * s0 * s0;
        Eigen::VectorXcd slope = Eigen::VectorXcd::Zero(u.size());
        if (line_fit) {
          u = (sxx * sv - sx * sxv) / det;  // intercept at x = 0: no contamination
          slope = (s0 * sxv - sx * sv) / det;
        } else {
          u = sv / s0;
        }
        // Standard error of each entry from the weighted scatter about the fit (lines taken as
        // independent; Hann-windowed neighbours are not quite, so this is a lower bound).
        Eigen::VectorXd ss_res = Eigen::VectorXd::Zero(u.size());
        for (size_t i = 0; i < v.size(); ++i) {
          ss_res += (v[i] - u - x[i] * slope).cwiseAbs2() / x[i];
        }
        const double dof = n - (line_fit ? 2.0 : 1.0);
        const double gain = line_fit ? sxx / det : 1.0 / s0;
        e.shape_stderr = (ss_res / std::max(dof, 1.0) * gain).cwiseSqrt();
      }
      const RealShape rs = realise(u);
      const double scale = rs.shape.cwiseAbs().maxCoeff();
      e.shape = rs.shape / scale;
      if (e.shape_stderr.size() == e.shape.size()) {
        e.shape_stderr /= scale;
      } else {
        e.shape_stderr = Eigen::VectorXd::Zero(e.shape.size());
      }
      e.phase_scatter_deg = rs.phase_scatter_deg;
    }
  }

  for (size_t p = 0; p < peaks.size(); ++p) {
    ModeEstimate mode;
    mode.index = static_cast<int>(p + 1);
    std::vector<SetupShape> shapes;
    double f_sum = 0.0;
    for (const SetupModeEstimate& e : est[p]) {
      f_sum += e.freq_hz;
      if (e.fit.ok) {
        mode.damping_ratio += e.fit.damping_ratio;
        ++mode.damping_setups;
      } else if (e.damping.ok) {
        mode.damping_ratio += e.damping.ratio;
        ++mode.damping_setups;
      }
      shapes.push_back({e.setup, e.locations, e.shape, e.shape_stderr, std::sqrt(e.modal_level),
                        0.5 * e.log_level_stderr});
    }
    mode.per_setup = est[p];
    mode.freq_hz = f_sum / static_cast<double>(est[p].size());
    if (mode.damping_setups > 0) mode.damping_ratio /= mode.damping_setups;
    Result<StitchedShape> st = stitch(shapes, o.weak_reference);
    if (!st.ok()) return make_error("mode " + std::to_string(mode.index) + ": " + st.error());
    mode.stitched = std::move(st).value();
    for (size_t k = 0; k < mode.stitched.weak_reference.size(); ++k) {
      if (mode.stitched.sign_undetermined[k]) {
        out.warnings.push_back("mode " + std::to_string(mode.index) + ", setup " +
                               std::to_string(shapes[k].setup) +
                               ": reference entries within 3 standard errors of zero; the sign "
                               "of this setup's part of the shape is undetermined");
      } else if (mode.stitched.weak_reference[k]) {
        std::ostringstream os;
        os << "mode " << mode.index << ", setup " << shapes[k].setup
           << ": reference location near a node (strength " << mode.stitched.reference_strength[k]
           << "); scaled by modal power instead (assumes the same excitation in every setup), sign "
           << "from the reference";
        out.warnings.push_back(os.str());
      }
    }
    bool undetermined = false;
    for (bool b : mode.stitched.sign_undetermined)
      undetermined = undetermined || b;
    mode.comparison =
        undetermined
            ? compare_undetermined(shapes, mode.stitched, mode.freq_hz, pos, o.theory)
            : compare(mode.stitched.locations, mode.stitched.shape, mode.freq_hz, pos, o.theory);
    out.modes.push_back(std::move(mode));
  }
  return out;
}

}  // namespace perch::modal
