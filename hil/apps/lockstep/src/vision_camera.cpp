// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/vision_camera.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include <opencv2/core.hpp>

#include "perch/companion/calibration.hpp"
#include "perch/companion/mount.hpp"
#include "perch/companion/pad.hpp"
#include "perch/companion/pad_measurement.hpp"
#include "perch/companion/pipeline.hpp"
#include "perch/render/renderer.hpp"
#include "perch/sim/rng.hpp"

namespace perch::hil {
namespace {

constexpr uint64_t kVisionStream = 103;
constexpr double kDecoyOffsetM = 0.6;

// The companion's default mount rotation at the airframe's lever arm.
companion::CameraMount mount_for(const Eigen::Vector3d& cam_pos_body_m) {
  companion::CameraMount m = companion::default_mount();
  m.lever_arm_body_m = cam_pos_body_m;
  m.source = "hil airframe";
  return m;
}

class VisionCamera : public VisionSource {
 public:
  VisionCamera(std::shared_ptr<const render::Renderer> renderer, companion::Pipeline pipeline,
               render::Scene scene, render::Imaging imaging, companion::CameraMount mount,
               const SyntheticCameraConfig& delivery, uint64_t seed)
      : renderer_(std::move(renderer)),
        pipeline_(std::move(pipeline)),
        scene_(std::move(scene)),
        imaging_(imaging),
        mount_(std::move(mount)),
        cfg_(delivery),
        rng_(seed, kVisionStream),
        seed_(seed) {
    if (cfg_.blackout_rate_hz > 0) next_blackout_us_ = draw_gap();
  }

  void update(uint64_t now_us, const sim::RigidBodyState& truth,
              const Eigen::Quaterniond& nav_q) override {
    while (now_us >= next_blackout_us_) {
      blackout_start_us_ = next_blackout_us_;
      blackout_end_us_ = blackout_start_us_ + static_cast<uint64_t>(cfg_.blackout_s * 1e6);
      next_blackout_us_ = blackout_end_us_ + draw_gap();
    }
    if (now_us < next_frame_us_) return;
    next_frame_us_ = now_us + static_cast<uint64_t>(1e6 / cfg_.rate_hz);
    ++counters_.frames;
    const double u_drop = rng_.uniform(), n_lat = rng_.normal(), n_sync = rng_.normal();
    if (u_drop < cfg_.drop_rate) {
      ++counters_.dropped;
      return;
    }
    if (now_us >= blackout_start_us_ && now_us < blackout_end_us_) {
      ++counters_.blacked_out;
      return;
    }
    Eigen::Isometry3d world_from_body = Eigen::Isometry3d::Identity();
    world_from_body.linear() = truth.q_ned_body.toRotationMatrix();
    world_from_body.translation() = truth.pos_ned_m;
    const render::CameraMotion motion =
        render::camera_motion(truth.q_ned_body, truth.vel_ned_mps, truth.rate_body_radps, mount_);
    const cv::Mat gray = renderer_->render(scene_, render::camera_pose(world_from_body, mount_),
                                           motion, imaging_, seed_ * 1000003ULL + counters_.frames);
    counters_.last_frame_mean_dn = cv::mean(gray)[0];
    const companion::FrameResult r = pipeline_.process(gray, static_cast<int64_t>(now_us), nav_q);
    counters_.foreign_tags = static_cast<uint64_t>(pipeline_.detector().rejected_foreign_ids());
    if (!r.ok()) {
      ++counters_.out_of_view;
      return;
    }
    CameraObservation o;
    o.capture_us = now_us;
    o.stamp_us = static_cast<uint64_t>(
        std::max(0.0, static_cast<double>(now_us) + cfg_.timesync_sigma_us * n_sync));
    const double latency_s = std::max(0.005, cfg_.latency_mean_s + cfg_.latency_std_s * n_lat);
    o.arrival_us =
        std::max(now_us + static_cast<uint64_t>(latency_s * 1e6), last_arrival_us_ + 1000);
    last_arrival_us_ = o.arrival_us;
    o.measurement = *companion::pad_measurement(r, pipeline_.pad());
    o.measurement.capture_time_us = static_cast<int64_t>(o.stamp_us);
    in_flight_.push_back(o);
    ++counters_.delivered;
  }

  std::deque<CameraObservation> take_arrived(uint64_t now_us) override {
    std::deque<CameraObservation> out;
    while (!in_flight_.empty() && in_flight_.front().arrival_us <= now_us) {
      out.push_back(in_flight_.front());
      in_flight_.pop_front();
    }
    return out;
  }
  const CameraCounters& counters() const override { return counters_; }

