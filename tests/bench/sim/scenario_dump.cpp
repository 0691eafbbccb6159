// SPDX-License-Identifier: BSD-3-Clause
// Every field of each scenario loaded (doubles in hex, so that a bit
// moves the line), or every error, one file after another: the before/after
// identity check of a change to the scenario loader (issue 13).
//   build/bin/scenario_dump hil/scenarios/*.yaml tests/fuzz/formats/corpus/scenario/* > a.txt
#include <cstdio>
#include <string>

#include "perch/hil/scenario.hpp"

namespace {

void dump(const std::string& path) {
  using perch::hil::Scenario;
  const perch::hil::ScenarioLoad l = perch::hil::load_scenario_file(path);
  std::printf("== %s\n", path.c_str());
  if (!l.ok()) {
    for (const auto& e : l.errors)
      std::printf("error %s\n", e.to_string().c_str());
    return;
  }
  const Scenario& s = *l.scenario;
  auto num = [](const char* k, double v) { std::printf("%s %a\n", k, v); };
  std::printf("source %s\nname %s\ndescription %s\n", s.source.c_str(), s.name.c_str(),
              s.description.c_str());
  std::printf("vehicle %s\nestimator %s\n", std::string(perch::hil::to_string(s.vehicle)).c_str(),
              std::string(perch::hil::to_string(s.estimator)).c_str());
  std::printf("runs %u\nseed %llu\n", s.runs, static_cast<unsigned long long>(s.seed));
  num("timeout_s", s.timeout_s);
  num("wind.mean_mps", s.wind.mean_mps);
  num("wind.gust_mps", s.wind.gust_mps);
  num("wind.direction_deg", s.wind.direction_deg);
  num("wind.shear_roughness_m", s.wind.shear_roughness_m);
  const Scenario::Camera& c = s.camera;
  num("camera.rate_hz", c.rate_hz);
  num("camera.latency_mean_ms", c.latency_mean_ms);
  num("camera.latency_std_ms", c.latency_std_ms);
  num("camera.drop_rate", c.drop_rate);
  num("camera.blackout_rate_hz", c.blackout_rate_hz);
  num("camera.blackout_s", c.blackout_s);
  num("camera.blackout_after_land_s", c.blackout_after_land_s);
  num("camera.lighting", c.lighting);
  std::printf("camera.profile %s\n", c.profile.c_str());
  const perch::render::Imaging& m = c.imaging;
  num("imaging.exposure", m.exposure);
  num("imaging.vignetting", m.vignetting);
  num("imaging.defocus_sigma_px", m.defocus_sigma_px);
  num("imaging.exposure_s", m.exposure_s);
  num("imaging.readout_s", m.readout_s);
  num("imaging.motion_blur_px", m.motion_blur_px);
  num("imaging.motion_blur_angle_rad", m.motion_blur_angle_rad);
  num("imaging.noise_sigma_dn", m.noise_sigma_dn);
  num("imaging.shot_noise", m.shot_noise);
  std::printf("imaging.tone %s\n", perch::render::to_string(m.tone));
  num("imaging.gamma", m.gamma);
  std::printf("imaging.jpeg_quality %d\n", m.jpeg_quality);
  num("camera.illumination_gradient_per_m", c.illumination_gradient_per_m);
  num("camera.illumination_direction_deg", c.illumination_direction_deg);
  for (int i = 0; i < 3; ++i)
    num("pad.pos_ned_m[i]", s.pad.pos_ned_m[i]);
  num("pad.yaw_deg", s.pad.yaw_deg);
  std::printf("pad.layout %s\npad.decoy %d\n", s.pad.layout.c_str(), s.pad.decoy ? 1 : 0);
  if (s.pad.structure) {
    num("structure.width_m", s.pad.structure->width_m);
    num("structure.length_m", s.pad.structure->length_m);
    num("structure.top_height_m", s.pad.structure->top_height_m);
    num("structure.yaw_deg", s.pad.structure->yaw_deg);
  }
  for (int i = 0; i < 3; ++i)
    num("start.pos_ned_m[i]", s.start.pos_ned_m[i]);
  num("start.yaw_deg", s.start.yaw_deg);
  num("start.scatter_m", s.start.scatter_m);
  num("sensors.imu_noise_scale", s.sensors.imu_noise_scale);
  num("sensors.nav_vel_sigma_mps", s.sensors.nav_vel_sigma_mps);
  num("sensors.nav_pos_sigma_m", s.sensors.nav_pos_sigma_m);
  std::printf("sensors.rangefinder %d\n", s.sensors.rangefinder ? 1 : 0);
  num("link.byte_corrupt_rate", s.link.byte_corrupt_rate);
  num("link.byte_drop_rate", s.link.byte_drop_rate);
  for (const auto& p : s.params)
    std::printf("param %s %a line %d\n", p.name.c_str(), p.value, p.line);
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    dump(argv[i]);
  return 0;
}
