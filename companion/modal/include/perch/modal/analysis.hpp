// SPDX-License-Identifier: BSD-3-Clause
// The whole identification for a set of setups: Welch CSD + SVD per setup, peak picking on the
// mean first singular value of all setups (so every setup reports the same modes), per-setup
// frequency (local peak within match_halfwidth of the common one), damping and shape, the
// stitched global shape, and the comparison with the simply supported beam's modes at the
// sensors' positions (from `positions` where given, else the positions in the records).
//
// Per setup and mode: the highest line near the common peak, the half-power damping, then the
// SDOF fit of the s_1 bell (fdd.hpp) over +/- fit_bandwidths half-power half-widths (zeta f),
// repeated once around the fitted frequency; the fit's frequency and damping are reported
// when it succeeds.
//
// Shape: with few sensors and one near a node, the first singular vector is biased by the
// neighbouring modes' tails and by unequal noise: at a line f near mode r,
//   u_1(f) ~ u_r + e / s_1(f)       (first-order perturbation, e constant across the bell),
// 0.2 % of the peak for the beam's modes 1 and 2 at 2 % damping, i.e. 2 % of a reference entry
// of 0.1. The vectors u_1(f_m) over the band (the lines within shape_bandwidths zeta f_r),
// normalised to their largest entry, are therefore fitted as v_m = a + b x_m with
// x_m = s_1(f_r) / s_1(f_m), and the intercept a (x = 0: an infinitely strong mode, no
// contamination) is the shape (extrapolate = true). The fit is weighted least squares with
// weights 1 / x_m, since a line's scatter grows as the mode's power over the background falls
// (variance ~ x_m). The band is wide (5 zeta f) because the intercept's variance falls fast
// with the spread of x: relative to the plain mean over +/- 1.5 zeta f it is 2.8x the standard
// error there and 1.1x at +/- 5 zeta f (x up to 26). Without extrapolation the weighted mean of
// v_m is used; shape_average = false takes the peak line's vector alone (classic FDD). The
// shape is then realised (fdd.hpp) and scaled to unit max magnitude; the per-entry standard
// errors come from the weighted scatter about the fit.
//
// Modal level (for stitching through a weak reference, stitch.hpp): in setup k,
// lambda_k = exp(mean_m ln(s_1(f_m) - s_2(f_m))) over the lines within power_bandwidths zeta f
// of the mode's mean frequency (the same lines in every setup). Under the same stationary
// excitation the expected s_1 - s_2 of the mode is lambda_k L(f) with one bell L(f) for all
// setups, so ln lambda_k - ln lambda_1 is the mean over lines of the log ratio of the setups'
// spectra, each line's periodogram error independent: every line weighs equally, not only the
// few at the peak that dominate the band energy (whose error is the realisation's, variance
// 1 / (B_s T) with B_s ~ 2.7 zeta f over +/- 1.5 zeta f: 1.9 % in amplitude ratio here, against
// 0.9 % for the level over +/- 5 zeta f). Its standard error: the scatter over lines of
// ln(s_1 - s_2) about the setups' mean curve, with lag-1..3 autocovariances for the window's
// line correlation, times K / (K - 1) for K setups (the curve contains setup k). Wider than
// 5 zeta f the band reaches the anti-alias roll-off and the background: 8 zeta f was worse.
// (Subtracting the neighbours' fitted bells from G instead needs the excitation and filter
// spectra between the modes, which the data do not give: it over-corrected by 2x here.)
#pragma once

#include <string>
#include <vector>

#include "perch/modal/beam_theory.hpp"
#include "perch/modal/fdd.hpp"
#include "perch/modal/positions.hpp"
#include "perch/modal/record.hpp"
#include "perch/modal/stitch.hpp"
#include "perch/modal/welch.hpp"

