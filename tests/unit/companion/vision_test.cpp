// SPDX-License-Identifier: BSD-3-Clause
// The vision pipeline on rendered frames of known pose (real libapriltag,
// real OpenCV), and the detector's id policy.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include <opencv2/calib3d.hpp>

#include "clutter.hpp"
#include "imaging_chain.hpp"
#include "pad_views.hpp"
#include "perch/companion/pipeline.hpp"

namespace perch::companion {
namespace {

testing::DefaultPad& fx() {
  return testing::default_pad();
}

Pipeline make_pipeline(PipelineConfig config = {}) {
  auto p = Pipeline::create(fx().calib, fx().pad, fx().mount, config);
  EXPECT_TRUE(p.ok()) << p.error();
  return std::move(p.value());
}

TEST(Detector, AcceptsOnlyPadIdsAndReportsOpenCvPixelCentres) {
  render::Scene scene = testing::pad_scene(fx().pad);
  render::TagPlacement foreign;
  foreign.id = 42;
  foreign.side_m = 0.2;
  foreign.world_from_tag.translation() = Eigen::Vector3d(0.0, 0.5, 0.0);
  scene.tags.push_back(foreign);
  const Eigen::Isometry3d cam =
      render::camera_pose(render::body_pose({0.0, 0.2, -1.6}, 0, 0, 0), fx().mount);
  const cv::Mat frame = fx().renderer.render(scene, cam, render::Imaging{}, 1);

  std::set<int> ids{0, 1, 2, 3};
  auto det = TagDetector::create(DetectorConfig{}, ids);
  ASSERT_TRUE(det.ok()) << det.error();
  const auto found = det->detect(frame);
  ASSERT_GE(found.size(), 3u);
  for (const auto& d : found) {
    EXPECT_TRUE(ids.count(d.id)) << d.id;
    EXPECT_EQ(d.hamming, 0);
    if (d.id == 3) continue;  // 14 px across at 1.6 m: corners too noisy to compare
    const PadTag* tag = fx().pad.find(d.id);
    const auto corners = tag_corners_pad_m(*tag, tag->side_m);
    for (int k = 0; k < 4; ++k) {
      const auto px = fx().renderer.project(cam, corners[k]);
      EXPECT_LT(std::hypot(px->x() - d.corners_px[k].x, px->y() - d.corners_px[k].y), 0.5)
          << "id " << d.id << " corner " << k;
    }
  }
  EXPECT_EQ(det->rejected_foreign_ids(), 1);

  auto all = TagDetector::create(DetectorConfig{}, {});
  const auto every = all->detect(frame);
  EXPECT_TRUE(std::any_of(every.begin(), every.end(), [](const auto& d) { return d.id == 42; }));

  DetectorConfig bad;
  bad.family = "tag99h1";
  auto none = TagDetector::create(bad, {});
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().find("tag99h1"), std::string::npos);
}

// Heights 0.1..12 m, tilt up to 25 deg, random yaw: error p95 <= 1 % of
// distance (the campaign with more frames and the table is
// bench_vision_accuracy).
TEST(Pipeline, PositionErrorWithinOnePercentOfDistance) {
  std::mt19937_64 rng(11);
  const std::vector<double> heights{0.1, 0.15, 0.25, 0.4, 0.6, 1.0,  1.4,
                                    2.0, 3.0,  4.5,  6.0, 8.0, 10.0, 12.0};
  std::vector<double> rel;
  int ok = 0, total = 0;
  for (double h : heights) {
    for (int i = 0; i < 3; ++i) {
      const auto view =
          testing::make_view(fx().pad, fx().calib, fx().mount, h, 25.0 * M_PI / 180, rng);
      const cv::Mat frame = fx().renderer.render(testing::pad_scene(fx().pad),
                                                 view.world_from_camera, render::Imaging{}, rng());
      Pipeline pipeline = make_pipeline();
      const FrameResult r =
          pipeline.process(frame, 0, Eigen::Quaterniond(view.world_from_body.linear()));
      ++total;
      if (!r.ok()) continue;
      ++ok;
      const double dist = view.landing_point_camera_m.norm();
      rel.push_back((r.landing_point_camera_m - view.landing_point_camera_m).norm() / dist);
    }
  }
  ASSERT_GE(ok, total - 2) << "pose found in " << ok << " of " << total << " frames";
  std::sort(rel.begin(), rel.end());
  const double p95 = rel[static_cast<std::size_t>(0.95 * (rel.size() - 1))];
  EXPECT_LE(p95, 0.01) << "p95 relative error " << p95;
}

TEST(Pipeline, CentimetreAccuracyAtOnePointFourMetres) {
  std::mt19937_64 rng(3);
  Pipeline pipeline = make_pipeline();
  double sum2 = 0.0;
  int n = 0;
  for (int i = 0; i < 12; ++i) {
    const auto view =
        testing::make_view(fx().pad, fx().calib, fx().mount, 1.4, 10.0 * M_PI / 180, rng);
    const cv::Mat frame = fx().renderer.render(testing::pad_scene(fx().pad), view.world_from_camera,
                                               render::Imaging{}, rng());
    const FrameResult r = pipeline.process(frame, i, std::nullopt);
    ASSERT_TRUE(r.ok()) << to_string(r.status);
    sum2 += (r.landing_point_camera_m - view.landing_point_camera_m).squaredNorm();
    ++n;
  }
  EXPECT_LE(std::sqrt(sum2 / n), 0.01);
}

TEST(Pipeline, LargestTagDetectedAtTwelveMetres) {
  std::mt19937_64 rng(5);
  Pipeline pipeline = make_pipeline();
  int seen = 0;
  const int frames = 20;
  for (int i = 0; i < frames; ++i) {
    const auto view =
        testing::make_view(fx().pad, fx().calib, fx().mount, 12.0, 5.0 * M_PI / 180, rng);
    const cv::Mat frame = fx().renderer.render(testing::pad_scene(fx().pad), view.world_from_camera,
                                               render::Imaging{}, rng());
    const FrameResult r = pipeline.process(frame, i, std::nullopt);
    seen += std::count_if(r.detections.begin(), r.detections.end(),
                          [](const TagDetection& d) { return d.id == 0; }) > 0;
  }
  EXPECT_GE(seen, 0.9 * frames) << seen << " of " << frames;
}

// Near-fronto-parallel views are where the planar ambiguity bites: the two
// poses that explain the image have pad normals mirrored about the line of
// sight v, n' = 2 (n.v) v - n. A flip is an estimate nearer to the mirror
// than to the truth (and off the truth by more than 1 deg, since near v both
// coincide).
struct FlipStats {
  int ok = 0;
  int ambiguous = 0;  // flagged, not ok: the branch was undecided
  int flips = 0;
  double worst_normal_deg = 0.0;
};

FlipStats fronto_parallel_sweep(double h0, double h1, bool attitude_hint, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> att_noise(0.0, 0.5 * M_PI / 180);  // attitude error
  FlipStats s;
  for (int i = 0; i < 24; ++i) {
    const double h = h0 + (h1 - h0) * (i / 23.0);
    const auto view =
        testing::make_view(fx().pad, fx().calib, fx().mount, h, 3.0 * M_PI / 180, rng);
    const cv::Mat frame = fx().renderer.render(testing::pad_scene(fx().pad), view.world_from_camera,
                                               render::Imaging{}, rng());
    Pipeline pipeline = make_pipeline();  // no previous pose
    std::optional<Eigen::Quaterniond> att;
    if (attitude_hint) {
      // One draw per statement, last component first: the order in which a
      // call's arguments are evaluated is unspecified (GCC takes them right to
      // left on x86-64, left to right on aarch64), and this is x86-64's order.
      const double ez = att_noise(rng), ey = att_noise(rng), ex = att_noise(rng);
      const Eigen::Vector3d e(ex, ey, ez);
      att = Eigen::Quaterniond(view.world_from_body.linear() *
                               Eigen::AngleAxisd(e.norm(), e.normalized()).toRotationMatrix());
    }
    const FrameResult r = pipeline.process(frame, 0, att);
    if (r.status == FrameStatus::kAmbiguous) ++s.ambiguous;
    if (!r.ok()) continue;
    ++s.ok;
    const Eigen::Vector3d n = view.rotation_camera_from_pad.col(2);
    const Eigen::Vector3d v = view.landing_point_camera_m.normalized();
    const Eigen::Vector3d mirror = 2.0 * n.dot(v) * v - n;
    const Eigen::Vector3d est = r.estimate.pose.rotation_camera_from_pad.col(2);
    const double to_truth = std::acos(std::clamp(est.dot(n), -1.0, 1.0));
    const double to_mirror = std::acos(std::clamp(est.dot(mirror), -1.0, 1.0));
    if (to_mirror < to_truth && to_truth > M_PI / 180) ++s.flips;
    s.worst_normal_deg = std::max(s.worst_normal_deg, to_truth * 180 / M_PI);
  }
  return s;
}

// Without any hint, 1 to 12 m: no pose that is reported ok is flipped. Low
// down the tags' spread decides the branch; higher up a lone tag's tilt is
// unobservable, and those frames are flagged ambiguous instead of sent.
TEST(Pipeline, NoFlipsNearFrontoParallelWithoutHints) {
  const FlipStats near = fronto_parallel_sweep(1.0, 2.0, false, 8);
  EXPECT_GE(near.ok, 20) << near.ambiguous << " ambiguous";
  EXPECT_EQ(near.flips, 0) << "worst normal error " << near.worst_normal_deg << " deg";
  const FlipStats all = fronto_parallel_sweep(1.0, 12.0, false, 8);
  EXPECT_EQ(all.flips, 0) << "worst normal error " << all.worst_normal_deg << " deg";
  EXPECT_EQ(all.ok + all.ambiguous, 24);
  EXPECT_GT(all.ambiguous, 0);
}

// With the vehicle attitude (0.5 deg noise), as in flight, up to 12 m where
// only the 22.4 cm tag is seen and its tilt alone is unobservable.
TEST(Pipeline, NoFlipsNearFrontoParallelWithAttitude) {
  const FlipStats s = fronto_parallel_sweep(1.0, 12.0, true, 9);
  EXPECT_GE(s.ok, 22);
  EXPECT_EQ(s.flips, 0);
  EXPECT_LT(s.worst_normal_deg, 3.0);
}

TEST(Pipeline, TracksRegionAndReportsFailuresAsValues) {
  std::mt19937_64 rng(2);
  Pipeline pipeline = make_pipeline();
  const auto view = testing::make_view(fx().pad, fx().calib, fx().mount, 3.0, 0.1, rng);
  const cv::Mat frame = fx().renderer.render(testing::pad_scene(fx().pad), view.world_from_camera,
                                             render::Imaging{}, 1);
  const Eigen::Quaterniond att(view.world_from_body.linear());
  const FrameResult first = pipeline.process(frame, 100, att);
  ASSERT_TRUE(first.ok());
  EXPECT_FALSE(first.plan.tracking);
  const FrameResult second = pipeline.process(frame, 200, att);
  ASSERT_TRUE(second.ok());
  EXPECT_TRUE(second.plan.tracking);
  EXPECT_LT(second.plan.roi.area(), frame.cols * frame.rows / 2);
  EXPECT_EQ(second.capture_time_us, 200);
  EXPECT_LT((second.landing_point_camera_m - first.landing_point_camera_m).norm(), 0.01);

  const cv::Mat empty(480, 640, CV_8UC1, cv::Scalar(128));
  const FrameResult lost = pipeline.process(empty, 300, std::nullopt);
  EXPECT_EQ(lost.status, FrameStatus::kNoPadTags);
  EXPECT_EQ(lost.detection_passes, 3);  // region, whole frame decimated, full resolution
  const FrameResult wrong = pipeline.process(cv::Mat(240, 320, CV_8UC1), 400, std::nullopt);
  EXPECT_EQ(wrong.status, FrameStatus::kBadFrame);
  EXPECT_EQ(pipeline.counters().frames, 4);
  EXPECT_EQ(pipeline.counters().ok, 2);
  EXPECT_EQ(pipeline.counters().no_pad_tags, 1);
  EXPECT_EQ(pipeline.counters().bad_frames, 1);
}

TEST(Pipeline, InjectedClockTimesStagesAndBodyAxesFollowMount) {
  int64_t fake_us = 0;
  auto p = Pipeline::create(fx().calib, fx().pad, fx().mount, {}, [&] { return fake_us += 250; });
  ASSERT_TRUE(p.ok());
  std::mt19937_64 rng(4);
  const auto view = testing::make_view(fx().pad, fx().calib, fx().mount, 2.0, 0.2, rng);
  const cv::Mat frame = fx().renderer.render(testing::pad_scene(fx().pad), view.world_from_camera,
                                             render::Imaging{}, 1);
  const FrameResult r = p->process(frame, 0, std::nullopt);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.times.detect_us, 250);
  EXPECT_EQ(r.times.pose_us, 250);
  EXPECT_TRUE(r.landing_point_body_m.isApprox(fx().mount.rotation_body_from_camera *
                                              r.landing_point_camera_m));
  // Pad yaw relative to the body, against the truth.
  const Eigen::Matrix3d body_from_pad = view.world_from_body.linear().transpose();
  const double yaw_true = std::atan2(body_from_pad(1, 0), body_from_pad(0, 0));
  EXPECT_NEAR(std::remainder(r.pad_yaw_body_rad - yaw_true, 2 * M_PI), 0.0, 0.01);
}

}  // namespace
}  // namespace perch::companion

