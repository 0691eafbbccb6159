// SPDX-License-Identifier: BSD-3-Clause
// perch-companion doctor: on the vehicle, before a flight, checks each thing
// a precision landing needs and prints one PASS/FAIL/SKIP line per check
// (SKIP: a check that cannot run because one it needs failed). Exit 0 when
// nothing failed, 1 otherwise, 2 for bad options, 5 when --signing-key /
// --accept-unsigned cannot be used (as run and mission).
//
//   files    calibration, mount, pad (valid), pad print (the PDF that
//            perch-pad render writes is at true scale and fits the paper),
//            pad coverage (a whole tag in view at every height from the
//            lowest it is seen from up to 5 m)
//   camera   opens at --width x --height and --rate-hz, delivers frames of
//            that size at >= 90 % of that rate; the calibration fits the
//            delivered size (as run and mission will fit it)
//   link     the serial device opens; the flight controller's HEARTBEAT
//            arrives and its system id is --system-id; TIMESYNC converges
//            (the offset comes from TIMESYNC replies, not the fallback);
//            ATTITUDE arrives at >= --min-attitude-hz; with --signing-key,
//            the flight controller's frames are signed with that key
//            (fc signing: verified frames from it, else why not: another
//            key, unsigned, old timestamps); without one, FAIL if the
//            flight controller signs (it would refuse this companion's
//            unsigned frames), no line if it does not
//   logs     the log folder exists, is writable and has --min-free-mb free
//
// The link is driven by the same LinkCore as run (HEARTBEAT and TIMESYNC
// out), so the flight controller sees a normal companion; its checks are in
// doctor_link.cpp, the report and options they share in doctor_report.hpp.
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "doctor_report.hpp"
#include "perch/companion/capture_thread.hpp"
#include "perch/companion/frame_source.hpp"
#include "perch/companion/pad_coverage.hpp"
#include "perch/companion/pad_print.hpp"
#include "signing_option.hpp"