namespace perch::modal {

struct AnalysisOptions {
  WelchOptions welch;
  PeakOptions peaks;
  BeamTheory theory;
  double match_halfwidth = 0.03;  // fraction of the common peak frequency
  double weak_reference = 0.1;    // see stitch.hpp
  double fit_bandwidths = 1.5;    // SDOF fit half-width, in units of zeta f
  double shape_bandwidths = 5.0;  // shape band half-width, in units of zeta f
  double power_bandwidths = 5.0;  // modal power band half-width, in units of zeta f
  bool shape_average = true;
  bool extrapolate = true;
  std::string positions_source = "positions file";  // names the positions in the table
};

struct SetupModeEstimate {
  int setup = 0;
  double freq_hz = 0.0;
  Damping damping;  // half-power
  SdofFit fit;      // SDOF bell fit
  int peak_line = 0;
  double band_zeta = 0.0;  // damping used for the bands (fit, else half-power, else 0.02)
  double peak_s1 = 0.0;
  int shape_lines = 0;
  double modal_level = 0.0;       // lambda_k, (m/s^2)^2/Hz: geometric mean of s_1 - s_2
  double log_level_stderr = 0.0;  // standard error of ln lambda_k (0: unknown, one setup)
  int level_lines = 0;            // lines in the level's band
  std::vector<int> locations;
  Eigen::VectorXd shape;         // realised first singular vector, unit max magnitude
  Eigen::VectorXd shape_stderr;  // standard error per entry from the band fit (0: unknown)
  double phase_scatter_deg = 0.0;
};

// One choice of the signs that the data cannot give (stitch.hpp, sign_undetermined): the
// setups listed are flipped relative to the stitch, and the result is compared with theory.
struct SignOption {
  std::vector<int> flipped_setups;  // setup numbers
  Eigen::VectorXd shape;            // same locations and normalisation as the comparison
  double mac = 0.0;                 // against theory at the same positions
  double max_abs_error = 0.0;
};

struct TheoryComparison {
  int theory_mode = 0;
  double theory_freq_hz = 0.0;
  double freq_error_pct = 0.0;
  std::vector<int> locations;
  std::vector<double> pos_m;
  std::vector<std::string> pos_source;  // "positions file" or "record header"
  Eigen::VectorXd experiment;
  Eigen::VectorXd theory;    // unit max magnitude over the locations, sign aligned
  double curve_scale = 1.0;  // theory = curve_scale * sin(n pi x / L) at the locations
  Eigen::VectorXd error;     // experiment - theory
  double mac = 0.0;
  double max_abs_error = 0.0;
  // Stitching undetermined: some setup's sign relative to the anchor cannot be told from the
  // data (its reference entries are within 3 standard errors of zero). Then the locations that
  // only such setups measured have no determined value (entry_determined false), the shape is
  // normalised on the determined entries, mac and max_abs_error are not meaningful (reported
  // as absent), and every choice of the undetermined signs is listed with its consequence.
  bool determined = true;
  std::vector<bool> entry_determined;  // per location
  std::vector<int> undetermined_setups;
  std::string undetermined_reason;  // one line
  std::vector<SignOption> sign_options;
};

struct ModeEstimate {
  int index = 0;  // 1-based, frequency order
  double freq_hz = 0.0;
  double damping_ratio = 0.0;  // mean over setups with a clean half-power band
  int damping_setups = 0;
  std::vector<SetupModeEstimate> per_setup;
  StitchedShape stitched;
  TheoryComparison comparison;
};

struct SetupSpectrum {
  std::string source;
  int setup = 0;
  int segments = 0;
  CrossSpectrum csd;
  SingularSpectrum singular;
};

struct ModalAnalysis {
  double sample_rate_hz = 0.0;
  double resolution_hz = 0.0;
  std::vector<SetupSpectrum> setups;
  Eigen::VectorXd s1_mean;
  std::vector<ModeEstimate> modes;
  std::vector<std::string> warnings;
};

Result<ModalAnalysis> analyse(const std::vector<Record>& records, const PositionMap& positions,
                              const AnalysisOptions& options);

}  // namespace perch::modal
