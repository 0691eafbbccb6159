// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A HIL scenario: vehicle, disturbances, pad and start, campaign size.
//
// Loaded from YAML (hil/scenarios/*.yaml; keys documented in
// hil/scenarios/README.md). Every key is optional except `vehicle`, and has
// the default given below. Loading never throws: it returns the scenario or
// every problem found, each naming the file, line, key and what is wrong.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "perch/render/imaging.hpp"
#include "perch/util/expected.hpp"

namespace perch::hil {

enum class VehicleKind { x8, qav210 };
enum class Estimator { full, fixed_lag, on_arrival };
std::string_view to_string(VehicleKind v);
std::string_view to_string(Estimator e);
std::optional<Estimator> estimator_from_string(std::string_view s);

/// A raised, flat-topped structure the pad sits on (a beam, a deck).
struct Structure {
  double width_m = 0.305;
  double length_m = 6.0;
  double top_height_m = 0.0;  // above the ground plane
  double yaw_deg = 0.0;       // long axis from north
};

/// One `params:` entry: a flight-controller or PLND_* parameter set before
/// the run, as a ground station would. The loader checks the form; the names
/// and ranges are checked against the controller's table by
/// check_scenario_params() (hil/apps/lockstep).
struct ParamOverride {
  std::string name;
  double value = 0.0;
  int line = 0;  // 1-based line in `Scenario::source`
};

struct Scenario {
  std::string source;  // the file (or origin) it was loaded from
  std::string name;
  std::string description;
  VehicleKind vehicle = VehicleKind::x8;
  uint32_t runs = 1;
  uint64_t seed = 1;
  Estimator estimator = Estimator::full;
  double timeout_s = 120.0;  // per run

  struct Wind {
    double mean_mps = 0.0;
    double gust_mps = 0.0;
    double direction_deg = 0.0;
    double shear_roughness_m = 0.0;
  } wind;

  struct Camera {
    double rate_hz = 30.0;
    double latency_mean_ms = 49.3;  // the paper: shutter to flight controller
    double latency_std_ms = 11.1;
    double drop_rate = 0.0;         // independent frame loss
    double blackout_rate_hz = 0.0;  // Poisson rate of blackouts
    double blackout_s = 1.0;        // length of each blackout
    /// One blackout of `blackout_s` this long after LAND starts; < 0 none.
    double blackout_after_land_s = -1.0;
    double lighting = 1.0;  // rendered vision: exposure (1 = white paper at ~224 DN)
    /// Rendered vision: the imaging chain (perch/render/imaging.hpp), the
    /// named profile with the file's `imaging:` overrides applied. The
    /// default is the webcam the paper flew (`c270`: gamma-encoded MJPEG,
    /// rolling shutter, motion blur from the vehicle's motion); `legacy` is
    /// the linear, sharp, noise-only frame of earlier versions.
    std::string profile = render::kDefaultCameraProfile;
    render::Imaging imaging = *render::camera_profile(render::kDefaultCameraProfile);
    /// Rendered vision: light falling off across the ground (1/m along
    /// `illumination_direction_deg` from north); 0: even.
    double illumination_gradient_per_m = 0.0;
    double illumination_direction_deg = 0.0;
  } camera;

  struct Pad {
    std::array<double, 3> pos_ned_m{0, 0, 0};
    double yaw_deg = 0.0;
    std::string layout;  // pad file (companion format), relative to the scenario file's
                         // folder unless absolute; empty: the default pad
    std::optional<Structure> structure;
    bool decoy = false;  // rendered vision: a second pad with other ids beside it
  } pad;

  struct Start {
    std::array<double, 3> pos_ned_m{0, 0, -5};
    double yaw_deg = 0.0;
    double scatter_m = 0.0;  // uniform in a disc of this radius per run
  } start;

  struct Sensors {
    double imu_noise_scale = 1.0;
    double nav_vel_sigma_mps = 0.03;
    double nav_pos_sigma_m = 1.0;
    bool rangefinder = false;
  } sensors;

  struct Link {
    double byte_corrupt_rate = 0.0;
    double byte_drop_rate = 0.0;
  } link;

  std::vector<ParamOverride> params;  // in file order
};

/// The rendered camera's imaging chain: the profile with the file's
/// overrides, its gain scaled by camera.lighting (the lockstep's and the
/// real-time HIL's renderer both draw with it).
inline render::Imaging rendered_imaging(const Scenario& s) {
  render::Imaging m = s.camera.imaging;
  m.exposure *= s.camera.lighting;
  return m;
}

struct ScenarioLoad {
  std::optional<Scenario> scenario;
  std::vector<util::Error> errors;
  bool ok() const { return scenario.has_value(); }
};

ScenarioLoad load_scenario_file(const std::string& path);
/// `origin` names the text in messages (a file name or "<string>").
ScenarioLoad load_scenario_string(const std::string& yaml, const std::string& origin);

}  // namespace perch::hil
