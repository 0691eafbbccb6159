// SPDX-License-Identifier: BSD-3-Clause
// perch-pad's coverage and print, and perch-companion detect end to end on
// rendered images (the real programs, run as processes).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "pad_views.hpp"
#include "perch/companion/detector.hpp"
#include "perch/companion/pad_coverage.hpp"
#include "perch/companion/pad_print.hpp"

namespace perch::companion {
namespace {

std::string run(const std::string& cmd, int& status) {
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (pipe && fgets(buf, sizeof buf, pipe))
    out += buf;
  status = pipe ? pclose(pipe) : -1;
  return out;
}

std::string bin(const char* name) {
  const char* dir = std::getenv("PERCH_BIN_DIR");
  return std::string(dir ? dir : "build/bin") + "/" + name;
}

// The paper's requirement: from touchdown to 12 m some tag is whole in view
// and at least 12 px across, for the default camera and mount.
TEST(PadCoverage, DefaultPadIsCoveredFromTouchdownToTwelveMetres) {
  const auto pad = *load_pad(default_pad_path());
  const auto calib = *load_calibration(default_calibration_path());
  const auto mount = default_mount();
  const auto rows = pad_coverage(pad, calib, mount, coverage_heights(mount, 12.0, 1.05), 12.0);
  ASSERT_GT(rows.size(), 50u);
  EXPECT_DOUBLE_EQ(rows.front().camera_height_m, mount.landed_height_m);
  for (const auto& r : rows)
    EXPECT_TRUE(r.covered) << "gap at " << r.camera_height_m << " m";
  // Landed, only the 2.8 cm tag (id 3) is whole in view; at 12 m the 22.4 cm.
  EXPECT_TRUE(rows.front().tags[3].whole_in_view);
  EXPECT_FALSE(rows.front().tags[0].whole_in_view);
  EXPECT_TRUE(rows.back().tags[0].whole_in_view);
  EXPECT_NEAR(rows.back().tags[0].span_px, 811.6 * 0.224 / 12.0, 0.5);

  // A pad of only the big tag leaves touchdown uncovered.
  PadLayout big = pad;
  big.tags.resize(1);
  const auto gaps = pad_coverage(big, calib, mount, {mount.landed_height_m}, 12.0);
  EXPECT_FALSE(gaps[0].covered);
}

TEST(PadPrint, PngIsTrueScaleAndDetectable) {
  const auto pad = *load_pad(default_pad_path());
  auto drawing = draw_pad(pad);
  ASSERT_TRUE(drawing.ok()) << drawing.error();
  const std::string png = std::string(::testing::TempDir()) + "/pad50.png";
  ASSERT_TRUE(write_pad(*drawing, png, 50.0).ok());
  const cv::Mat img = cv::imread(png, cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(img.empty());
  auto det = TagDetector::create(DetectorConfig{}, {0, 1, 2, 3});
  const auto found = det->detect(img);
  ASSERT_EQ(found.size(), 4u);
  for (const auto& d : found) {
    const double side_px = cv::norm(d.corners_px[0] - d.corners_px[1]);
    EXPECT_NEAR(side_px, pad.find(d.id)->side_m * 50.0 / 0.0254, 2.0) << "id " << d.id;
  }
  EXPECT_FALSE(write_pad(*drawing, png + ".svg", 50.0).ok());
  EXPECT_FALSE(write_pad(*drawing, png, 10.0).ok());  // dpi out of range

  const std::string pdf = std::string(::testing::TempDir()) + "/pad.pdf";
  ASSERT_TRUE(write_pad(*drawing, pdf, 0.0).ok());
  std::ifstream in(pdf, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  EXPECT_EQ(text.rfind("%PDF-1.4", 0), 0u);
  EXPECT_NE(text.find("%%EOF"), std::string::npos);
  // Page size in points equals the board at true scale.
  char media[128];
  std::snprintf(media, sizeof media, "/MediaBox [0 0 %.3f",
                (drawing->ymax - drawing->ymin) * 72.0 / 0.0254);
  EXPECT_NE(text.find(media), std::string::npos) << media;
  // xref offsets point at the objects.
  const auto xref = text.rfind("startxref\n");
  const std::size_t at = std::stoul(text.substr(xref + 10));
  EXPECT_EQ(text.compare(at, 4, "xref"), 0);
}

TEST(Programs, PerchPadCheckExitsZeroForTheDefaultPad) {
  int status = 0;
  const std::string out = run(bin("perch-pad") + " check", status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("covered"), std::string::npos);
  EXPECT_EQ(out.find(" NO\n"), std::string::npos) << out;
}

TEST(Programs, PerchCompanionDetectPrintsOneJsonObjectPerFrame) {
  const auto pad = *load_pad(default_pad_path());
  const auto calib = *load_calibration(default_calibration_path());
  const auto mount = default_mount();
  const render::Renderer renderer(calib);
  const std::string dir =
      std::string(::testing::TempDir()) + "/perch_detect_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::mt19937_64 rng(12);
  std::vector<testing::PadView> views;
  for (int i = 0; i < 3; ++i) {
    views.push_back(testing::make_view(pad, calib, mount, 1.0 + i, 0.2, rng));
    cv::imwrite(dir + "/f" + std::to_string(i) + ".png",
                renderer.render(testing::pad_scene(pad), views.back().world_from_camera,
                                render::Imaging{}, i));
  }
  cv::imwrite(dir + "/f3.png", cv::Mat(480, 640, CV_8UC1, cv::Scalar(90)));
  int status = 0;
  const std::string out = run(bin("perch-companion") + " detect --images " + dir, status);
  ASSERT_EQ(status, 0) << out;
  std::istringstream lines(out);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j["frame"], "f" + std::to_string(n) + ".png");
    if (n < 3) {
      ASSERT_TRUE(j["ok"].get<bool>()) << line;
      const Eigen::Vector3d t(j["t_cam_m"][0], j["t_cam_m"][1], j["t_cam_m"][2]);
      EXPECT_LT((t - views[n].landing_point_camera_m).norm(),
                0.01 * views[n].landing_point_camera_m.norm())
          << line;
      EXPECT_GE(j["tags"].size(), 1u);
      EXPECT_LT(j["rms_px"].get<double>(), 1.5);
      EXPECT_TRUE(j["ms"].contains("detect"));
    } else {
      EXPECT_FALSE(j["ok"].get<bool>());
      EXPECT_TRUE(j["t_cam_m"].empty());
    }
    ++n;
  }
  EXPECT_EQ(n, 4);

  // A calibration for another size is refused with a clear message.
  cv::imwrite(dir + "/f0.png", cv::Mat(240, 320, CV_8UC1, cv::Scalar(90)));
  const std::string err = run(bin("perch-companion") + " detect --images " + dir + " 2>&1", status);
  EXPECT_NE(status, 0);
  EXPECT_NE(err.find("calibration is for 640x480 but frames are 320x240"), std::string::npos)
      << err;

  // Without the camera I/O module an image folder is refused, naming the
  // module and where it was looked for; the HIL channel needs no module.
  const std::string no_module =
      run("PERCH_CAMERA_IO=/nonexistent/perch_camera_io.so " + bin("perch-companion") +
              " detect --images " + dir + " 2>&1",
          status);
  EXPECT_NE(status, 0);
  EXPECT_NE(no_module.find("the camera I/O module (perch_camera_io.so, OpenCV imgcodecs + "
                           "videoio) cannot be loaded; tried:\n  /nonexistent/perch_camera_io.so: "
                           "no such file"),
            std::string::npos)
      << no_module;
  std::filesystem::remove_all(dir);
}

// perch-pad's PNG carries its print resolution (pHYs, pixels per metre) and
// decodes to the drawing OpenCV would have written.
TEST(PadPrint, PngSaysItsResolution) {
  const auto pad = *load_pad(default_pad_path());
  auto drawing = draw_pad(pad);
  ASSERT_TRUE(drawing.ok()) << drawing.error();
  const std::string png = std::string(::testing::TempDir()) + "/pad300.png";
  ASSERT_TRUE(write_pad(*drawing, png, 300.0).ok());
  std::ifstream in(png, std::ios::binary);
  std::stringstream whole;
  whole << in.rdbuf();
  const std::string bytes = whole.str();
  const auto at = bytes.find("pHYs");
  ASSERT_NE(at, std::string::npos);
  auto be32 = [&](std::size_t i) {
    return (static_cast<uint32_t>(static_cast<uint8_t>(bytes[i])) << 24) |
           (static_cast<uint32_t>(static_cast<uint8_t>(bytes[i + 1])) << 16) |
           (static_cast<uint32_t>(static_cast<uint8_t>(bytes[i + 2])) << 8) |
           static_cast<uint32_t>(static_cast<uint8_t>(bytes[i + 3]));
  };
  EXPECT_EQ(be32(at + 4), 11811u);  // 300 dpi = 11811 px/m
  EXPECT_EQ(be32(at + 8), 11811u);
  EXPECT_EQ(bytes[at + 12], 1);  // the metre
  const cv::Mat img = cv::imread(png, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(img.type(), CV_8UC1);
  EXPECT_EQ(img.cols, static_cast<int>(std::ceil((drawing->ymax - drawing->ymin) * 300 / 0.0254)));
  EXPECT_FALSE(write_pad(*drawing, "/nonexistent-dir/pad.png", 300.0).ok());
}

// The .parm file for stock ArduCopter follows the mount, the hold and the
// baud; bad values are refused.
TEST(Programs, ArdupilotParamsFollowTheMountAndTheHold) {
  const std::string dir = ::testing::TempDir() + "perch-ap-params";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/mount.yaml") << "rotation_body_from_camera: [0, -1, 0, 1, 0, 0, 0, 0, 1]\n"
                                        "lever_arm_body_m: [0.10, -0.03, 0.08]\n"
                                        "landed_height_m: 0.12\n";
  int status = -1;
  const std::string out = run(bin("perch-companion") + " ardupilot-params --mount " + dir +
                                  "/mount.yaml --latency-hold-ms 120 --baud 115200 --serial-port 1",
                              status);
  EXPECT_EQ(status, 0) << out;
  for (const char* line :
       {"\nSERIAL1_PROTOCOL 2\n", "\nSERIAL1_BAUD 115\n",
        "\nPLND_LAG 0.126\n",  // 120 ms + 72 bytes at 115200 baud
        "\nPLND_CAM_POS_X 0.1\n", "\nPLND_CAM_POS_Y -0.03\n", "\nPLND_CAM_POS_Z 0.08\n",
        "\nPLND_LAND_OFS_X 10\n", "\nPLND_LAND_OFS_Y -3\n", "\nPLND_ORIENT 25\n",
        "\nSR1_EXTRA1 50\n", "\nMAV2_EXTRA1 50\n", "\nMAV2_POSITION 20\n"}) {
    EXPECT_NE(out.find(line), std::string::npos) << line << out;
  }
  // Every line is a comment or NAME VALUE, as MAVProxy's param load reads it.
  std::istringstream lines(out);
  for (std::string l; std::getline(lines, l);) {
    if (l.empty() || l[0] == '#') continue;
    std::istringstream f(l);
    std::string name, value, extra;
    f >> name >> value >> extra;
    EXPECT_TRUE(!name.empty() && name.size() <= 16 && !value.empty() && extra.empty()) << l;
    EXPECT_NO_THROW(std::stod(value)) << l;
  }
  run(bin("perch-companion") + " ardupilot-params --latency-hold-ms 300 2>/dev/null", status);
  EXPECT_NE(status, 0);
  run(bin("perch-companion") + " ardupilot-params --mount /nonexistent 2>/dev/null", status);
  EXPECT_NE(status, 0);
}

}  // namespace
}  // namespace perch::companion