namespace perch::companion {
namespace {

// Detections of the default pad's tags as the truth pose projects them.
TagDetection projected(int id, const PadPose& pose, int hamming) {
  const PadTag* tag = fx().pad.find(id);
  std::vector<cv::Point3d> obj;
  for (const auto& c : tag_corners_pad_m(*tag, tag->side_m))
    obj.emplace_back(c.x(), c.y(), 0.0);
  obj.emplace_back(tag->centre_pad_m.x(), tag->centre_pad_m.y(), 0.0);
  const std::vector<cv::Point2d> px = project_pad_points(obj, pose, fx().calib);
  TagDetection d;
  d.id = id;
  d.hamming = hamming;
  for (int k = 0; k < 4; ++k)
    d.corners_px[k] = px[k];
  d.centre_px = px[4];
  return d;
}

PadPose tilted_pose(double height_m) {
  PadPose p;
  p.rotation_camera_from_pad =
      Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 0.5, 0).normalized()).toRotationMatrix() *
      Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.landing_point_camera_m = Eigen::Vector3d(0.05, -0.03, height_m);
  return p;
}

TEST(TagGate, CorrectedTagsNeedThePadGeometryTheTrackOrTheGroundPlane) {
  const PadPose truth = tilted_pose(1.5);
  PoseHints none;
  const TagGateConfig cfg;
  // 1. Confirmed by the exact tags' pose; displaced by 5 px it is not.
  std::vector<TagDetection> dets{projected(0, truth, 0), projected(1, truth, 2),
                                 projected(2, truth, 1)};
  GatedDetections g = gate_corrected_tags(dets, fx().pad, fx().calib, none, PoseConfig{}, cfg);
  EXPECT_EQ(g.accepted.size(), 3u);
  EXPECT_EQ(g.reasons[1], GateReason::kPadGeometry);
  EXPECT_EQ(g.corrected_accepted, 2);
  dets[1].corners_px[2].x += 5.0;
  g = gate_corrected_tags(dets, fx().pad, fx().calib, none, PoseConfig{}, cfg);
  EXPECT_EQ(g.accepted.size(), 2u);
  EXPECT_EQ(g.reasons[1], GateReason::kRejected);
  EXPECT_EQ(g.corrected_rejected, 1);

  // 2. A lone corrected tag: the previous pose confirms it (moved a little
  // since), no hint at all does not.
  const std::vector<TagDetection> lone{projected(0, truth, 1)};
  g = gate_corrected_tags(lone, fx().pad, fx().calib, none, PoseConfig{}, cfg);
  EXPECT_TRUE(g.accepted.empty());
  PoseHints tracked;
  tracked.previous = truth;
  tracked.previous->landing_point_camera_m.x() += 0.01;
  g = gate_corrected_tags(lone, fx().pad, fx().calib, tracked, PoseConfig{}, cfg);
  ASSERT_EQ(g.accepted.size(), 1u);
  EXPECT_EQ(g.reasons[0], GateReason::kTracked);
  tracked.previous->landing_point_camera_m.x() += 0.2;  // somewhere else
  g = gate_corrected_tags(lone, fx().pad, fx().calib, tracked, PoseConfig{}, cfg);
  EXPECT_TRUE(g.accepted.empty());

  // 3. With the attitude: a square in the ground plane passes; the same
  // quad with one corner 3 px off is no square of that plane.
  PoseHints attitude;
  attitude.pad_normal_camera = truth.rotation_camera_from_pad.col(2);
  g = gate_corrected_tags(lone, fx().pad, fx().calib, attitude, PoseConfig{}, cfg);
  ASSERT_EQ(g.accepted.size(), 1u);
  EXPECT_EQ(g.reasons[0], GateReason::kGroundSquare);
  std::vector<TagDetection> skewed = lone;
  skewed[0].corners_px[0].y += 3.0;
  g = gate_corrected_tags(skewed, fx().pad, fx().calib, attitude, PoseConfig{}, cfg);
  EXPECT_TRUE(g.accepted.empty());
  EXPECT_EQ(g.corrected_rejected, 1);
}