namespace perch::companion {

namespace {

using doctor::fixed;
using doctor::Options;
using doctor::Outcome;
using doctor::Report;

bool known_paper(const std::string& p);

Expected<Options> read_options(const cli::Args& a) {
  Options o;
  o.serial = a.get("serial");
  o.camera = a.get("camera");
  o.log_dir = a.get("log-dir", "/var/log/perch");
  o.paper = a.get("paper", "A2");
  struct Num {
    const char* key;
    double* out;
    double lo, hi;
  };
  double baud = o.baud, width = o.width_px, height = o.height_px, sysid = o.system_id;
  for (const Num& n : {Num{"baud", &baud, 1200, 4e6}, Num{"width", &width, 16, 16384},
                       Num{"height", &height, 16, 16384}, Num{"rate-hz", &o.rate_hz, 1, 1000},
                       Num{"system-id", &sysid, 1, 255}, Num{"min-free-mb", &o.min_free_mb, 0, 1e7},
                       Num{"min-attitude-hz", &o.min_attitude_hz, 0, 1000},
                       Num{"listen-s", &o.listen_s, 0.5, 60}, Num{"camera-s", &o.camera_s, 0.5, 60},
                       Num{"camera-offset-us", &o.camera_offset_us, -1e6, 1e6},
                       Num{"latency-hold-ms", &o.latency_hold_ms, 0,
                           static_cast<double>(kMaxHoldLatencyUs / 1000)}}) {
    auto v = a.number(n.key, *n.out);
    if (!v) return make_error(v.error());
    if (!(*v >= n.lo && *v <= n.hi)) {
      return make_error(std::string("--") + n.key + " must be in [" + fixed(n.lo, 1) + ", " +
                        fixed(n.hi, 1) + "]");
    }
    *n.out = *v;
  }
  o.baud = static_cast<int>(baud);
  o.width_px = static_cast<int>(width);
  o.height_px = static_cast<int>(height);
  o.system_id = static_cast<int>(sysid);
  if (!known_paper(o.paper))
    return make_error("--paper must be A4, A3, A2, A1, A0, letter or tabloid");
  return o;
}

// Paper size in metres (portrait) and the margin a printer needs.
Eigen::Vector2d paper_m(const std::string& paper) {
  if (paper == "A4") return {0.210, 0.297};
  if (paper == "A3") return {0.297, 0.420};
  if (paper == "A1") return {0.594, 0.841};
  if (paper == "A0") return {0.841, 1.189};
  if (paper == "letter") return {0.2159, 0.2794};
  if (paper == "tabloid") return {0.2794, 0.4318};
  return {0.420, 0.594};  // A2
}

bool known_paper(const std::string& p) {
  for (const char* k : {"A4", "A3", "A2", "A1", "A0", "letter", "tabloid"}) {
    if (p == k) return true;
  }
  return false;
}
constexpr double kPrinterMarginM = 0.005;

// The pad as perch-pad render writes it: a PDF at true scale, which must
// fit the paper at 100 %.
void check_pad_print(const PadLayout& pad, const Options& o, Report& report) {
  auto drawing = draw_pad(pad);
  if (!drawing) return report.fail("pad print", drawing.error());
  char dir_template[] = "/tmp/perch-doctor-XXXXXX";
  const char* dir = ::mkdtemp(dir_template);
  if (dir == nullptr) return report.fail("pad print", "cannot make a temporary folder in /tmp");
  const std::string pdf = std::string(dir) + "/pad.pdf";
  auto written = write_pad(*drawing, pdf, 300);
  std::ifstream in(pdf, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove_all(dir);
  if (!written) return report.fail("pad print", written.error());
  double w_pt = 0, h_pt = 0;
  const std::string s = text.str();
  const auto at = s.find("/MediaBox [0 0 ");
  if (at == std::string::npos ||
      std::sscanf(s.c_str() + at, "/MediaBox [0 0 %lf %lf", &w_pt, &h_pt) != 2) {
    return report.fail("pad print", "the rendered PDF has no page size");
  }
  const double board_w_m = drawing->ymax - drawing->ymin;
  const double w_m = w_pt * 0.0254 / 72.0, h_m = h_pt * 0.0254 / 72.0;
  if (std::abs(w_m - board_w_m) > 0.0005) {
    return report.fail("pad print", "PDF width " + fixed(w_m * 1000, 1) + " mm is not the pad's " +
                                        fixed(board_w_m * 1000, 1) + " mm (not at true scale)");
  }
  const Eigen::Vector2d p = paper_m(o.paper).array() - 2 * kPrinterMarginM;
  const bool fits = (w_m <= p.x() && h_m <= p.y()) || (w_m <= p.y() && h_m <= p.x());
  const std::string size = fixed(w_m * 1000, 0) + " x " + fixed(h_m * 1000, 0) + " mm";
  if (!fits) {
    return report.fail("pad print", size + " does not fit " + o.paper +
                                        " with 5 mm margins: print on a larger sheet (--paper) or "
                                        "tile it");
  }
  report.pass("pad print", size + " at true scale, fits " + o.paper + " (perch-pad render --pad " +
                               pad.source + " -o pad.pdf, print at 100 %)");
}

// From which heights a whole tag of >= 12 px is in view of a level vehicle
// over the landing point. Below the lowest the descent flies on the
// estimate alone (the firmware keeps it; the HIL lands within centimetres
// that way); a pad that no tag covers at some height between the lowest
// covered one and 5 m leaves a blind band in the approach, and a pad seen
// from no height cannot be found at all: both fail.
void check_coverage(const PadLayout& pad, const Calibration& calib, const CameraMount& mount,
                    Report& report) {
  constexpr double kApproachM = 5.0;
  const auto rows = pad_coverage(pad, calib, mount, coverage_heights(mount, 10.0), 12.0);
  const CoverageRow* lowest = nullptr;
  for (const auto& r : rows) {
    if (r.covered) {
      lowest = &r;
      break;
    }
  }
  if (lowest == nullptr) {
    return report.fail("pad coverage",
                       "no whole tag of >= 12 px in view from any height up to 10 m");
  }
  for (const auto& r : rows) {
    if (r.camera_height_m > lowest->camera_height_m && r.camera_height_m <= kApproachM &&
        !r.covered) {
      return report.fail("pad coverage", "no whole tag of >= 12 px in view at " +
                                             fixed(r.camera_height_m, 2) + " m (seen from " +
                                             fixed(lowest->camera_height_m, 2) +
                                             " m): a blind band in the approach");
    }
  }
  double top = lowest->camera_height_m;
  for (const auto& r : rows) {
    if (r.camera_height_m >= lowest->camera_height_m && !r.covered) break;
    top = r.camera_height_m;
  }
  report.pass("pad coverage", "a whole tag in view from " + fixed(lowest->camera_height_m, 2) +
                                  " m to " + fixed(top, 1) + " m above the pad (blind below)");
}

struct CameraResult {
  bool ok = false;
  int width_px = 0, height_px = 0;
};

CameraResult check_camera(const Options& o, Report& report) {
  CameraResult r;
  if (o.camera.empty()) {
    report.fail("camera", "no camera given (--camera or camera.source)");
    return r;
  }
  SourceOptions so;
  so.width_px = o.width_px;
  so.height_px = o.height_px;
  so.fps = o.rate_hz;
  auto source = open_source(o.camera, so);
  if (!source) {
    report.fail("camera", source.error());
    return r;
  }
  const std::string what = source.value()->describe();
  CaptureThread capture(std::move(source.value()), monotonic_us,
                        static_cast<int64_t>(o.camera_offset_us));
  capture.start();
  auto first = capture.take_newest(5000);
  if (!first) {
    const CaptureStats st = capture.stats();
    capture.stop();
    report.fail("camera", what + ": opened but no frame within 5 s" +
                              (st.last_error.empty() ? "" : " (" + st.last_error + ")"));
    return r;
  }
  const int64_t t0 = monotonic_us();
  const long n0 = capture.stats().grabbed;
  const int64_t span_us = static_cast<int64_t>(o.camera_s * 1e6);
  while (monotonic_us() - t0 < span_us && !capture.stats().ended) {
    (void)capture.take_newest(50);
  }
  const double rate_hz = (capture.stats().grabbed - n0) / ((monotonic_us() - t0) * 1e-6);
  capture.stop();
  r.width_px = first->gray.cols;
  r.height_px = first->gray.rows;
  report.pass("camera", what + " delivers frames");
  const std::string size = std::to_string(r.width_px) + "x" + std::to_string(r.height_px);
  if (r.width_px != o.width_px || r.height_px != o.height_px) {
    report.fail("camera size", size + ", configured " + std::to_string(o.width_px) + "x" +
                                   std::to_string(o.height_px));
  } else {
    report.pass("camera size", size);
  }
  if (rate_hz < 0.9 * o.rate_hz) {
    report.fail("camera rate", fixed(rate_hz, 1) + " Hz, configured " + fixed(o.rate_hz, 1) +
                                   " Hz (needs >= 90 %)");
  } else {
    report.pass("camera rate", fixed(rate_hz, 1) + " Hz (configured " + fixed(o.rate_hz, 1) + ")");
  }
  r.ok = true;
  return r;
}

void check_logs(const Options& o, Report& report) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(o.log_dir, ec)) {
    return report.fail("log folder", o.log_dir + ": no such folder");
  }
  const std::string probe = o.log_dir + "/.perch-doctor-" + std::to_string(::getpid());
  {
    std::ofstream f(probe);
    f << "probe\n";
    if (!f.good()) return report.fail("log folder", o.log_dir + ": not writable by this user");
  }
  fs::remove(probe, ec);
  struct statvfs st {};
  if (::statvfs(o.log_dir.c_str(), &st) != 0) {
    return report.fail("log folder", o.log_dir + ": cannot read free space");
  }
  const double free_mb = static_cast<double>(st.f_bavail) * st.f_frsize / 1e6;
  if (free_mb < o.min_free_mb) {
    return report.fail("log folder", o.log_dir + ": " + fixed(free_mb, 0) + " MB free, needs " +
                                         fixed(o.min_free_mb, 0) + " MB");
  }
  report.pass("log folder", o.log_dir + ": writable, " + fixed(free_mb, 0) + " MB free");
}

}  // namespace

