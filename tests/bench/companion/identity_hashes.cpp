// SPDX-License-Identifier: BSD-3-Clause
// Before/after identity of the renderer and the pose solver (issue 13: a
// refactoring must not move a pixel or a bit of a pose). Prints one line
// per rendered frame (FNV-1a 64 of its pixels) and one per pose solve (every
// field of the PoseEstimate, doubles in hex), over a 24-frame descent with
// several imaging chains, supersampling 1 and 2, a shadow, a shadow edge,
// a light gradient and a lone tag, and three kinds of pose hints (none, the
// previous pose, the attitude's pad normal). Diff the output of two builds:
//   build/bin/identity_hashes > before.txt   (...change...)   diff before.txt after.txt
// The figures are for one machine and build: OpenCV's SIMD paths and the
// compiler's floating-point contraction differ between hosts.
#include <cinttypes>
#include <cstdio>
#include <string>
#include <vector>

#include "descent.hpp"
#include "perch/companion/detector.hpp"
#include "perch/companion/pose_solver.hpp"

namespace {

using perch::render::Imaging;

uint64_t fnv1a(const cv::Mat& m) {
  uint64_t h = 1469598103934665603ULL;
  for (int y = 0; y < m.rows; ++y) {
    const uint8_t* p = m.ptr<uint8_t>(y);
    for (std::size_t x = 0; x < m.cols * m.elemSize(); ++x) {
      h ^= p[x];
      h *= 1099511628211ULL;
    }
  }
  return h;
}

void print_pose(const char* what, int frame, const perch::companion::PoseEstimate& e) {
  std::printf("pose %s %d: %s %s %s prior %d rms %a alt %a gap %a ns %a mh %a pts %d", what, frame,
              perch::companion::to_string(e.status), perch::companion::to_string(e.seed),
              perch::companion::to_string(e.choice), e.normal_prior_used ? 1 : 0, e.rms_px,
              e.alternative_rms_px, e.branch_gap_px2, e.normal_sigma_rad, e.mirror_half_angle_rad,
              e.point_count);
  for (int i = 0; i < 9; ++i)
    std::printf(" %a", e.pose.rotation_camera_from_pad(i));
  for (int i = 0; i < 3; ++i)
    std::printf(" %a", e.pose.landing_point_camera_m(i));
  for (int id : e.tag_ids)
    std::printf(" #%d", id);
  std::printf("\n");
}

}  // namespace

int main() {
  using namespace perch;
  const bench::Descent d = bench::make_descent(640, 480, 24);
  struct Chain {
    const char* name;
    Imaging imaging;
  };
  std::vector<Chain> chains;
  chains.push_back({"plain", Imaging{}});
  {
    Imaging m;
    m.defocus_sigma_px = 0.8;
    m.vignetting = 0.3;
    m.noise_sigma_dn = 2.0;
    m.shot_noise = 0.5;
    m.tone = render::ToneCurve::kGamma;
    m.gamma = 2.2;
    m.exposure_s = 0.008;
    m.readout_s = 0.02;
    chains.push_back({"blur-noise-gamma-motion", m});
  }
  {
    Imaging m;
    m.tone = render::ToneCurve::kSrgb;
    m.jpeg_quality = 80;
    m.motion_blur_px = 3.0;
    m.motion_blur_angle_rad = 0.4;
    m.exposure = 1.3;
    chains.push_back({"srgb-jpeg-linear-blur", m});
  }
  render::Scene lit = testing::pad_scene(d.pad);
  lit.shadow = render::Shadow{};
  lit.lighting.gradient_per_m = 0.05;
  lit.lighting.direction_rad = 0.7;
  lit.lighting.shadow_edge = render::ShadowEdge{};
  render::TagPlacement lone;
  lone.id = 7;
  lone.side_m = 0.3;
  lone.world_from_tag.translation() = Eigen::Vector3d(1.2, -0.8, 0.0);
  lit.tags.push_back(lone);
  const render::Scene plain = testing::pad_scene(d.pad);
  render::CameraMotion motion;
  motion.velocity_world_mps = {0.8, -0.3, 0.5};
  motion.angular_velocity_camera_radps = {0.2, -0.1, 0.3};

  auto detector = companion::TagDetector::create({}, {});
  if (!detector) {
    std::fprintf(stderr, "identity_hashes: %s\n", detector.error().c_str());
    return 1;
  }
  for (int s : {1, 2}) {
    render::RendererOptions opt;
    opt.supersample = s;
    const render::Renderer renderer(d.calib, opt);
    std::optional<companion::PadPose> previous;
    for (std::size_t i = 0; i < d.cameras.size(); ++i) {
      const int k = static_cast<int>(i);
      for (const Chain& c : chains) {
        for (const bool with_lights : {false, true}) {
          const cv::Mat f = renderer.render(with_lights ? lit : plain, d.cameras[i],
                                            with_lights ? std::optional(motion) : std::nullopt,
                                            c.imaging, static_cast<uint64_t>(1000 * s + i));
          std::printf("frame s%d %s%s %d: %016" PRIx64 "\n", s, c.name,
                      with_lights ? "+lights" : "", k, fnv1a(f));
        }
      }
      if (s != 1) continue;
      const cv::Mat f = renderer.render(plain, d.cameras[i], Imaging{}, i);
      const auto dets = detector->detect(f);
      const companion::PoseConfig cfg;
      companion::PoseHints none;
      print_pose("none", k, companion::solve_pad_pose(dets, d.pad, d.calib, none, cfg));
      companion::PoseHints prev;
      prev.previous = previous;
      const auto with_prev = companion::solve_pad_pose(dets, d.pad, d.calib, prev, cfg);
      print_pose("previous", k, with_prev);
      if (with_prev.status == companion::PoseStatus::kOk) previous = with_prev.pose;
      companion::PoseHints normal;
      const Eigen::Matrix3d camera_from_world = d.cameras[i].linear().transpose();
      normal.pad_normal_camera = camera_from_world * Eigen::Vector3d::UnitZ();
      print_pose("normal", k, companion::solve_pad_pose(dets, d.pad, d.calib, normal, cfg));
    }
  }
  return 0;
}
