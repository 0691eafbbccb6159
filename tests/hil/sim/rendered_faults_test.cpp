// SPDX-License-Identifier: BSD-3-Clause
// Camera faults in a rendered lockstep landing (label hil): every frame is
// rendered by perch::render and processed by the companion's pipeline
// (libapriltag + multi-tag PnP), so these cases exercise the real detector.
// Short flights (2 m) keep each case to a few seconds of CPU.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "perch/fw/lost_policy.hpp"
#include "perch/hil/landing_run.hpp"
#include "perch/hil/scenario.hpp"
#include "perch/hil/scenario_params.hpp"
#include "perch/hil/scenario_setup.hpp"
#include "perch/hil/vision_camera.hpp"

namespace perch::hil {
namespace {

bool seen(const RunResult& r, fw::TargetState s) {
  return (r.states_seen >> static_cast<unsigned>(s)) & 1u;
}

Scenario scenario(const std::string& extra) {
  const ScenarioLoad l = load_scenario_string(
      "vehicle: x8\nseed: 5\nwind: {mean_mps: 2.0, gust_mps: 3.0, direction_deg: 270}\n"
      "start: {pos_ned_m: [0.0, 0.3, -2.0]}\n" +
          extra,
      "rendered_faults_test");
  if (!l.ok()) {
    ADD_FAILURE() << (l.errors.empty() ? "" : l.errors.front().to_string());
    return Scenario{};
  }
  EXPECT_TRUE(check_scenario_params(*l.scenario).empty());
  return *l.scenario;
}

RunOptions rendered() {
  std::string err;
  RunOptions opt;
  opt.vision = rendered_vision_factory(&err);
  EXPECT_TRUE(opt.vision) << err;
  opt.hold_s = 1.0;
  return opt;
}

// A second pad with other tag ids lies 0.6 m east of the real one, both in
// view: its tags are detected and ignored, and the vehicle lands on the pad.
TEST(RenderedFaults, DecoyPadIsIgnoredAndTheRightPadIsLandedOn) {
  const Scenario s = scenario("pad: {decoy: true}\nparams: {PLND_SLOW_ALT: 1.0}\n");
  const RunResult r = run_landing(s, 0, rendered());
  EXPECT_TRUE(r.landed);
  EXPECT_TRUE(r.precision);
  // The decoy was in view and detected: foreign_tags counts its tags in the
  // searched regions only (the tracked region, and whole-frame or tile
  // searches while the pad is lost), so since the search budget
  // (companion/vision/region_tracker.hpp) fewer frames see it: 26 here.
  EXPECT_GT(r.camera.foreign_tags, 10u);
  EXPECT_GT(r.fused, 100u);
  EXPECT_EQ(r.rejected, 0u);
  EXPECT_LT(r.landing_error_m, 0.08);
}

// The camera goes dark for 2 s, 1 s into the descent (about 1.4 m up). The
// library's lost policy runs as configured: CONTINUING for PLND_CONT_S, then
// a first retry climbs, the pad is re-acquired when the camera returns, and
// the landing completes on the pad.
TEST(RenderedFaults, TwoSecondBlackoutInDescentRetriesThenLands) {
  const Scenario s = scenario(
      "camera: {blackout: {duration_s: 2.0, after_land_s: 1.0}}\n"
      "params: {PLND_SLOW_ALT: 1.0, PLND_CLIMB_M: 0.5, PLND_RET_WAIT: 1.0}\n");
  const RunResult r = run_landing(s, 0, rendered());
  EXPECT_GT(r.blackout_ticks, 790u);  // 2 s at 400 Hz
  EXPECT_TRUE(seen(r, fw::TargetState::kContinuing));
  EXPECT_TRUE(seen(r, fw::TargetState::kRetryClimb));
  EXPECT_EQ(r.max_retries, 1u);
  EXPECT_FALSE(seen(r, fw::TargetState::kFailsafeHold));
  EXPECT_TRUE(r.landed);
  EXPECT_TRUE(r.precision);
  EXPECT_LT(r.landing_error_m, 0.08);
}

// With no retries allowed the same blackout ends in the configured failsafe
// (PLND_FAILSAFE 0: hold), and the run does not land.
TEST(RenderedFaults, TwoSecondBlackoutWithoutRetriesReachesTheFailsafe) {
  Scenario s = scenario(
      "camera: {blackout: {duration_s: 2.0, after_land_s: 1.0}}\n"
      "params: {PLND_SLOW_ALT: 1.0, PLND_RET_MAX: 0, PLND_FAILSAFE: 0}\n");
  s.timeout_s = 12;
  const RunResult r = run_landing(s, 0, rendered());
  EXPECT_TRUE(seen(r, fw::TargetState::kContinuing));
  EXPECT_FALSE(seen(r, fw::TargetState::kRetryClimb));
  EXPECT_EQ(r.final_target_state, "failsafe_hold");
  EXPECT_FALSE(r.landed);
}

// One frame from the rendered source, 2 m above the pad, level.
CameraCounters one_frame(const Scenario& s, CameraObservation* obs = nullptr) {
  std::string err;
  const VisionFactory f = rendered_vision_factory(&err);
  const sim::SimConfig cfg = sim_config(s, 0);
  std::unique_ptr<VisionSource> cam = f(s, cfg, 7);
  EXPECT_TRUE(cam);
  if (!cam) return {};
  sim::RigidBodyState truth;
  truth.pos_ned_m = {0.0, 0.0, -2.0};
  cam->update(0, truth, truth.q_ned_body);
  for (const CameraObservation& o : cam->take_arrived(UINT64_MAX))
    if (obs) *obs = o;
  return cam->counters();
}

// camera.lighting is the renderer's exposure: at 0.3 the frame is much
// darker, and libapriltag's adaptive threshold still finds the pad. On the
// linear legacy chain the mean falls with the light; on the webcam's (the
// default, gamma 2.2) as its power 1/2.2 (0.3^(1/2.2) = 0.58).
TEST(RenderedScenarioKeys, LightingSetsTheExposure) {
  for (const char* profile : {"legacy", "c270"}) {
    Scenario s = scenario("");
    s.camera.imaging = *render::camera_profile(profile);
    const CameraCounters bright = one_frame(s);
    s.camera.lighting = 0.3;
    const CameraCounters dark = one_frame(s);
    EXPECT_EQ(bright.delivered, 1u) << profile;
    EXPECT_EQ(dark.delivered, 1u) << profile;
    // Ground albedo 0.42 x 255 = 107 DN before vignetting and the pad's paper.
    EXPECT_GT(bright.last_frame_mean_dn, 80.0) << profile;
    const double ratio = dark.last_frame_mean_dn / bright.last_frame_mean_dn;
    if (std::string(profile) == "legacy") {
      EXPECT_LT(ratio, 0.45);
    } else {
      EXPECT_NEAR(ratio, std::pow(0.3, 1 / 2.2), 0.06);
    }
  }
}

// pad.layout names the pad file both the renderer draws and the pipeline
// looks for: a pad with ids 10–12 is found (no foreign ids) and its landing
// point is where it is.
TEST(RenderedScenarioKeys, PadLayoutChoosesThePadFile) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "perch_rendered_faults_pad.yaml").string();
  {
    std::ofstream f(path);
    f << "name: other-ids\nfamily: tag36h11\ntags:\n"
         "  - {id: 10, side_m: 0.224, centre_m: [-0.155, 0.0], yaw_deg: 0}\n"
         "  - {id: 11, side_m: 0.112, centre_m: [0.06, -0.0925], yaw_deg: 0}\n"
         "  - {id: 12, side_m: 0.056, centre_m: [0.06, 0.0575], yaw_deg: 0}\n";
  }
  Scenario s = scenario("");
  s.pad.layout = path;
  CameraObservation o;
  const CameraCounters c = one_frame(s, &o);
  EXPECT_EQ(c.delivered, 1u);
  EXPECT_EQ(c.foreign_tags, 0u);
  // Body axes, from the camera (0.088 m below the CG on the X8).
  const double cam_z = sim_config(s, 0).airframe.camera_pos_body_m.z();
  EXPECT_NEAR(o.measurement.landing_point_body_m.z(), 2.0 - cam_z, 0.02)
      << o.measurement.landing_point_body_m.transpose();
  EXPECT_NEAR(o.measurement.landing_point_body_m.head<2>().norm(), 0.0, 0.03);
}

}  // namespace
}  // namespace perch::hil

