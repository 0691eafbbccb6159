// SPDX-License-Identifier: BSD-3-Clause
// Stitching mode shapes measured in several setups into one global shape.
//
// Setup k measures phi_k (real, one entry per location it covers, arbitrary scale and sign).
// The first setup is the anchor (scale c_1 = 1 / max|phi_1|). Each later setup must share at
// least one location with the locations already placed (its reference locations R, global
// values g_l); its scale c_k is estimated twice and the two estimates are combined:
//
// 1. Reference (least squares on the shared entries), which also gives the sign:
//      c_ref = N / D,   N = sum_{l in R} g_l phi_k,l,   D = sum_{l in R} phi_k,l^2.
//    With standard errors s(phi_k,l) and s(g_l) (from the shape fits) its variance is
//      var(c_ref) = sum_l [ (phi_k,l s(g_l))^2 + ((g_l - 2 c_ref phi_k,l) s(phi_k,l))^2 ] / D^2
//    (first-order propagation). It is exact without noise but ill-conditioned when R sits
//    near a node of the mode: |phi_k,R| ~ its noise, so var(c_ref) / c_ref^2 explodes.
//
// 2. Modal power: under the same stationary ambient excitation in every setup, the mode's
//    spectral level at the sensors is lambda_k = a_k^2 ||phi_k||^2 (a_k phi_k the absolute
//    response shape), so the absolute scale a_k = m_k / ||phi_k|| with m_k = sqrt(lambda_k)
//    (SetupShape::modal_amplitude) and
//      |c_pow| = (a_k / a_1) |c_1|,   var(ln|c_pow|) = s_k^2 + s_1^2,
//    s_k = standard error of ln m_k (SetupShape::log_amplitude_stderr). Its error does not
//    depend on the reference, only on the record length and the excitation being the same.
//
// Combination (inverse-variance weights on the logarithm of the magnitude):
//      w_ref = 1 / (var(c_ref) / c_ref^2),   w_pow = 1 / (s_k^2 + s_1^2),
//      ln|c_k| = (w_ref ln|c_ref| + w_pow ln|c_pow|) / (w_ref + w_pow),
//      c_k = sign(N) |c_k|,
// so a reference that observes the mode well dominates and one at a node hands over to the
// power, continuously; reference_weight = w_ref / (w_ref + w_pow) is reported. When the shared
// entries are the shapes' normalising entries (standard error 0 by construction, the errors
// being carried by the other entries), var(c_ref) = 0 and the reference scale is taken as is. The
// sign can only come from the shared entries (no other datum relates the setups' signs): it is
// flagged sign_undetermined when N is within 3 standard errors of zero,
//      var(N) = sum_l (g_l s(phi_k,l))^2 + (phi_k,l s(g_l))^2.
// Without standard errors or modal amplitudes for every setup, the reference scale is used,
// except that a reference near a node (reference_strength_k = ||phi_k,R|| / max|phi_k| below
// weak_reference) switches to the power scale when the amplitudes are known.
//
// A location measured by several setups gets the mean of the scaled values (its standard
// error the root-sum-square of theirs over their count). The result is normalised so that
// its largest-magnitude entry is +1.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "perch/modal/result.hpp"

namespace perch::modal {

struct SetupShape {
  int setup = 0;
  std::vector<int> locations;
  Eigen::VectorXd shape;
  Eigen::VectorXd stderr_;            // per entry, same scale as shape; empty: unknown
  double modal_amplitude = 0.0;       // m_k = sqrt(lambda_k) > 0 enables the power scale
  double log_amplitude_stderr = 0.0;  // s_k, standard error of ln m_k; 0: unknown
};

enum class ScaleMethod { kAnchor, kReference, kModalPower, kCombined };
const char* to_string(ScaleMethod method);

struct StitchedShape {
  std::vector<int> locations;  // ascending
  Eigen::VectorXd shape;
  std::vector<double> scale;               // per input setup: c_k
  std::vector<double> scale_rel_stderr;    // per input setup: standard error of ln|c_k| (0: ?)
  std::vector<double> reference_scale;     // per input setup: c_ref (anchor: c_1)
  std::vector<double> power_scale;         // per input setup: signed c_pow (0: not known)
  std::vector<double> reference_weight;    // per input setup: w_ref / (w_ref + w_pow)
  std::vector<double> reference_strength;  // per input setup (1 for the anchor)
  std::vector<bool> weak_reference;        // per input setup
  std::vector<ScaleMethod> method;         // per input setup
  std::vector<bool> sign_undetermined;     // per input setup
};

Result<StitchedShape> stitch(const std::vector<SetupShape>& setups, double weak_reference = 0.1);

// The stitch's last step for given per-setup scales c_k: every location gets the mean of
// c_k phi_k,l over the setups that measured it, summed in `order` (indices into setups; the
// order the stitch placed them). Not normalised. Used by stitch() and to show the shapes that
// each choice of an undetermined sign would give.
struct AssembledShape {
  std::vector<int> locations;  // ascending
  Eigen::VectorXd values;
};
AssembledShape assemble(const std::vector<SetupShape>& setups, const std::vector<double>& scale,
                        const std::vector<size_t>& order);

}  // namespace perch::modal