int doctor_command(int argc, char** argv) {
  auto values = kVisionValues;
  values.insert({"serial", "baud", "camera", "width", "height", "rate-hz", "log-dir", "system-id",
                 "min-free-mb", "min-attitude-hz", "paper", "listen-s", "camera-s",
                 "latency-hold-ms", "camera-offset-us"});
  values.insert(kSigningValues.begin(), kSigningValues.end());
  auto args = cli::parse(argc, argv, 2, values, kVisionFlags);
  if (!args) {
    std::cerr << "perch-companion doctor: " << args.error() << "\n";
    return 2;
  }
  auto opt = read_options(*args);
  if (!opt) {
    std::cerr << "perch-companion doctor: " << opt.error() << "\n";
    return 2;
  }
  auto signing = signing_from_args(
      *args, [](const std::string& w) { std::cerr << "perch-companion doctor: " << w << "\n"; });
  if (!signing) {
    std::cerr << "perch-companion doctor: " << signing.error() << "\n";
    return kExitBadSigningKey;
  }
  opt->signing = *signing;
  Report report;
  auto calib = load_calibration(args->get("calib", default_calibration_path()));
  auto pad = load_pad(args->get("pad", default_pad_path()));
  auto mount =
      args->has("mount") ? load_mount(args->get("mount")) : Expected<CameraMount>(default_mount());
  calib ? report.pass("calibration", calib->source + ": " + std::to_string(calib->width_px) + "x" +
                                         std::to_string(calib->height_px) + ", fx " +
                                         fixed(calib->fx_px, 1) + " px")
        : report.fail("calibration", calib.error());
  if (mount) opt->lever_arm_body_m = mount->lever_arm_body_m;
  mount ? report.pass("mount", mount->source + ": landed camera height " +
                                   fixed(mount->landed_height_m, 2) + " m")
        : report.fail("mount", mount.error());
  pad ? report.pass("pad", pad->source + ": " + pad->name + ", " +
                               std::to_string(pad->tags.size()) + " tags (" + pad->family.name +
                               ")")
      : report.fail("pad", pad.error());
  if (pad) {
    check_pad_print(*pad, *opt, report);
  } else {
    report.skip("pad print", "needs a valid pad file");
  }

  const CameraResult cam = check_camera(*opt, report);
  if (!cam.ok) {
    report.skip("camera size", "needs camera frames");
    report.skip("camera rate", "needs camera frames");
  }
  const int w = cam.ok ? cam.width_px : opt->width_px;
  const int h = cam.ok ? cam.height_px : opt->height_px;
  const std::string of = cam.ok ? " (the camera's frames)" : " (configured; no camera frames)";
  if (calib) {
    auto fitted = fit_calibration(
        *calib, w, h, args->has("scale-calib") ? SizePolicy::kScale : SizePolicy::kRefuse);
    fitted ? report.pass("calibration size", std::to_string(w) + "x" + std::to_string(h) + of)
           : report.fail("calibration size", fitted.error() + of);
    if (fitted && pad && mount) {
      check_coverage(*pad, *fitted, *mount, report);
    } else {
      report.skip("pad coverage", "needs a calibration of the frame size, a pad and a mount");
    }
  } else {
    report.skip("calibration size", "needs a valid calibration file");
    report.skip("pad coverage", "needs a valid calibration file");
  }
  doctor::check_link(*opt, report);
  check_logs(*opt, report);
  const int failed = report.failures();
  const int total = report.count(Outcome::kPass) + failed + report.count(Outcome::kSkip);
  if (failed == 0) {
    std::printf("doctor: ready, all %d checks pass\n", total);
  } else {
    std::printf("doctor: NOT READY, %d of %d checks fail (%d skipped)\n", failed, total,
                report.count(Outcome::kSkip));
  }
  return failed == 0 ? 0 : 1;
}

}  // namespace perch::companion