namespace perch::hil {
namespace {

// Deterministic for a seed with the real renderer and detector (region
// tracking, the search budget's tile cycle, the blur re-fit cadence all
// included): two runs agree to the bit; another seed does not.
TEST(RenderedLockstep, SameSeedSameRunToTheBit) {
  // From the common start at 2 m: a second start: key (1.5 m) was here,
  // which yaml-cpp dropped silently and the YAML reader now refuses.
  const Scenario s = scenario("");
  const RunResult a = run_landing(s, 0, rendered());
  const RunResult b = run_landing(s, 0, rendered());
  ASSERT_TRUE(a.landed);
  EXPECT_EQ(a.landing_error_m, b.landing_error_m);
  EXPECT_EQ(a.est_rmse_m, b.est_rmse_m);
  EXPECT_EQ(a.ticks, b.ticks);
  EXPECT_EQ(a.fused, b.fused);
  EXPECT_EQ(a.camera.frames, b.camera.frames);
  EXPECT_EQ(a.camera.delivered, b.camera.delivered);
  EXPECT_EQ(a.camera.last_frame_mean_dn, b.camera.last_frame_mean_dn);
  EXPECT_GT(a.camera.delivered, 20u);
  const RunResult c = run_landing(s, 1, rendered());
  EXPECT_NE(a.landing_error_m, c.landing_error_m);
}

}  // namespace
}  // namespace perch::hil
