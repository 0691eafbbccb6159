// SPDX-License-Identifier: BSD-3-Clause
#include "perch/structure/modal_oscillator.hpp"

#include <unsupported/Eigen/MatrixFunctions>

namespace perch::structure {

ModalOscillator::ModalOscillator(double omega_radps, double damping_ratio, double step_s)
    : omega_(omega_radps), zeta_(damping_ratio) {
  Eigen::Matrix4d aug = Eigen::Matrix4d::Zero();
  aug(0, 1) = 1.0;
  aug(1, 0) = -omega_radps * omega_radps;
  aug(1, 1) = -2.0 * damping_ratio * omega_radps;
  aug(1, 2) = 1.0;  // B
  aug(2, 3) = 1.0;  // the ramp: d(u)/dt = r, with r = (u_{k+1} - u_k) / h held constant
  const Eigen::Matrix4d e = (aug * step_s).exp();
  phi_ = e.topLeftCorner<2, 2>();
  g0_ = e.block<2, 1>(0, 2);
  g1_ = e.block<2, 1>(0, 3) / step_s;
}

}  // namespace perch::structure
