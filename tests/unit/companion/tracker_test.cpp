// SPDX-License-Identifier: BSD-3-Clause
// The region tracker's search schedule (pure) and the pipeline's search
// budget on rendered frames: a far pad is still found after a long loss,
// a pad that leaves the tracked region is found in the same frame, and a
// decoy pad (foreign ids) is never taken for the pad.
#include <gtest/gtest.h>

#include <algorithm>

#include "pad_views.hpp"
#include "perch/companion/pipeline.hpp"
#include "perch/companion/region_tracker.hpp"

namespace perch::companion {
namespace {

const cv::Size kFrame(640, 480);

TEST(RegionTracker, LostSearchGoesFullResolutionOnceThenOnePassPerFrame) {
  RegionTracker tracker;  // defaults: 1 full frame, 2x2 tiles, every 2nd lost frame
  DetectionPlan p = tracker.plan(kFrame);
  EXPECT_EQ(p.kind, PassKind::kSearchDecimated);
  EXPECT_EQ(p.roi, cv::Rect(0, 0, 640, 480));
  auto next = tracker.fallback(p, kFrame);
  ASSERT_TRUE(next.has_value());
  EXPECT_EQ(next->kind, PassKind::kSearchFull);
  EXPECT_EQ(next->decimate, 1.0);
  EXPECT_EQ(next->roi, cv::Rect(0, 0, 640, 480));
  EXPECT_FALSE(tracker.fallback(*next, kFrame).has_value());
  tracker.missed();

  // Lost frames 1..9: decimated, tile 0, decimated, tile 1, ... tile 3,
  // decimated; one pass each.
  std::vector<int> tiles;
  for (int f = 1; f <= 9; ++f) {
    p = tracker.plan(kFrame);
    EXPECT_FALSE(tracker.fallback(p, kFrame).has_value()) << "frame " << f;
    if (p.kind == PassKind::kSearchTile) {
      EXPECT_EQ(p.decimate, 1.0);
      EXPECT_EQ(p.roi, tracker.tile(p.tile, kFrame));
      EXPECT_LT(p.roi.area(), 640 * 480 / 2);
    } else {
      EXPECT_EQ(p.kind, PassKind::kSearchDecimated);
      EXPECT_EQ(p.decimate, 2.0);
    }
    tiles.push_back(p.kind == PassKind::kSearchTile ? p.tile : -1);
    tracker.missed();
  }
  EXPECT_EQ(tiles, (std::vector<int>{-1, 0, -1, 1, -1, 2, -1, 3, -1}));
  EXPECT_EQ(tracker.lost_frames(), 10);
  EXPECT_EQ(tracker.plan(kFrame).tile, 0);  // and round again
}

TEST(RegionTracker, EverySmallTagLiesWhollyInsideSomeTile) {
  TrackerConfig cfg;
  RegionTracker tracker(cfg);
  const int n = cfg.tiles_per_side * cfg.tiles_per_side;
  // A tag the decimated pass can miss (border side < 40 px) spans at most
  // 40 sqrt(2) + 2 px in any direction, rotated, with its white ring.
  const int box = 45;
  ASSERT_LE(box, cfg.tile_overlap_px);
  for (int y = 0; y + box <= kFrame.height; y += 3) {
    for (int x = 0; x + box <= kFrame.width; x += 3) {
      const cv::Rect tag(x, y, box, box);
      bool inside = false;
      for (int i = 0; i < n && !inside; ++i)
        inside = (tracker.tile(i, kFrame) & tag) == tag;
      ASSERT_TRUE(inside) << "box at " << x << "," << y;
    }
  }
}

TEST(RegionTracker, FoundResetsTheLossAndARegionMissSearchesTheWholeFrame) {
  RegionTracker tracker;
  for (int i = 0; i < 5; ++i)
    tracker.missed();
  EXPECT_EQ(tracker.lost_frames(), 5);
  tracker.found({{300, 200}, {340, 200}, {340, 240}, {300, 240}}, 40.0, kFrame);
  EXPECT_EQ(tracker.lost_frames(), 0);
  const DetectionPlan p = tracker.plan(kFrame);
  EXPECT_EQ(p.kind, PassKind::kRegion);
  EXPECT_TRUE(p.tracking);
  EXPECT_TRUE(p.roi.contains({320, 220}));
  EXPECT_LT(p.roi.area(), 640 * 480 / 10);
  const auto search = tracker.fallback(p, kFrame);
  ASSERT_TRUE(search.has_value());
  EXPECT_EQ(search->kind, PassKind::kSearchDecimated);
  EXPECT_EQ(search->roi, cv::Rect(0, 0, 640, 480));
  // Just lost: the whole frame at full resolution follows.
  const auto full = tracker.fallback(*search, kFrame);
  ASSERT_TRUE(full.has_value());
  EXPECT_EQ(full->kind, PassKind::kSearchFull);
}

TEST(RegionTracker, DisabledTrackingIsOneDecimatedPassPerFrame) {
  TrackerConfig cfg;
  cfg.enabled = false;
  RegionTracker tracker(cfg);
  tracker.found({{300, 200}, {340, 240}}, 40.0, kFrame);
  const DetectionPlan p = tracker.plan(kFrame);
  EXPECT_EQ(p.kind, PassKind::kSearchDecimated);
  EXPECT_FALSE(tracker.fallback(p, kFrame).has_value());
}

testing::DefaultPad& fx() {
  return testing::default_pad();
}

Pipeline make_pipeline(PipelineConfig config = {}) {
  auto p = Pipeline::create(fx().calib, fx().pad, fx().mount, config);
  EXPECT_TRUE(p.ok()) << p.error();
  return std::move(p.value());
}

// The same pad with ids the pad does not use.
PadLayout decoy_of(const PadLayout& pad) {
  PadLayout d = pad;
  for (PadTag& t : d.tags)
    t.id += 100;
  return d;
}

TEST(PipelineSearch, FarPadFoundWithinEightFramesAfterALongLoss) {
  std::mt19937_64 rng(11);
  const auto view = testing::make_view(fx().pad, fx().calib, fx().mount, 10.0, 0.05, rng);
  const cv::Mat far = fx().renderer.render(testing::pad_scene(fx().pad), view.world_from_camera,
                                           render::Imaging{}, 3);
  {
    // Precondition: the decimated search alone does not see it.
    PipelineConfig fixed;
    fixed.tracker.enabled = false;
    Pipeline p = make_pipeline(fixed);
    ASSERT_EQ(p.process(far, 0, std::nullopt).status, FrameStatus::kNoPadTags);
  }
  Pipeline pipeline = make_pipeline();
  const cv::Mat empty(480, 640, CV_8UC1, cv::Scalar(90));
  for (int i = 0; i < 7; ++i)
    EXPECT_EQ(pipeline.process(empty, i, std::nullopt).status, FrameStatus::kNoPadTags);
  int found_at = -1;
  for (int i = 0; i < 8 && found_at < 0; ++i) {
    const FrameResult r = pipeline.process(far, 100 + i, std::nullopt);
    EXPECT_EQ(r.detection_passes, 1);
    if (!r.detections.empty()) {
      found_at = i;
      EXPECT_EQ(r.plan.kind, PassKind::kSearchTile);
    }
  }
  EXPECT_GE(found_at, 0) << "far pad not found in 8 frames";
  EXPECT_EQ(pipeline.counters().full_searches, 1);  // the first lost frame only
  EXPECT_GE(pipeline.counters().tile_searches, 1);
  // Found: the next frame is tracked in a small region at full resolution.
  const FrameResult tracked = pipeline.process(far, 200, std::nullopt);
  EXPECT_EQ(tracked.plan.kind, PassKind::kRegion);
  EXPECT_EQ(tracked.detection_passes, 1);
  EXPECT_FALSE(tracked.detections.empty());
}

TEST(PipelineSearch, PadLeavingTheRegionIsFoundInTheSameFrameAndDecoysAreIgnored) {
  std::mt19937_64 rng(4);
  const auto view = testing::make_view(fx().pad, fx().calib, fx().mount, 3.0, 0.05, rng, false);
  // The pad where the camera aims, then the same pad 0.8 m to the side
  // (outside the tracked region), with a decoy where the pad was.
  render::Scene first = testing::pad_scene(fx().pad);
  render::Scene moved = testing::pad_scene(fx().pad);
  const Eigen::Vector3d shift(0.0, 0.8, 0.0);
  moved.pads.front().world_from_pad.translation() += shift;
  moved.pads.push_back({decoy_of(fx().pad), Eigen::Isometry3d::Identity(), 0.02});
  const Eigen::Quaterniond att(view.world_from_body.linear());
  Pipeline pipeline = make_pipeline();
  const FrameResult a =
      pipeline.process(fx().renderer.render(first, view.world_from_camera, {}, 1), 0, att);
  ASSERT_TRUE(a.ok());
  const FrameResult b =
      pipeline.process(fx().renderer.render(moved, view.world_from_camera, {}, 2), 1, att);
  ASSERT_TRUE(b.ok()) << to_string(b.status);
  EXPECT_GE(b.detection_passes, 2);  // the region (now the decoy's) held no pad tag
  EXPECT_NE(b.plan.kind, PassKind::kRegion);
  EXPECT_GT(pipeline.detector().rejected_foreign_ids(), 0);
  // The landing point moved with the pad, not with the decoy.
  const Eigen::Vector3d moved_camera =
      a.landing_point_camera_m + view.world_from_camera.linear().transpose() * shift;
  EXPECT_LT((b.landing_point_camera_m - moved_camera).norm(), 0.02)
      << b.landing_point_camera_m.transpose() << " vs " << moved_camera.transpose();
  // Decoy alone: no pose, and the loss is counted.
  render::Scene decoy_only;
  decoy_only.pads.push_back({decoy_of(fx().pad), Eigen::Isometry3d::Identity(), 0.02});
  const FrameResult c =
      pipeline.process(fx().renderer.render(decoy_only, view.world_from_camera, {}, 3), 2, att);
  EXPECT_EQ(c.status, FrameStatus::kNoPadTags);
  EXPECT_EQ(pipeline.counters().no_pad_tags, 1);
}

}  // namespace
}  // namespace perch::companion