 private:
  uint64_t draw_gap() {
    return static_cast<uint64_t>(-std::log(1 - rng_.uniform()) / cfg_.blackout_rate_hz * 1e6);
  }
  std::shared_ptr<const render::Renderer> renderer_;
  companion::Pipeline pipeline_;
  render::Scene scene_;
  render::Imaging imaging_;
  companion::CameraMount mount_;
  SyntheticCameraConfig cfg_;
  sim::Rng rng_;
  uint64_t seed_;
  uint64_t next_frame_us_ = 0, last_arrival_us_ = 0;
  uint64_t blackout_start_us_ = 0, blackout_end_us_ = 0, next_blackout_us_ = UINT64_MAX;
  std::deque<CameraObservation> in_flight_;
  CameraCounters counters_;
};

// A wrong pad: the same tags with ids the real pad does not use, its centre
// `offset_m` to the pad's east (inside the C270's view from a few metres).
companion::PadLayout decoy_of(const companion::PadLayout& pad) {
  companion::PadLayout d = pad;
  d.name = pad.name + "-decoy";
  int max_id = 0;
  for (const companion::PadTag& t : pad.tags)
    max_id = std::max(max_id, t.id);
  for (companion::PadTag& t : d.tags)
    t.id += max_id + 1;
  return d;
}

}  // namespace

VisionFactory rendered_vision_factory(std::string* error) {
  auto calib = companion::load_calibration(companion::default_calibration_path());
  if (!calib) {
    if (error) *error = "calibration: " + calib.error();
    return {};
  }
  auto pad = companion::load_pad(companion::default_pad_path());
  if (!pad) {
    if (error) *error = "pad: " + pad.error();
    return {};
  }
  // One sample per pixel, as the real-time mode renders (hil/realtime): the
  // tag edges are then aliased like a real C270's, and a frame costs a
  // quarter of the supersampled one (perf: Renderer::render was 52 % of a
  // rendered lockstep landing at supersample 2, libapriltag 32 %).
  render::RendererOptions ropt;
  ropt.supersample = 1;
  auto renderer = std::make_shared<const render::Renderer>(*calib, ropt);
  const companion::Calibration cal = *calib;
  const companion::PadLayout default_layout = *pad;
  return [renderer, cal, default_layout](const Scenario& s, const sim::SimConfig& cfg,
                                         uint64_t seed) -> std::unique_ptr<VisionSource> {
    companion::PadLayout layout = default_layout;
    if (!s.pad.layout.empty()) {
      auto custom = companion::load_pad(s.pad.layout);
      if (!custom) return nullptr;
      layout = *custom;
    }
    const companion::CameraMount mount = mount_for(cfg.airframe.camera_pos_body_m);
    // The scenario's imaging chain (camera.profile and camera.imaging),
    // its gain scaled by camera.lighting; the companion knows the camera's
    // tone curve, as its calibration file would declare it.
    const render::Imaging imaging = rendered_imaging(s);
    companion::PipelineConfig pcfg;
    pcfg.detector.response_gamma = render::response_gamma_of(imaging);
    auto pipeline = companion::Pipeline::create(cal, layout, mount, pcfg);
    if (!pipeline) return nullptr;
    render::Scene scene;
    Eigen::Isometry3d world_from_pad = Eigen::Isometry3d::Identity();
    world_from_pad.linear() =
        Eigen::AngleAxisd(s.pad.yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    world_from_pad.translation() =
        Eigen::Vector3d(s.pad.pos_ned_m[0], s.pad.pos_ned_m[1], s.pad.pos_ned_m[2]);
    scene.pads.push_back({layout, world_from_pad, 0.02});
    if (s.pad.decoy) {
      Eigen::Isometry3d world_from_decoy = world_from_pad;
      world_from_decoy.translation() += Eigen::Vector3d(0, kDecoyOffsetM, 0);
      scene.pads.push_back({decoy_of(layout), world_from_decoy, 0.02});
    }
    scene.ground.seed = seed;
    scene.lighting.gradient_per_m = s.camera.illumination_gradient_per_m;
    scene.lighting.direction_rad = s.camera.illumination_direction_deg * M_PI / 180;
    scene.lighting.origin_ned_m = world_from_pad.translation().head<2>();
    auto delivery = synthetic_camera_config(s, cfg.airframe.camera_pos_body_m);
    if (!delivery) return nullptr;
    return std::make_unique<VisionCamera>(renderer, std::move(pipeline).value(), std::move(scene),
                                          imaging, mount, *delivery, seed);
  };
}

}  // namespace perch::hil
