// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/region_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace perch::companion {

const char* to_string(PassKind kind) {
  switch (kind) {
    case PassKind::kRegion:
      return "region";
    case PassKind::kSearchDecimated:
      return "search_decimated";
    case PassKind::kSearchFull:
      return "search_full";
    case PassKind::kSearchTile:
      return "search_tile";
  }
  return "?";
}

DetectionPlan RegionTracker::plan(const cv::Size& frame) const {
  const cv::Rect whole(0, 0, frame.width, frame.height);
  if (!config_.enabled) return {whole, config_.search_decimate, false, PassKind::kSearchDecimated};
  if (tracking_) return {roi_ & whole, decimate_, true, PassKind::kRegion};
  // Long lost: every tile_every-th frame is one full-resolution tile.
  const int k = lost_frames_ - config_.full_frames_when_lost;
  if (k >= 0 && config_.tile_every > 0 && config_.search_decimate > 1.0 &&
      k % config_.tile_every == config_.tile_every - 1) {
    const int n = std::max(1, config_.tiles_per_side);
    const int i = (k / config_.tile_every) % (n * n);
    return {tile(i, frame), 1.0, false, PassKind::kSearchTile, i};
  }
  return {whole, config_.search_decimate, false, PassKind::kSearchDecimated};
}

std::optional<DetectionPlan> RegionTracker::fallback(const DetectionPlan& failed,
                                                     const cv::Size& frame) const {
  if (!config_.enabled) return std::nullopt;
  const cv::Rect whole(0, 0, frame.width, frame.height);
  switch (failed.kind) {
    case PassKind::kRegion:
      return DetectionPlan{whole, config_.search_decimate, false, PassKind::kSearchDecimated};
    case PassKind::kSearchDecimated:
      // Just lost: the whole frame at full resolution too (unless the
      // decimated pass was already at full resolution).
      if (config_.search_decimate > 1.0 && lost_frames_ < config_.full_frames_when_lost) {
        return DetectionPlan{whole, 1.0, false, PassKind::kSearchFull};
      }
      return std::nullopt;
    case PassKind::kSearchFull:
    case PassKind::kSearchTile:
      return std::nullopt;
  }
  return std::nullopt;
}

cv::Rect RegionTracker::tile(int i, const cv::Size& frame) const {
  const int n = std::max(1, config_.tiles_per_side);
  const int half = std::max(0, config_.tile_overlap_px) / 2;
  const int col = i % n;
  const int row = (i / n) % n;
  const int x0 = col * frame.width / n - half;
  const int x1 = (col + 1) * frame.width / n + half;
  const int y0 = row * frame.height / n - half;
  const int y1 = (row + 1) * frame.height / n + half;
  return cv::Rect(cv::Point(x0, y0), cv::Point(x1, y1)) & cv::Rect(0, 0, frame.width, frame.height);
}

void RegionTracker::found(const std::vector<cv::Point2d>& pad_outline_px, double largest_tag_px,
                          const cv::Size& frame) {
  if (pad_outline_px.empty()) return missed();
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& p : pad_outline_px) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  const double mx = std::max<double>(config_.margin_min_px, config_.margin_frac * (x1 - x0));
  const double my = std::max<double>(config_.margin_min_px, config_.margin_frac * (y1 - y0));
  const cv::Rect whole(0, 0, frame.width, frame.height);
  const cv::Rect grown(
      cv::Point(static_cast<int>(std::floor(std::max(x0 - mx, -1.0))),
                static_cast<int>(std::floor(std::max(y0 - my, -1.0)))),
      cv::Point(static_cast<int>(std::ceil(std::min(x1 + mx, frame.width + 1.0))),
                static_cast<int>(std::ceil(std::min(y1 + my, frame.height + 1.0)))));
  roi_ = grown & whole;
  decimate_ = std::clamp(std::floor(largest_tag_px / config_.min_tag_px_decimated), 1.0,
                         config_.max_decimate);
  tracking_ = roi_.area() > 0;
  misses_ = 0;
  lost_frames_ = 0;
}

void RegionTracker::missed() {
  if (tracking_ && ++misses_ >= config_.lost_after_misses) tracking_ = false;
  ++lost_frames_;
}

void RegionTracker::reset() {
  tracking_ = false;
  misses_ = 0;
  lost_frames_ = 0;
}

}  // namespace perch::companion
