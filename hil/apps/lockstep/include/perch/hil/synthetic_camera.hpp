// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A synthetic vision front end: what the companion's pipeline would report
// for each camera frame, computed from the harness's ground truth plus the
// scenario's disturbances, for fast estimator and controller campaigns
// (`--camera synthetic`); the rendered camera with the real pipeline is the
// other source.
//
// Frames are captured at `rate_hz` on the flight-controller clock. A frame
// yields an observation when the pad is seen by the one camera model the
// renderer and the companion share (geometry::pad_view): at least one tag's
// outer square wholly inside the image of the companion's calibration
// (distortion and field of view included) with the detector's margin, and
// its shortest projected black edge large enough to decode, at the true
// pose of the camera (mount rotation and lever arm). Its vector
// camera→M in body axes gets Gaussian noise σ = `noise_frac`·d per axis
// (PnP of a multi-tag pad), the pad's yaw σ `yaw_noise_rad`. Frames are lost
// independently with `drop_rate` and inside blackouts (Poisson arrivals at
// `blackout_rate_hz`, each `blackout_s` long). The result arrives at the
// flight controller after a latency drawn from N(mean, std) (at least 5 ms;
// arrivals keep their order, as a sequential pipeline's do), stamped with the
// capture time as the companion knows it: the true time plus its TIMESYNC
// error (σ `timesync_sigma_us`). The measurement carries what LANDING_TARGET
// needs (geometry::PadMeasurement): the landing point in camera and body
// axes through the mount's rotation (the companion's default mount, the
// airframe's lever arm), the pad's attitude, and the angular extent of the
// pad's tags (the scenario's pad file, else the companion's default) at the
// true pose.
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "perch/companion/expected.hpp"
#include "perch/geometry/pad_measurement.hpp"
#include "perch/geometry/pad_view.hpp"
#include "perch/hil/scenario.hpp"
#include "perch/sim/rigid_body.hpp"
#include "perch/sim/rng.hpp"

namespace perch::hil {

struct SyntheticCameraConfig {
  double rate_hz = 30;
  double noise_frac = 0.005;
  double yaw_noise_rad = 0.005;
  double latency_mean_s = 0.0493;
  double latency_std_s = 0.0111;
  double drop_rate = 0;
  double blackout_rate_hz = 0;
  double blackout_s = 1.0;
  double timesync_sigma_us = 500;
  Eigen::Vector3d cam_pos_body_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation_body_from_camera = Eigen::Matrix3d::Identity();
  Eigen::Vector3d pad_ned_m = Eigen::Vector3d::Zero();
  double pad_yaw_rad = 0;
  std::vector<geometry::TagOutline> pad_tags;  // pad frame
  geometry::CameraIntrinsics intrinsics;       // the companion's calibration
  geometry::VisibilityConfig visibility;       // the detector's margin and size
};

// What the camera sees of the pad with the body at `pos_ned_m`, attitude
// `q_ned_body` (the synthetic camera's visibility; also the agreement test's).
geometry::PadView synthetic_pad_view(const SyntheticCameraConfig& cfg,
                                     const Eigen::Vector3d& pos_ned_m,
                                     const Eigen::Quaterniond& q_ned_body);

// The scenario's camera and pad with the companion's default calibration and
// mount rotation; an error names the file that failed to load.
companion::Expected<SyntheticCameraConfig> synthetic_camera_config(
    const Scenario& s, const Eigen::Vector3d& cam_pos_body_m);

struct CameraObservation {
  uint64_t capture_us = 0;               // true capture time, FC clock
  uint64_t stamp_us = 0;                 // capture time as stamped by the companion
  uint64_t arrival_us = 0;               // when it reaches the flight controller
  geometry::PadMeasurement measurement;  // camera → M (camera and body axes), body_from_pad, size
};

struct CameraCounters {
  uint64_t frames = 0, out_of_view = 0, dropped = 0, blacked_out = 0, delivered = 0;
  uint64_t foreign_tags = 0;      // rendered: detections of ids not on the pad (decoys), ignored
  double last_frame_mean_dn = 0;  // rendered: mean grey level of the last frame (exposure)
};

/// What the landing run asks of a vision source (synthetic or rendered).
class VisionSource {
 public:
  virtual ~VisionSource() = default;
  /// Called every tick with the truth at `now_us` (for the camera) and the
  /// flight controller's attitude (what the companion knows); captures a
  /// frame when one is due.
  virtual void update(uint64_t now_us, const sim::RigidBodyState& truth,
                      const Eigen::Quaterniond& nav_q_ned_body) = 0;
  /// Observations whose arrival time is ≤ now_us, in order.
  virtual std::deque<CameraObservation> take_arrived(uint64_t now_us) = 0;
  virtual const CameraCounters& counters() const = 0;
};

class SyntheticCamera : public VisionSource {
 public:
  SyntheticCamera(const SyntheticCameraConfig& cfg, uint64_t seed);
  void update(uint64_t now_us, const sim::RigidBodyState& truth,
              const Eigen::Quaterniond& nav_q_ned_body) override;
  std::deque<CameraObservation> take_arrived(uint64_t now_us) override;
  const CameraCounters& counters() const override { return counters_; }
  bool in_blackout(uint64_t t_us) const;

 private:
  SyntheticCameraConfig cfg_;
  geometry::CameraModel camera_;
  sim::Rng rng_;
  uint64_t next_frame_us_ = 0;
  uint64_t last_arrival_us_ = 0;
  uint64_t blackout_start_us_ = 0, blackout_end_us_ = 0, next_blackout_us_ = UINT64_MAX;
  std::deque<CameraObservation> in_flight_;
  CameraCounters counters_;
};

}  // namespace perch::hil
