// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/sensor_registrar.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "perch/mission/registration.hpp"

namespace perch::companion {

namespace {

Eigen::Isometry3d isometry(const PadPose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = pose.rotation_camera_from_pad;
  t.translation() = pose.landing_point_camera_m;
  return t;
}

}  // namespace

Expected<SensorRegistrar> SensorRegistrar::create(std::vector<StructurePad> structure,
                                                  std::optional<StructureAxis> axis,
                                                  Eigen::Vector3d sensor_in_top_tag_m,
                                                  const DetectorConfig& detector, PoseConfig pose) {
  std::set<int> ids;
  for (const StructurePad& s : structure) {
    for (const PadTag& t : s.pad.tags)
      ids.insert(t.id);
  }
  DetectorConfig dc = detector;
  if (!structure.empty()) dc.family = structure.front().pad.family.name;
  // An empty id set would accept every tag; with no structure pads the
  // registrar is never asked for a frame, but keep it selective anyway.
  if (ids.empty()) ids.insert(-1);
  auto d = TagDetector::create(dc, ids);
  if (!d) return make_error("registration detector: " + d.error());
  return SensorRegistrar(std::move(structure), axis, sensor_in_top_tag_m, std::move(d.value()),
                         pose);
}

SensorRegistrar::SensorRegistrar(std::vector<StructurePad> structure,
                                 std::optional<StructureAxis> axis,
                                 Eigen::Vector3d sensor_in_top_tag_m, TagDetector detector,
                                 PoseConfig pose)
    : structure_(std::move(structure)),
      axis_(axis),
      sensor_in_top_tag_m_(sensor_in_top_tag_m),
      detector_(std::move(detector)),
      pose_(pose) {}

void SensorRegistrar::begin(const std::string& location, const std::string& target) {
  active_ = true;
  location_ = location;
  target_ = target;
  frames_.clear();
}

std::variant<FrameRegistration, std::string> SensorRegistrar::add_frame(
    const cv::Mat& gray, const Calibration& calib, const Eigen::Isometry3d& camera_from_top_tag,
    const std::optional<Eigen::Vector3d>& pad_normal_camera) {
  ++frames_tried_;
  const std::vector<TagDetection> all = detector_.detect(gray, cv::Rect(0, 0, gray.cols, gray.rows),
                                                         detector_.config().search_decimate);
  std::vector<mission::StructureReference> refs;
  std::vector<std::pair<int, Eigen::Isometry3d>> solved;  // structure index, camera_from_pad
  for (std::size_t i = 0; i < structure_.size(); ++i) {
    const PadLayout& pad = structure_[i].pad;
    std::vector<TagDetection> mine;
    for (const TagDetection& d : all) {
      if (pad.find(d.id) != nullptr) mine.push_back(d);
    }
    if (mine.empty()) continue;
    PoseHints hints;
    hints.pad_normal_camera = pad_normal_camera;
    const PoseEstimate e = solve_pad_pose(mine, pad, calib, hints, pose_);
    if (e.status != PoseStatus::kOk) continue;
    const Eigen::Isometry3d camera_from_pad = isometry(e.pose);
    refs.push_back({camera_from_pad, structure_[i].site_from_pad});
    solved.emplace_back(static_cast<int>(i), camera_from_pad);
  }
  auto r = mission::register_sensor(refs, camera_from_top_tag, sensor_in_top_tag_m_);
  if (const auto* why = std::get_if<std::string>(&r)) return *why;
  FrameRegistration f;
  f.site = std::get<mission::Registration>(r);
  double best = 0.0;
  for (const auto& [index, camera_from_pad] : solved) {
    const double d = (structure_[static_cast<std::size_t>(index)].site_from_pad.translation() -
                      f.site.sensor_structure_m)
                         .norm();
    if (f.nearest_pad < 0 || d < best) {
      best = d;
      f.nearest_pad = index;
      f.sensor_pad_m =
          camera_from_pad.inverse(Eigen::Isometry) * (camera_from_top_tag * sensor_in_top_tag_m_);
    }
  }
  if (active_) frames_.push_back(f);
  ++frames_registered_;
  return f;
}

std::optional<SensorRegistration> SensorRegistrar::end() {
  active_ = false;
  if (frames_.empty()) return std::nullopt;
  SensorRegistration out;
  out.location = location_;
  out.target = target_;
  out.frames = static_cast<int>(frames_.size());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::map<int, int> nearest_votes;
  for (const FrameRegistration& f : frames_) {
    mean += f.site.sensor_structure_m;
    out.registration.references_used =
        std::max(out.registration.references_used, f.site.references_used);
    ++nearest_votes[f.nearest_pad];
  }
  mean /= static_cast<double>(frames_.size());
  out.registration.sensor_structure_m = mean;
  for (const FrameRegistration& f : frames_) {
    out.registration.spread_m =
        std::max(out.registration.spread_m, (f.site.sensor_structure_m - mean).norm());
  }
  const int nearest =
      std::max_element(nearest_votes.begin(), nearest_votes.end(),
                       [](const auto& a, const auto& b) { return a.second < b.second; })
          ->first;
  if (nearest >= 0) {
    out.pad = structure_[static_cast<std::size_t>(nearest)].location;
    Eigen::Vector3d on_pad = Eigen::Vector3d::Zero();
    int n = 0;
    for (const FrameRegistration& f : frames_) {
      if (f.nearest_pad != nearest) continue;
      on_pad += f.sensor_pad_m;
      ++n;
    }
    out.sensor_pad_m = on_pad / static_cast<double>(n);
  }
  if (axis_) out.along_axis_m = (mean - axis_->origin_site_m).dot(axis_->direction);
  frames_.clear();
  return out;
}

}  // namespace perch::companion
