// SPDX-License-Identifier: BSD-3-Clause
// Where to look, and at what resolution, in the next frame.
//
// Small tags far away need the full resolution; near tags are fast to find
// decimated. The tracker keeps the pad's predicted image region (the pad's
// board projected with the last pose, grown by a motion margin) and detects
// only there, decimated so that the largest predicted tag still spans
// `min_tag_px_decimated` pixels of the decimated image. When the region
// holds no pad tag, the same frame is searched whole, decimated by
// `search_decimate` (cheap, finds near pads), and then at full resolution
// (finds far pads).
//
// Search budget. A whole frame at full resolution costs about six decimated
// searches (640x480: ~33 ms against ~5 ms), and a pad that stays out of
// view (on the ground before take-off, after touchdown, during a search
// flight) would pay both on every frame. So only the first
// `full_frames_when_lost` frames of a loss (the pad was just seen: find it
// now if it is there) get the decimated and the full-resolution whole
// frame. After those every lost frame runs one pass: every
// `tile_every`-th frame one tile of a tiles_per_side x tiles_per_side grid
// at full resolution, cycling through the tiles, the others the decimated
// whole frame. The tiles overlap by `tile_overlap_px`, more than the
// extent of any tag the decimated pass misses, so every such tag lies
// wholly inside some tile. At the defaults a near pad is found within 2
// frames, a far one within 8 (0.27 s at 30 Hz, while its image moves a few
// pixels), at an average cost per lost frame of half a decimated search
// plus 1/8 of a full-resolution one.
// With tracking disabled every frame is one whole-frame pass at
// `search_decimate`: the fixed-decimation baseline.
#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

namespace perch::companion {

struct TrackerConfig {
  bool enabled = true;
  double margin_frac = 0.35;  // of the predicted region's size, each side
  int margin_min_px = 24;
  double min_tag_px_decimated = 40.0;
  double max_decimate = 4.0;
  double search_decimate = 2.0;
  int lost_after_misses = 1;  // misses in the region before searching
  // Full-resolution search budget once the pad is lost (see above).
  int full_frames_when_lost = 1;  // lost frames searched whole at full resolution
  int tiles_per_side = 2;         // then one tile of this grid per pass
  int tile_every = 2;             // a tile on every tile_every-th lost frame; 0: none
  int tile_overlap_px = 64;
};

enum class PassKind { kRegion, kSearchDecimated, kSearchFull, kSearchTile };
const char* to_string(PassKind kind);

struct DetectionPlan {
  cv::Rect roi;
  double decimate = 1.0;
  bool tracking = false;  // false: a search (whole frame or one tile of it)
  PassKind kind = PassKind::kSearchDecimated;
  int tile = -1;  // kSearchTile: index in the grid, row major
};

class RegionTracker {
 public:
  explicit RegionTracker(TrackerConfig config = {}) : config_(config) {}

  // The first pass of the next frame (a function of the state only).
  DetectionPlan plan(const cv::Size& frame) const;
  // The pass that follows `failed` in the same frame when it found no pad
  // tag; nullopt: none, the frame has no pad.
  std::optional<DetectionPlan> fallback(const DetectionPlan& failed, const cv::Size& frame) const;

  // After a successful pose: the pad's projected outline (pixels) and the
  // side in pixels of the largest tag predicted wholly inside the frame.
  void found(const std::vector<cv::Point2d>& pad_outline_px, double largest_tag_px,
             const cv::Size& frame);
  // Once per frame without a pose.
  void missed();
  void reset();

  bool tracking() const { return tracking_; }
  // Consecutive frames without a pose.
  int lost_frames() const { return lost_frames_; }
  // Tile i of the full-resolution search grid, clipped to the frame.
  cv::Rect tile(int i, const cv::Size& frame) const;

 private:
  TrackerConfig config_;
  bool tracking_ = false;
  cv::Rect roi_;
  double decimate_ = 1.0;
  int misses_ = 0;
  int lost_frames_ = 0;
};

}  // namespace perch::companion
