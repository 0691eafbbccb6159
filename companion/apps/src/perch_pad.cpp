// SPDX-License-Identifier: BSD-3-Clause
// perch-pad: check a pad's coverage for a camera, or render it for printing.
//
//   perch-pad check  [--pad P] [--calib C] [--mount M] [--max-height-m 12] [--min-tag-px 12]
//   perch-pad render [--pad P] [--dpi 300] -o pad.png|pad.pdf
//
// check prints, for heights from touchdown to the limit, which tags are
// wholly in view and how many pixels each spans, and exits 1 if some height
// up to --max-height-m has no usable tag.
#include <cstdio>
#include <iostream>

#include "args.hpp"
#include "perch/companion/pad_coverage.hpp"
#include "perch/companion/pad_print.hpp"

using namespace perch::companion;

namespace {

// Asked for (--help), the usage goes to stdout with status 0; otherwise it
// is an error (stderr, status 2).
int usage(bool asked = false) {
  (asked ? std::cout : std::cerr)
      << "usage: perch-pad check [--pad P] [--calib C] [--mount M] [--max-height-m H]"
         " [--min-tag-px N]\n"
         "       perch-pad render [--pad P] [--dpi 300] -o pad.png|pad.pdf\n";
  return asked ? 0 : 2;
}

int fail(const std::string& message) {
  std::cerr << "perch-pad: " << message << "\n";
  return 2;
}

int check(const cli::Args& args) {
  auto pad = load_pad(args.get("pad", default_pad_path()));
  if (!pad) return fail(pad.error());
  auto calib = load_calibration(args.get("calib", default_calibration_path()));
  if (!calib) return fail(calib.error());
  auto mount =
      args.has("mount") ? load_mount(args.get("mount")) : Expected<CameraMount>(default_mount());
  if (!mount) return fail(mount.error());
  auto max_h = args.number("max-height-m", 12.0);
  auto min_px = args.number("min-tag-px", 12.0);
  if (!max_h) return fail(max_h.error());
  if (!min_px) return fail(min_px.error());

  // Beyond the required height, continue to the detection limit.
  double limit = *max_h;
  for (double h = *max_h;; h *= 1.1) {
    const auto row = pad_coverage(*pad, *calib, *mount, {h}, *min_px);
    if (!row[0].covered || h > 200.0) break;
    limit = h;
  }
  const auto rows = pad_coverage(*pad, *calib, *mount, coverage_heights(*mount, limit), *min_px);
  std::printf("# pad %s, camera %dx%d fx %.1f px, lever arm (%.3f, %.3f, %.3f) m\n",
              pad->source.c_str(), calib->width_px, calib->height_px, calib->fx_px,
              mount->lever_arm_body_m.x(), mount->lever_arm_body_m.y(),
              mount->lever_arm_body_m.z());
  std::printf(
      "# n = f s / d pixels per tag side (Eq. 1, d = distance to the tag); '*' = whole in view and "
      "n >= %.0f\n",
      *min_px);
  std::printf("%9s", "height_m");
  for (const auto& t : pad->tags)
    std::printf("  id%-3d%5.1fcm", t.id, t.side_m * 100.0);
  std::printf("  covered\n");
  bool ok = true;
  for (const auto& r : rows) {
    std::printf("%9.3f", r.camera_height_m);
    for (const auto& t : r.tags) {
      const bool usable = t.whole_in_view && t.span_px >= *min_px;
      std::printf("  %9.1f%s%s", t.span_px, t.whole_in_view ? " " : "~", usable ? "*" : " ");
    }
    std::printf("  %s\n", r.covered ? "yes" : "NO");
    if (!r.covered && r.camera_height_m <= *max_h) ok = false;
  }
  std::printf("# '~' = not wholly in view. Detection limit ~ %.1f m.\n", limit);
  if (!ok) std::cerr << "perch-pad: some heights up to " << *max_h << " m have no usable tag\n";
  return ok ? 0 : 1;
}

int render(const cli::Args& args) {
  auto pad = load_pad(args.get("pad", default_pad_path()));
  if (!pad) return fail(pad.error());
  auto dpi = args.number("dpi", 300.0);
  if (!dpi) return fail(dpi.error());
  const std::string out = args.get("o");
  if (out.empty()) return fail("render needs -o pad.png or -o pad.pdf");
  auto drawing = draw_pad(*pad);
  if (!drawing) return fail(drawing.error());
  auto written = write_pad(*drawing, out, *dpi);
  if (!written) return fail(written.error());
  std::cerr << "perch-pad: wrote " << out << " (" << (drawing->ymax - drawing->ymin) * 100.0
            << " x " << (drawing->xmax - drawing->xmin) * 100.0 << " cm board)\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h") return usage(true);
  // "-o" is accepted as the usual spelling of --o.
  std::vector<char*> rewritten(argv, argv + argc);
  std::string long_o = "--o";
  for (auto& a : rewritten) {
    if (std::string(a) == "-o") a = long_o.data();
  }
  auto args = cli::parse(argc, rewritten.data(), 2,
                         {"pad", "calib", "mount", "max-height-m", "min-tag-px", "dpi", "o"}, {});
  if (!args) return fail(args.error());
  if (cmd == "check") return check(*args);
  if (cmd == "render") return render(*args);
  return usage();
}