// A tag whose white ring is cut by the searched region's edge is dropped
// (its edge on that side would be fitted to the border pixels).
TEST(Detector, DropsTagsCutByTheRegionBorder) {
  const Eigen::Isometry3d cam =
      render::camera_pose(render::body_pose({0.0, 0.0, -1.2}, 0, 0, 0.3), fx().mount);
  const cv::Mat frame =
      fx().renderer.render(testing::pad_scene(fx().pad), cam, render::Imaging{}, 3);
  auto det = TagDetector::create(DetectorConfig{}, {0, 1, 2, 3});
  ASSERT_TRUE(det.ok());
  const auto whole = det->detect(frame);
  const auto it = std::find_if(whole.begin(), whole.end(), [](const auto& d) { return d.id == 1; });
  ASSERT_NE(it, whole.end());
  const long before = det->rejected_at_border();
  // The region's left edge through tag 1's white ring (~9 px wide), 4 px
  // outside its black border.
  double min_x = 1e9;
  for (const auto& c : it->corners_px)
    min_x = std::min(min_x, c.x);
  const int x0 = static_cast<int>(min_x) - 4;
  const auto cut = det->detect(frame, cv::Rect(x0, 0, frame.cols - x0, frame.rows), 1.0);
  EXPECT_TRUE(std::none_of(cut.begin(), cut.end(), [](const auto& d) { return d.id == 1; }));
  EXPECT_GT(det->rejected_at_border(), before);
}

}  // namespace
}  // namespace perch::companion

