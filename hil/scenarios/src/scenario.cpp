// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/scenario.hpp"

namespace perch::hil {

std::string_view to_string(VehicleKind v) {
  switch (v) {
    case VehicleKind::x8:
      return "x8";
    case VehicleKind::qav210:
      return "qav210";
  }
  return "?";
}

std::string_view to_string(Estimator e) {
  switch (e) {
    case Estimator::full:
      return "full";
    case Estimator::fixed_lag:
      return "fixed-lag";
    case Estimator::on_arrival:
      return "on-arrival";
  }
  return "?";
}

std::optional<Estimator> estimator_from_string(std::string_view s) {
  if (s == "full") return Estimator::full;
  if (s == "fixed-lag") return Estimator::fixed_lag;
  if (s == "on-arrival") return Estimator::on_arrival;
  return std::nullopt;
}

}  // namespace perch::hil
