// SPDX-License-Identifier: BSD-3-Clause
// Pinhole camera calibration with OpenCV's plumb-bob distortion.
//
// Model (OpenCV convention, camera frame x right, y down, z out of the lens):
//   normalised point   (x, y) = (X/Z, Y/Z)
//   r^2 = x^2 + y^2
//   x' = x (1 + k1 r^2 + k2 r^4 + k3 r^6) + 2 p1 x y + p2 (r^2 + 2 x^2)
//   y' = y (1 + k1 r^2 + k2 r^4 + k3 r^6) + p1 (r^2 + 2 y^2) + 2 p2 x y
//   pixel (u, v) = (fx x' + cx, fy y' + cy)
//
// Two file dialects are read, both YAML:
//   * OpenCV calibration sample output ("%YAML:1.0", !!opencv-matrix nodes
//     camera_matrix / distortion_coefficients, image_width / image_height);
//   * ROS camera_calibration ost.yaml (camera_matrix {rows, cols, data},
//     distortion_model plumb_bob, distortion_coefficients, image_width ...).
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "perch/companion/expected.hpp"

namespace perch::companion {

enum class CalibrationDialect { kOpenCv, kRos };

struct Calibration {
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0.0;
  double fy_px = 0.0;
  double cx_px = 0.0;
  double cy_px = 0.0;
  double skew_px = 0.0;
  // k1 k2 p1 p2 [k3 [k4 k5 k6]], as OpenCV orders them.
  std::vector<double> distortion;
  // The camera's tone curve, DN = 255 (E / E_white)^(1 / response_gamma):
  // 1 for a linear (machine-vision) camera, about 2.2 for a webcam's
  // gamma-encoded output. Optional key `response_gamma` in either dialect;
  // the detector linearises with it before refining corners.
  double response_gamma = 1.0;
  CalibrationDialect dialect = CalibrationDialect::kOpenCv;
  std::string source;  // file name, for messages

  cv::Matx33d camera_matrix() const {
    return {fx_px, skew_px, cx_px, 0.0, fy_px, cy_px, 0.0, 0.0, 1.0};
  }
  cv::Mat distortion_mat() const { return cv::Mat(distortion, true).reshape(1, 1); }
};

// Reads either dialect (detected from the keys; ROS files carry
// distortion_model). Errors name the file, the line and the key.
Expected<Calibration> load_calibration(const std::string& path);
Expected<Calibration> parse_calibration(const std::string& yaml_text, const std::string& source);

enum class SizePolicy { kRefuse, kScale };

// Makes a calibration usable for frames of width x height. Equal sizes pass
// unchanged. A different size with the same aspect ratio is scaled (focal
// lengths and principal point; distortion is unit-free) when policy is kScale
// and refused otherwise; a different aspect ratio is always refused, because
// it means cropping, which scaling cannot describe.
Expected<Calibration> fit_calibration(const Calibration& calib, int width_px, int height_px,
                                      SizePolicy policy);

// The committed default for a Logitech C270-class webcam at 640x480.
std::string default_calibration_path();

}  // namespace perch::companion