namespace perch::companion {
namespace {

// Frames through the webcam imaging chain (tone curve 2.2 declared to the
// detector, 0.7 px defocus, 1.5 px motion, 2 DN, JPEG 80), attitude given:
// p95 landing-point error <= 0.5 % of distance, |range bias| <= 0.15 %,
// and the 22.4 cm tag found at 12 m (bench_vision_chain has the tables).
TEST(Pipeline, WebcamImagingChainWithinHalfAPercent) {
  std::mt19937_64 rng(21);
  PipelineConfig cfg;
  cfg.detector.response_gamma = 2.2;
  Pipeline p = make_pipeline(cfg);
  std::vector<double> rel;
  double range = 0.0;
  for (double h : {0.4, 0.8, 1.4, 2.5, 4.0, 6.0, 9.0}) {
    for (int i = 0; i < 4; ++i) {
      const auto v =
          testing::make_view(fx().pad, fx().calib, fx().mount, h, 25.0 * M_PI / 180, rng);
      const cv::Mat lin = fx().renderer.render(testing::pad_scene(fx().pad), v.world_from_camera,
                                               testing::linear_sharp_imaging(), rng());
      const cv::Mat f = testing::degrade(lin, testing::webcam_profile(), rng);
      p.reset();
      const auto r = p.process(f, 0, Eigen::Quaterniond(v.world_from_body.linear()));
      ASSERT_TRUE(r.ok()) << "h " << h << ": " << to_string(r.status);
      const Eigen::Vector3d e = r.landing_point_camera_m - v.landing_point_camera_m;
      const double dist = v.landing_point_camera_m.norm();
      rel.push_back(e.norm() / dist);
      range += e.dot(v.landing_point_camera_m.normalized()) / dist;
    }
  }
  std::sort(rel.begin(), rel.end());
  EXPECT_LE(rel[static_cast<std::size_t>(0.95 * (rel.size() - 1))], 0.005);
  EXPECT_LE(std::abs(range / rel.size()), 0.0015);

  int seen = 0;
  for (int i = 0; i < 10; ++i) {
    const auto v =
        testing::make_view(fx().pad, fx().calib, fx().mount, 12.0, 25.0 * M_PI / 180, rng);
    const cv::Mat lin = fx().renderer.render(testing::pad_scene(fx().pad), v.world_from_camera,
                                             testing::linear_sharp_imaging(), rng());
    p.reset();
    const auto r = p.process(testing::degrade(lin, testing::webcam_profile(), rng), 0,
                             Eigen::Quaterniond(v.world_from_body.linear()));
    seen += std::any_of(r.detections.begin(), r.detections.end(),
                        [](const auto& d) { return d.id == 0; });
  }
  EXPECT_GE(seen, 8);
}

// No pad in view: ground, other families, foreign ids, painted shapes and
// tag-like grids, through the three imaging chains; not one pad tag may
// reach the pose (bench_vision_clutter runs thousands of frames).
TEST(Pipeline, NoFalseTagsOverClutter) {
  std::mt19937_64 rng(31);
  const testing::Degradation profiles[3] = {testing::clean_profile(), testing::webcam_profile(),
                                            testing::harsh_profile()};
  std::vector<Pipeline> pipelines;
  for (const auto& d : profiles) {
    PipelineConfig cfg;
    cfg.detector.response_gamma = d.gamma;
    pipelines.push_back(make_pipeline(cfg));
  }
  long foreign = 0;
  for (int i = 0; i < 120; ++i) {
    const auto f = testing::make_clutter_frame(fx(), profiles[i % 3], rng);
    const auto r =
        pipelines[i % 3].process(f.image, i, Eigen::Quaterniond(f.world_from_body.linear()));
    ASSERT_TRUE(r.detections.empty()) << "frame " << i << ": false tag " << r.detections[0].id;
  }
  for (const auto& p : pipelines)
    foreign += p.detector().rejected_foreign_ids();
  EXPECT_GT(foreign, 0);  // the frames did hold decodable tags
}

}  // namespace
}  // namespace perch::companion

