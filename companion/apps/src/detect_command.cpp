// SPDX-License-Identifier: BSD-3-Clause
// perch-companion detect: one JSON object per frame on stdout.
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "perch/companion/attitude_file.hpp"
#include "perch/companion/capture_thread.hpp"
#include "perch/companion/frame_source.hpp"

namespace perch::companion {

namespace {

nlohmann::json to_json(const CameraFrame& frame, const FrameResult& r, bool attitude) {
  nlohmann::json j;
  j["frame"] = frame.name;
  j["ok"] = r.ok();
  if (r.ok()) {
    const auto& t = r.landing_point_camera_m;
    j["t_cam_m"] = {t.x(), t.y(), t.z()};
    j["yaw_rad"] = r.pad_yaw_body_rad;
    // Pad z (into the surface) in camera and body axes: a level pad's is
    // gravity, so with --attitude it shows how far the pad is from level.
    const Eigen::Vector3d n_cam = r.estimate.pose.rotation_camera_from_pad.col(2);
    const Eigen::Vector3d n_body = r.pad_in_body.toRotationMatrix().col(2);
    j["pad_normal_cam"] = {n_cam.x(), n_cam.y(), n_cam.z()};
    j["pad_normal_body"] = {n_body.x(), n_body.y(), n_body.z()};
    j["branch"] = to_string(r.estimate.choice);
    j["tags"] = r.estimate.tag_ids;
    j["rms_px"] = r.estimate.rms_px;
  } else {
    j["status"] = to_string(r.status);
    j["t_cam_m"] = nlohmann::json::array();
    j["tags"] = nlohmann::json::array();
  }
  j["attitude"] = attitude;
  j["ms"] = {{"detect", r.times.detect_us / 1000.0}, {"pose", r.times.pose_us / 1000.0}};
  return j;
}

// --attitude FILE (a CSV by frame name) or --attitude sidecar (one file
// per image beside it): attitude_file.hpp.
struct AttitudeSource {
  bool sidecar = false;
  AttitudeTable table;
  std::string csv_path;
};

Expected<Eigen::Quaterniond> attitude_for(const AttitudeSource& a, const std::string& folder,
                                          const CameraFrame& frame) {
  if (a.sidecar) {
    const std::string path =
        (std::filesystem::path(folder) / std::filesystem::path(frame.name).stem()).string() +
        ".att";
    auto att = load_attitude_sidecar(path);
    if (!att) return make_error(att.error());
    return att->world_from_body();
  }
  const auto it = a.table.find(frame.name);
  if (it == a.table.end()) {
    return make_error(a.csv_path + ": no row for frame '" + frame.name + "'");
  }
  return it->second.world_from_body();
}

}  // namespace

int detect_command(int argc, char** argv) {
  auto values = kVisionValues;
  values.insert({"images", "video", "camera", "frames", "attitude"});
  auto args = cli::parse(argc, argv, 2, values, kVisionFlags);
  if (!args) {
    std::cerr << "perch-companion detect: " << args.error() << "\n";
    return 2;
  }
  const int sources = args->has("images") + args->has("video") + args->has("camera");
  if (sources != 1) {
    std::cerr << "perch-companion detect: give exactly one of --images DIR, --video F, "
                 "--camera DEV\n";
    return 2;
  }
  auto setup = vision_setup(*args);
  if (!setup) {
    std::cerr << "perch-companion detect: " << setup.error() << "\n";
    return 2;
  }
  const std::string spec = args->has("images")  ? args->get("images")
                           : args->has("video") ? args->get("video")
                                                : args->get("camera");
  std::optional<AttitudeSource> attitude;
  if (args->has("attitude")) {
    AttitudeSource a;
    a.sidecar = args->get("attitude") == "sidecar";
    if (a.sidecar && !args->has("images")) {
      std::cerr << "perch-companion detect: --attitude sidecar needs --images DIR\n";
      return 2;
    }
    if (!a.sidecar) {
      a.csv_path = args->get("attitude");
      auto t = load_attitude_csv(a.csv_path);
      if (!t) {
        std::cerr << "perch-companion detect: " << t.error() << "\n";
        return 2;
      }
      a.table = std::move(t.value());
    }
    attitude = std::move(a);
  }
  auto source = open_source(spec);
  if (!source) {
    std::cerr << "perch-companion detect: " << source.error() << "\n";
    return 2;
  }
  auto max_frames = args->number("frames", -1);
  if (!max_frames) {
    std::cerr << "perch-companion detect: " << max_frames.error() << "\n";
    return 2;
  }
  const bool live = args->has("camera");
  // Live cameras go through the capture thread (newest frame only);
  // files and folders are processed frame by frame.
  std::unique_ptr<CaptureThread> capture;
  if (live) {
    capture = std::make_unique<CaptureThread>(std::move(source.value()), monotonic_us, 0);
    capture->start();
  }
  std::optional<Pipeline> pipeline;
  long n = 0;
  for (; *max_frames < 0 || n < *max_frames; ++n) {
    CameraFrame frame;
    if (live) {
      auto f = capture->take_newest(2000);
      if (!f) {
        const auto st = capture->stats();
        std::cerr << "perch-companion detect: "
                  << (st.last_error.empty() ? "no frame from the camera" : st.last_error) << "\n";
        return 1;
      }
      frame = std::move(*f);
    } else {
      const GrabResult g = (*source)->grab(frame);
      if (g.status == GrabStatus::kEnd) break;
      if (g.status == GrabStatus::kError) {
        std::cerr << "perch-companion detect: " << g.message << "\n";
        return 1;
      }
    }
    if (!pipeline) {
      auto p = make_pipeline(*setup, frame.gray.cols, frame.gray.rows, monotonic_us);
      if (!p) {
        std::cerr << "perch-companion detect: " << p.error() << "\n";
        return 2;
      }
      pipeline.emplace(std::move(p.value()));
    }
    std::optional<Eigen::Quaterniond> att;
    if (attitude) {
      auto q = attitude_for(*attitude, spec, frame);
      if (!q) {
        std::cerr << "perch-companion detect: " << q.error() << "\n";
        return 2;
      }
      att = *q;
    }
    const FrameResult r = pipeline->process(frame.gray, frame.capture_time_us, att);
    std::cout << to_json(frame, r, att.has_value()).dump() << "\n";
  }
  std::cout.flush();
  if (pipeline) {
    const auto& c = pipeline->counters();
    std::cerr << "perch-companion detect: " << c.frames << " frames, " << c.ok << " with pose, "
              << c.no_pad_tags << " without pad tags, " << c.rms_too_high << " over the RMS gate\n";
  }
  return 0;
}

}  // namespace perch::companion
