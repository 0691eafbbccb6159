// SPDX-License-Identifier: BSD-3-Clause
// The imaging chain of a simulated camera: what happens between the scene's
// radiance and the bytes the companion receives, and named profiles of it.
//
// Order (renderer.cpp, after the scene's linear radiance per pixel):
//   1. exposure gain x vignetting (1 - k r^2, r = 1 at the image corner),
//      in linear DN (white paper at ~224 DN for gain 1);
//   2. defocus: a Gaussian of sigma defocus_sigma_px;
//   3. motion blur and rolling shutter: the frame is the mean of N images
//      at sub-frame poses of the camera during the exposure (its actual
//      linear and angular velocity, or for a frame rendered without motion
//      a rotation that smears the image centre by motion_blur_px); row y is
//      exposed readout_s (y / (h - 1) - 1/2) after the frame's reference
//      time, for exposure_s (render_motion.cpp states the geometry);
//   4. shot and read noise: Gaussian, variance read^2 + shot x signal (DN^2);
//   5. tone curve on the linear signal L / 255 (linear; gamma: L^(1/g);
//      srgb: IEC 61966-2-1), the linear signal quantised to 12 bits first
//      (the sensor's ADC) when the curve is not linear;
//   6. 8-bit quantisation (round, saturate);
//   7. JPEG encode and decode at jpeg_quality through OpenCV (0: none).
// Every term is off at 0 (tone: linear). Header-only and without OpenCV, so
// that the scenario loader can hold an Imaging without linking the renderer.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace perch::render {

enum class ToneCurve { kLinear, kGamma, kSrgb };

inline const char* to_string(ToneCurve t) {
  switch (t) {
    case ToneCurve::kLinear:
      return "linear";
    case ToneCurve::kGamma:
      return "gamma";
    case ToneCurve::kSrgb:
      return "srgb";
  }
  return "?";
}

inline std::optional<ToneCurve> tone_curve_of(std::string_view name) {
  if (name == "linear") return ToneCurve::kLinear;
  if (name == "gamma") return ToneCurve::kGamma;
  if (name == "srgb") return ToneCurve::kSrgb;
  return std::nullopt;
}

struct Imaging {
  double exposure = 1.0;          // gain: 1 makes white paper ~224 DN (linear)
  double vignetting = 0.15;       // 1 - k r^2, r = 1 at the image corner
  double defocus_sigma_px = 0.6;  // Gaussian PSF; 0: none
  double exposure_s = 0.0;        // shutter open time; 0: no motion blur
  double readout_s = 0.0;         // rolling shutter, first to last row; 0: global shutter
  // Frames rendered without a camera motion: a smear of this length (px)
  // at the image centre, in direction motion_blur_angle_rad (image x
  // towards y), made by a camera rotation during the exposure; 0: none.
  double motion_blur_px = 0.0;
  double motion_blur_angle_rad = 0.0;
  double noise_sigma_dn = 2.0;  // read noise, DN
  double shot_noise = 0.0;      // shot-noise variance per DN of signal (DN^2 / DN)
  ToneCurve tone = ToneCurve::kLinear;
  double gamma = 2.2;    // for ToneCurve::kGamma
  int jpeg_quality = 0;  // 1..100; 0: no JPEG
};

// The response_gamma a calibration file declares for a camera with this
// chain (companion DetectorConfig): its gamma, 2.2 for sRGB (a 2.2 power
// is within 1.4 % of white of the sRGB curve above 3 % of white, 3.4 %
// below), 1 when linear.
inline double response_gamma_of(const Imaging& m) {
  switch (m.tone) {
    case ToneCurve::kLinear:
      return 1.0;
    case ToneCurve::kGamma:
      return m.gamma;
    case ToneCurve::kSrgb:
      return 2.2;
  }
  return 1.0;
}

// Named profiles (the scenario's camera.profile):
//   legacy          what hil/render did before the chain (linear, no
//                   JPEG, global shutter, no exposure time): Imaging{}
//   c270            the scenarios' default (hil::Scenario::Camera): a
//                   Logitech C270-class webcam: 10 ms exposure, 30 ms
//                   rolling readout, defocus 0.7 px, 2 DN read noise, shot
//                   noise, vignetting 0.25, gamma 2.2, MJPEG quality 80
//                   (1.5 px of motion for frames rendered still)
//   machine-vision  a global-shutter machine-vision camera: 2 ms, linear,
//                   defocus 0.5 px, 1.5 DN, raw 8-bit (no JPEG)
//   harsh           1.2 px defocus, 4 DN, JPEG 60, gamma 2.2, 20 ms
//                   exposure and 30 ms readout (4 px of motion for frames
//                   rendered still)
inline constexpr const char* kDefaultCameraProfile = "c270";  // the scenarios'

inline std::optional<Imaging> camera_profile(std::string_view name) {
  Imaging m;
  if (name == "legacy") return m;
  if (name == "c270") {
    m.exposure = 0.95;
    m.vignetting = 0.25;
    m.defocus_sigma_px = 0.7;
    m.exposure_s = 0.010;
    m.readout_s = 0.030;
    m.motion_blur_px = 1.5;
    m.noise_sigma_dn = 2.0;
    m.shot_noise = 0.02;
    m.tone = ToneCurve::kGamma;
    m.gamma = 2.2;
    m.jpeg_quality = 80;
    return m;
  }
  if (name == "machine-vision") {
    m.exposure = 1.0;
    m.vignetting = 0.10;
    m.defocus_sigma_px = 0.5;
    m.exposure_s = 0.002;
    m.noise_sigma_dn = 1.5;
    m.shot_noise = 0.01;
    return m;
  }
  if (name == "harsh") {
    m.exposure = 0.95;
    m.vignetting = 0.35;
    m.defocus_sigma_px = 1.2;
    m.exposure_s = 0.020;
    m.readout_s = 0.030;
    m.motion_blur_px = 4.0;
    m.noise_sigma_dn = 4.0;
    m.shot_noise = 0.05;
    m.tone = ToneCurve::kGamma;
    m.gamma = 2.2;
    m.jpeg_quality = 60;
    return m;
  }
  return std::nullopt;
}

inline std::vector<std::string> camera_profile_names() {
  return {"legacy", "c270", "machine-vision", "harsh"};
}

}  // namespace perch::render