#include <unistd.h>
#include <fstream>

#include "perch/companion/attitude_file.hpp"

namespace perch::companion {
namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path =
      std::string(::testing::TempDir()) + "/perch_att_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(AttitudeFile, CsvBySidecarAndErrorsNameFileAndLine) {
  const std::string ok = write_temp("ok.csv",
                                    "# recorded by hand\n"
                                    "frame,roll_deg,pitch_deg,yaw_deg\n"
                                    "f0.png, 10, -5, 90\n"
                                    "\n"
                                    "f1.png,0,0,0\n");
  const auto t = load_attitude_csv(ok);
  ASSERT_TRUE(t.ok()) << t.error();
  ASSERT_EQ(t->size(), 2u);
  const FrameAttitude& a = t->at("f0.png");
  EXPECT_NEAR(a.roll_rad, 10 * M_PI / 180, 1e-12);
  EXPECT_NEAR(a.pitch_rad, -5 * M_PI / 180, 1e-12);
  // ZYX: body z in NED for roll r, pitch p is (-sin p... ): check against
  // the renderer's convention.
  const Eigen::Matrix3d r = a.world_from_body().toRotationMatrix();
  const Eigen::Matrix3d expect =
      render::body_pose({0, 0, 0}, a.roll_rad, a.pitch_rad, a.yaw_rad).linear();
  EXPECT_TRUE(r.isApprox(expect, 1e-12));

