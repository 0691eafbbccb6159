// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/calibration.hpp"

#include <cmath>

#include "perch/util/yaml_reader.hpp"

namespace perch::companion {
namespace {

using util::YamlReader;

// Keys of the two dialects. OpenCV's calibration samples write more than the
// intrinsics (board, per-view errors, extrinsics): known, not read.
const std::vector<std::string> kOpenCvKeys = {"calibration_time",
                                              "nframes",
                                              "nr_of_frames",
                                              "image_width",
                                              "image_height",
                                              "board_width",
                                              "board_height",
                                              "square_size",
                                              "aspectRatio",
                                              "fix_aspect_ratio",
                                              "fisheye_model",
                                              "flags",
                                              "camera_matrix",
                                              "distortion_coefficients",
                                              "avg_reprojection_error",
                                              "per_view_reprojection_errors",
                                              "extrinsic_parameters",
                                              "image_points",
                                              "grid_points",
                                              "response_gamma"};
const std::vector<std::string> kRosKeys = {
    "image_width",          "image_height",      "camera_name",
    "camera_matrix",        "distortion_model",  "distortion_coefficients",
    "rectification_matrix", "projection_matrix", "response_gamma"};

struct MatrixNode {
  int rows = 0;
  int cols = 0;
  std::vector<double> data;
};

// {rows, cols, [dt,] data}; every value finite and within +-limit.
bool read_matrix(YamlReader& r, const YAML::Node& root, const char* key, bool opencv, double limit,
                 MatrixNode& m) {
  YAML::Node node;
  if (!r.section(root, "", key, node, true)) return false;
  if (opencv) {
    r.check_keys(node, key, {"rows", "cols", "dt", "data"});
  } else {
    r.check_keys(node, key, {"rows", "cols", "data"});
  }
  const auto dims = util::within(1, 16);
  const bool ok = r.integer(node, key, "rows", m.rows, true, dims) &
                  r.integer(node, key, "cols", m.cols, true, dims) &
                  r.list(node, key, "data", m.data, true, 1, 256, util::within(-limit, limit));
  if (!ok) return false;
  if (static_cast<std::size_t>(m.rows * m.cols) != m.data.size()) {
    r.error(node, key,
            "rows x cols = " + std::to_string(m.rows) + " x " + std::to_string(m.cols) +
                " but data has " + std::to_string(m.data.size()) + " values");
    return false;
  }
  return true;
}

// OpenCV's FileStorage writes "%YAML:1.0", which is not a valid YAML
// directive; blank it (keeping line numbers) before yaml-cpp sees it.
std::string strip_opencv_directive(std::string text) {
  if (text.rfind("%YAML:", 0) == 0) {
    const auto eol = text.find('\n');
    text.replace(0, eol == std::string::npos ? text.size() : eol, "");
  }
  return text;
}

Expected<Calibration> read_calibration(YamlReader& r, const YAML::Node& root) {
  Calibration c;
  c.source = r.file();
  c.dialect = root["distortion_model"] ? CalibrationDialect::kRos : CalibrationDialect::kOpenCv;
  const bool opencv = c.dialect == CalibrationDialect::kOpenCv;
  r.check_keys(root, "", opencv ? kOpenCvKeys : kRosKeys);
  if (!opencv) {
    std::string model;
    if (r.text(root, "", "distortion_model", model, true) && model != "plumb_bob" &&
        model != "rational_polynomial") {
      r.error(root["distortion_model"], "distortion_model",
              "'" + model + "' is not supported (plumb_bob or rational_polynomial)");
    }
  }
  const auto size_px = util::within(1, 100000, "px");
  r.integer(root, "", "image_width", c.width_px, true, size_px);
  r.integer(root, "", "image_height", c.height_px, true, size_px);

  MatrixNode k;
  if (read_matrix(r, root, "camera_matrix", opencv, 1e7, k)) {
    if (k.rows != 3 || k.cols != 3) {
      r.error(root["camera_matrix"], "camera_matrix", "must be 3x3");
    } else {
      const auto& m = k.data;
      c.fx_px = m[0];
      c.skew_px = m[1];
      c.cx_px = m[2];
      c.fy_px = m[4];
      c.cy_px = m[5];
      if (m[3] != 0.0 || m[6] != 0.0 || m[7] != 0.0 || m[8] != 1.0) {
        r.error(root["camera_matrix"], "camera_matrix",
                "must have the form [fx s cx; 0 fy cy; 0 0 1]");
      } else if (!(c.fx_px > 0.0) || !(c.fy_px > 0.0) || c.fx_px > 1e6 || c.fy_px > 1e6) {
        r.error(root["camera_matrix"], "camera_matrix",
                "focal lengths fx, fy must be in (0, 1e6] px, got " + util::show(c.fx_px) + ", " +
                    util::show(c.fy_px));
      }
    }
  }
  MatrixNode d;
  if (read_matrix(r, root, "distortion_coefficients", opencv, 1e6, d)) {
    const std::size_t n = d.data.size();
    if (n != 4 && n != 5 && n != 8) {
      r.error(root["distortion_coefficients"], "distortion_coefficients",
              "must have 4, 5 or 8 values, not " + std::to_string(n));
    }
    c.distortion = d.data;
  }
  // perch's own key, in either dialect: the camera's tone curve (1: linear).
  r.real(root, "", "response_gamma", c.response_gamma, false, util::within(0.5, 4.0));
  for (const char* key : {"rectification_matrix", "projection_matrix"}) {
    MatrixNode unused;
    if (!opencv && root[key]) read_matrix(r, root, key, false, 1e7, unused);
  }
  if (!r.ok()) return make_error(r.message());
  return c;
}

}  // namespace

Expected<Calibration> parse_calibration(const std::string& yaml_text, const std::string& source) {
  YamlReader r(source);
  const auto root = r.load_text(strip_opencv_directive(yaml_text));
  if (!root) return make_error(r.message());
  return read_calibration(r, *root);
}

Expected<Calibration> load_calibration(const std::string& path) {
  auto text = util::read_text_file(path, util::kMaxYamlBytes);
  if (!text) return make_error(text.error());
  return parse_calibration(*text, path);
}

Expected<Calibration> fit_calibration(const Calibration& calib, int width_px, int height_px,
                                      SizePolicy policy) {
  if (calib.width_px == width_px && calib.height_px == height_px) return calib;
  const std::string sizes = std::to_string(calib.width_px) + "x" + std::to_string(calib.height_px) +
                            " but frames are " + std::to_string(width_px) + "x" +
                            std::to_string(height_px);
  // Same aspect ratio: integer cross-multiplication, no rounding question.
  if (static_cast<long>(calib.width_px) * height_px !=
      static_cast<long>(calib.height_px) * width_px) {
    return make_error(calib.source + ": calibration is for " + sizes +
                      " (different aspect ratio: the camera crops, recalibrate at this size)");
  }
  if (policy == SizePolicy::kRefuse) {
    return make_error(calib.source + ": calibration is for " + sizes +
                      " (allow scaling or recalibrate at this size)");
  }
  const double s = static_cast<double>(width_px) / calib.width_px;
  Calibration out = calib;
  out.width_px = width_px;
  out.height_px = height_px;
  out.fx_px *= s;
  out.fy_px *= s;
  out.skew_px *= s;
  // Pixel centres: OpenCV's pixel (0,0) is the centre of the first pixel, so
  // scaling maps (c + 0.5) * s - 0.5.
  out.cx_px = (calib.cx_px + 0.5) * s - 0.5;
  out.cy_px = (calib.cy_px + 0.5) * s - 0.5;
  return out;
}

std::string default_calibration_path() {
  return std::string(PERCH_COMPANION_DATA_DIR) + "/c270_640x480.yaml";
}

}  // namespace perch::companion