  const auto bad =
      load_attitude_csv(write_temp("bad.csv", "frame,roll_deg,pitch_deg\nf0.png,1,x\n"));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("bad.csv:2: pitch_deg 'x' is not a number"), std::string::npos)
      << bad.error();
  const auto cols =
      load_attitude_csv(write_temp("cols.csv", "frame,roll_deg,pitch_deg\nf0.png,1\n"));
  EXPECT_NE(cols.error().find("cols.csv:2: 2 columns"), std::string::npos) << cols.error();
  const auto head = load_attitude_csv(write_temp("head.csv", "name,roll,pitch\n"));
  EXPECT_NE(head.error().find("head.csv:1: header must name"), std::string::npos) << head.error();
  const auto twice =
      load_attitude_csv(write_temp("twice.csv", "frame,roll_deg,pitch_deg\na,1,2\na,1,2\n"));
  EXPECT_NE(twice.error().find("twice.csv:3: frame 'a' given twice"), std::string::npos);
  EXPECT_FALSE(load_attitude_csv("/nonexistent/att.csv").ok());

  const auto side = load_attitude_sidecar(write_temp("f0.att", "# ok\n3.5,-2\n"));
  ASSERT_TRUE(side.ok()) << side.error();
  EXPECT_NEAR(side->roll_rad, 3.5 * M_PI / 180, 1e-12);
  const auto side_bad = load_attitude_sidecar(write_temp("f1.att", "3.5\n"));
  EXPECT_NE(side_bad.error().find("f1.att:1: expected roll_deg,pitch_deg"), std::string::npos);
}

}  // namespace
}  // namespace perch::companion
