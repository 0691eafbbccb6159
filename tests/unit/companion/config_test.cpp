// SPDX-License-Identifier: BSD-3-Clause
// Calibration dialects, size policy, pad and mount validation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <type_traits>

#include "perch/companion/calibration.hpp"
#include "perch/companion/mount.hpp"
#include "perch/companion/pad.hpp"
#include "perch/util/expected.hpp"

namespace perch::companion {
namespace {

std::string data(const char* name) {
  return std::string(PERCH_COMPANION_DATA_DIR) + "/" + name;
}

TEST(Calibration, BothDialectsGiveIdenticalIntrinsics) {
  auto cv_calib = load_calibration(data("c270_640x480.yaml"));
  auto ros_calib = load_calibration(data("c270_640x480_ost.yaml"));
  ASSERT_TRUE(cv_calib.ok()) << cv_calib.error();
  ASSERT_TRUE(ros_calib.ok()) << ros_calib.error();
  EXPECT_EQ(cv_calib->dialect, CalibrationDialect::kOpenCv);
  EXPECT_EQ(ros_calib->dialect, CalibrationDialect::kRos);
  EXPECT_EQ(cv_calib->width_px, 640);
  EXPECT_EQ(cv_calib->height_px, 480);
  EXPECT_EQ(cv_calib->width_px, ros_calib->width_px);
  EXPECT_EQ(cv_calib->height_px, ros_calib->height_px);
  EXPECT_EQ(cv_calib->fx_px, ros_calib->fx_px);
  EXPECT_EQ(cv_calib->fy_px, ros_calib->fy_px);
  EXPECT_EQ(cv_calib->cx_px, ros_calib->cx_px);
  EXPECT_EQ(cv_calib->cy_px, ros_calib->cy_px);
  EXPECT_EQ(cv_calib->distortion, ros_calib->distortion);
  EXPECT_NEAR(cv_calib->fx_px, 810.0, 20.0);
}

TEST(Calibration, ResponseGammaIsOptionalInEitherDialectAndChecked) {
  const std::string base =
      "image_width: 640\nimage_height: 480\n"
      "camera_matrix: {rows: 3, cols: 3, data: [800, 0, 320, 0, 800, 240, 0, 0, 1]}\n"
      "distortion_coefficients: {rows: 1, cols: 5, data: [0, 0, 0, 0, 0]}\n";
  auto linear = parse_calibration(base, "cam.yaml");
  ASSERT_TRUE(linear.ok()) << linear.error();
  EXPECT_EQ(linear->response_gamma, 1.0);  // absent: a linear camera
  auto webcam = parse_calibration(base + "response_gamma: 2.2\n", "cam.yaml");
  ASSERT_TRUE(webcam.ok()) << webcam.error();
  EXPECT_DOUBLE_EQ(webcam->response_gamma, 2.2);
  auto ros = parse_calibration(base + "distortion_model: plumb_bob\nresponse_gamma: 1.8\n",
                               "ost.yaml");
  ASSERT_TRUE(ros.ok()) << ros.error();
  EXPECT_DOUBLE_EQ(ros->response_gamma, 1.8);
  auto bad = parse_calibration(base + "response_gamma: 22\n", "cam.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("cam.yaml:5"), std::string::npos) << bad.error();
  EXPECT_NE(bad.error().find("response_gamma"), std::string::npos) << bad.error();
}

TEST(Calibration, ErrorsNameFileLineAndKey) {
  const std::string missing_k =
      "image_width: 640\nimage_height: 480\ndistortion_coefficients: {rows: 1, cols: 5, data: "
      "[0,0,0,0,0]}\n";
  auto a = parse_calibration(missing_k, "cam.yaml");
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().find("cam.yaml:1"), std::string::npos) << a.error();
  EXPECT_NE(a.error().find("camera_matrix"), std::string::npos) << a.error();

  const std::string bad_rows =
      "image_width: 640\nimage_height: 480\ncamera_matrix:\n  rows: 3\n  cols: 3\n  data: [1, 2]\n"
      "distortion_coefficients: {rows: 1, cols: 5, data: [0,0,0,0,0]}\n";
  auto b = parse_calibration(bad_rows, "cam.yaml");
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().find("cam.yaml:4: camera_matrix"), std::string::npos) << b.error();
  EXPECT_NE(b.error().find("data has 2 values"), std::string::npos) << b.error();

  const std::string bad_model =
      "image_width: 640\nimage_height: 480\ndistortion_model: equidistant\n";
  auto c = parse_calibration(bad_model, "ost.yaml");
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().find("ost.yaml:3"), std::string::npos) << c.error();
  EXPECT_NE(c.error().find("equidistant"), std::string::npos) << c.error();

  auto d = load_calibration("/nonexistent/cal.yaml");
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().find("/nonexistent/cal.yaml: cannot open"), std::string::npos);

  auto e = parse_calibration("image_width: [\n", "broken.yaml");
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().find("broken.yaml:"), std::string::npos) << e.error();
}

TEST(Calibration, SizeMismatchIsScaledOrRefused) {
  auto c = load_calibration(default_calibration_path());
  ASSERT_TRUE(c.ok());
  auto same = fit_calibration(*c, 640, 480, SizePolicy::kRefuse);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same->fx_px, c->fx_px);

  auto refused = fit_calibration(*c, 1280, 960, SizePolicy::kRefuse);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().find("640x480 but frames are 1280x960"), std::string::npos)
      << refused.error();

  auto scaled = fit_calibration(*c, 1280, 960, SizePolicy::kScale);
  ASSERT_TRUE(scaled.ok()) << scaled.error();
  EXPECT_DOUBLE_EQ(scaled->fx_px, 2.0 * c->fx_px);
  EXPECT_DOUBLE_EQ(scaled->cx_px, 2.0 * c->cx_px + 0.5);
  EXPECT_EQ(scaled->distortion, c->distortion);

  auto cropped = fit_calibration(*c, 1280, 720, SizePolicy::kScale);
  ASSERT_FALSE(cropped.ok());
  EXPECT_NE(cropped.error().find("aspect ratio"), std::string::npos) << cropped.error();
}

TEST(Pad, DefaultPadIsThePapers) {
  auto pad = load_pad(default_pad_path());
  ASSERT_TRUE(pad.ok()) << pad.error();
  EXPECT_EQ(pad->family.name, "tag36h11");
  ASSERT_EQ(pad->tags.size(), 4u);
  std::vector<double> sides;
  for (const auto& t : pad->tags)
    sides.push_back(t.side_m);
  EXPECT_EQ(sides, (std::vector<double>{0.224, 0.112, 0.056, 0.028}));
  // The smallest tag sits where the optical axis meets the pad when landed.
  const CameraMount mount = default_mount();
  const PadTag* smallest = pad->find(3);
  ASSERT_NE(smallest, nullptr);
  EXPECT_NEAR(smallest->centre_pad_m.x(), mount.lever_arm_body_m.x(), 1e-9);
  EXPECT_NEAR(smallest->centre_pad_m.y(), mount.lever_arm_body_m.y(), 1e-9);
}

const char* kPadHead = "family: tag36h11\ntags:\n";

TEST(Pad, ValidationNamesTheTag) {
  auto dup = parse_pad(std::string(kPadHead) +
                           "  - {id: 4, side_m: 0.1, centre_m: [0, 0]}\n"
                           "  - {id: 4, side_m: 0.1, centre_m: [1, 0]}\n",
                       "p.yaml");
  ASSERT_FALSE(dup.ok());
  EXPECT_NE(dup.error().find("tag 1 (id 4): duplicate id"), std::string::npos) << dup.error();

  auto overlap = parse_pad(std::string(kPadHead) +
                               "  - {id: 1, side_m: 0.1, centre_m: [0, 0]}\n"
                               "  - {id: 2, side_m: 0.1, centre_m: [0.12, 0.02], yaw_deg: 30}\n",
                           "p.yaml");
  ASSERT_FALSE(overlap.ok());
  EXPECT_NE(overlap.error().find("(id 2): overlaps tag id 1"), std::string::npos)
      << overlap.error();

  // Outer squares of 0.125 m exactly touching: allowed.
  auto touching = parse_pad(std::string(kPadHead) +
                                "  - {id: 1, side_m: 0.1, centre_m: [0, 0]}\n"
                                "  - {id: 2, side_m: 0.1, centre_m: [0.125, 0]}\n",
                            "p.yaml");
  EXPECT_TRUE(touching.ok()) << touching.error();

  auto negative =
      parse_pad(std::string(kPadHead) + "  - {id: 7, side_m: -0.1, centre_m: [0, 0]}\n", "p.yaml");
  ASSERT_FALSE(negative.ok());
  EXPECT_NE(negative.error().find("p.yaml:3: tags[0].side_m: must be > 0 and <= 10 m, got -0.1"),
            std::string::npos)
      << negative.error();

  auto range =
      parse_pad(std::string(kPadHead) + "  - {id: 587, side_m: 0.1, centre_m: [0, 0]}\n", "p.yaml");
  ASSERT_FALSE(range.ok());
  EXPECT_NE(range.error().find("tags[0].id: must be within [0, 586], got 587"), std::string::npos)
      << range.error();

  auto no_side = parse_pad(std::string(kPadHead) + "  - {id: 3, centre_m: [0, 0]}\n", "p.yaml");
  ASSERT_FALSE(no_side.ok());
  EXPECT_NE(no_side.error().find("p.yaml:3: tags[0].side_m: required key missing"),
            std::string::npos)
      << no_side.error();

  auto family = parse_pad("family: aruco\ntags: []\n", "p.yaml");
  ASSERT_FALSE(family.ok());
  EXPECT_NE(family.error().find("p.yaml:1: family: unknown tag family 'aruco'"), std::string::npos)
      << family.error();
}

TEST(Pad, CornersFollowYawAndBitmapAxes) {
  PadTag t;
  t.side_m = 0.2;
  t.centre_pad_m = {1.0, 2.0};
  // Yaw 0: bitmap right is pad +y, bitmap down is pad -x.
  const auto c0 = tag_corners_pad_m(t, t.side_m);
  EXPECT_TRUE(c0[0].isApprox(Eigen::Vector3d(0.9, 1.9, 0)));  // bottom-left
  EXPECT_TRUE(c0[2].isApprox(Eigen::Vector3d(1.1, 2.1, 0)));  // top-right
  t.yaw_rad = M_PI / 2;
  const auto c1 = tag_corners_pad_m(t, t.side_m);
  EXPECT_TRUE(c1[0].isApprox(Eigen::Vector3d(1.1, 1.9, 0)));
}

// format_mount writes what parse_mount reads back bit for bit (a tilted
// camera with an odd lever arm, so no value is a round number).
TEST(Mount, FormatReadsBackExactly) {
  CameraMount m = default_mount();
  m.rotation_body_from_camera =
      m.rotation_body_from_camera * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).matrix();
  m.lever_arm_body_m = {0.0612345678901, -0.01 / 3.0, 0.092};
  m.landed_height_m = 0.1 + 1e-12;
  const std::string text = format_mount(m, "a test mount");
  EXPECT_EQ(text.rfind("# a test mount\n", 0), 0u) << text;
  auto back = parse_mount(text, "formatted");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->rotation_body_from_camera, m.rotation_body_from_camera);
  EXPECT_EQ(back->lever_arm_body_m, m.lever_arm_body_m);
  EXPECT_EQ(back->landed_height_m, m.landed_height_m);
}

TEST(Mount, DefaultFileMatchesDesignConvention) {
  auto m = load_mount(default_mount_path());
  ASSERT_TRUE(m.ok()) << m.error();
  const Eigen::Matrix3d& r = m->rotation_body_from_camera;
  EXPECT_TRUE((r * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));  // cam x = body y
  EXPECT_TRUE(
      (r * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitX()));  // cam y = -body x
  EXPECT_TRUE((r * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(r.isApprox(default_mount().rotation_body_from_camera));
  EXPECT_TRUE(m->lever_arm_body_m.isApprox(default_mount().lever_arm_body_m));

  auto bad = parse_mount(
      "rotation_body_from_camera: [1, 0, 0, 0, 1, 0, 0, 0, -1]\nlever_arm_body_m: [0, 0, "
      "0]\nlanded_height_m: 0.1\n",
      "m.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("m.yaml:1: rotation_body_from_camera: not a rotation"),
            std::string::npos)
      << bad.error();
}

// The cases of issue 16: non-finite or absurd numbers, duplicate and
// unknown keys, and input too large, each refused with file:line: key.
const char* kRosCalib =
    "image_width: 640\nimage_height: 480\ncamera_name: c\n"
    "camera_matrix: {rows: 3, cols: 3, data: [FX, 0, 320, 0, 800, 240, 0, 0, 1]}\n"
    "distortion_model: plumb_bob\n"
    "distortion_coefficients: {rows: 1, cols: 5, data: [0, 0, 0, 0, 0]}\n";

std::string with(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

TEST(Calibration, InfiniteOrAbsurdFocalLengthIsRefused) {
  ASSERT_TRUE(parse_calibration(with(kRosCalib, "FX", "800"), "c.yaml").ok());
  auto inf = parse_calibration(with(kRosCalib, "FX", ".inf"), "c.yaml");
  ASSERT_FALSE(inf.ok());
  EXPECT_NE(inf.error().find("c.yaml:4: camera_matrix.data[0]: must be finite, got .inf"),
            std::string::npos)
      << inf.error();
  auto nan = parse_calibration(with(kRosCalib, "FX", ".nan"), "c.yaml");
  ASSERT_FALSE(nan.ok());
  EXPECT_NE(nan.error().find("camera_matrix.data[0]: must be finite"), std::string::npos);
  auto huge = parse_calibration(with(kRosCalib, "FX", "1e300"), "c.yaml");
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.error().find("camera_matrix.data[0]: must be within"), std::string::npos)
      << huge.error();
}

TEST(Calibration, UnknownAndDuplicateKeysAreRefusedInBothDialects) {
  auto typo = parse_calibration(with(kRosCalib, "FX", "800") + "distortion_modle: x\n", "c.yaml");
  ASSERT_FALSE(typo.ok());
  EXPECT_NE(typo.error().find(
                "c.yaml:7: distortion_modle: unknown key (did you mean 'distortion_model'?)"),
            std::string::npos)
      << typo.error();
  auto dup = parse_calibration(with(kRosCalib, "FX", "800") + "image_width: 1280\n", "c.yaml");
  ASSERT_FALSE(dup.ok());
  EXPECT_NE(dup.error().find("c.yaml:7: image_width: duplicate key"), std::string::npos)
      << dup.error();
  // OpenCV dialect: the sample's extra keys are known, a typo is not.
  auto cv = load_calibration(data("c270_640x480.yaml"));
  ASSERT_TRUE(cv.ok()) << cv.error();
  auto cv_typo = parse_calibration(
      "%YAML:1.0\nimage_width: 640\nimage_height: 480\nimage_heigth: 480\n"
      "camera_matrix: !!opencv-matrix {rows: 3, cols: 3, dt: d, data: [800, 0, 320, 0, 800, "
      "240, 0, 0, 1]}\n"
      "distortion_coefficients: !!opencv-matrix {rows: 1, cols: 5, dt: d, data: [0,0,0,0,0]}\n",
      "cv.yaml");
  ASSERT_FALSE(cv_typo.ok());
  EXPECT_NE(cv_typo.error().find("cv.yaml:4: image_heigth: unknown key (did you mean "
                                 "'image_height'?)"),
            std::string::npos)
      << cv_typo.error();
}

TEST(Pad, AbsurdSideUnknownAndDuplicateKeysAreRefused) {
  auto huge = parse_pad("family: tag36h11\ntags:\n  - {id: 1, side_m: 1e300, centre_m: [0, 0]}\n",
                        "p.yaml");
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.error().find("p.yaml:3: tags[0].side_m: must be > 0 and <= 10 m, got 1e+300"),
            std::string::npos)
      << huge.error();
  auto nan = parse_pad("family: tag36h11\ntags:\n  - {id: 1, side_m: 0.1, centre_m: [.nan, 0]}\n",
                       "p.yaml");
  ASSERT_FALSE(nan.ok());
  EXPECT_NE(nan.error().find("tags[0].centre_m[0]: must be finite"), std::string::npos);
  auto typo = parse_pad(
      "family: tag36h11\ntags:\n  - {id: 1, side_m: 0.1, centre_m: [0, 0], yaw_dge: 90}\n",
      "p.yaml");
  ASSERT_FALSE(typo.ok());
  EXPECT_NE(typo.error().find("p.yaml:3: tags[0].yaw_dge: unknown key (did you mean 'yaw_deg'?)"),
            std::string::npos)
      << typo.error();
  auto dup = parse_pad(
      "family: tag36h11\nfamily: tag16h5\ntags:\n  - {id: 1, side_m: 0.1, centre_m: [0, 0]}\n",
      "p.yaml");
  ASSERT_FALSE(dup.ok());
  EXPECT_NE(dup.error().find("p.yaml:2: family: duplicate key"), std::string::npos) << dup.error();
}

TEST(Mount, NanLeverArmAndUnknownKeysAreRefused) {
  const std::string rot = "rotation_body_from_camera: [0, -1, 0, 1, 0, 0, 0, 0, 1]\n";
  auto nan =
      parse_mount(rot + "lever_arm_body_m: [.nan, 0, 0.05]\nlanded_height_m: 0.1\n", "m.yaml");
  ASSERT_FALSE(nan.ok());
  EXPECT_NE(nan.error().find("m.yaml:2: lever_arm_body_m[0]: must be finite, got .nan"),
            std::string::npos)
      << nan.error();
  auto far = parse_mount(rot + "lever_arm_body_m: [60, 0, 0.05]\nlanded_height_m: 0.1\n", "m.yaml");
  ASSERT_FALSE(far.ok());
  EXPECT_NE(far.error().find("lever_arm_body_m[0]: must be within [-5, 5] m, got 60"),
            std::string::npos)
      << far.error();
  auto typo = parse_mount(
      rot + "lever_arm_body_m: [0.06, 0, 0.05]\nlanded_height_m: 0.1\nlanded_hieght_m: 0.2\n",
      "m.yaml");
  ASSERT_FALSE(typo.ok());
  EXPECT_NE(typo.error().find("m.yaml:4: landed_hieght_m: unknown key (did you mean "
                              "'landed_height_m'?)"),
            std::string::npos)
      << typo.error();
}

// A 200 MB file is refused from its size, before a byte is read (it was
// read whole and took 1.2 GB).
TEST(Loaders, FilesOverTheSizeCapAreRefusedUnread) {
  const std::string path = ::testing::TempDir() + "/huge_config.yaml";
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    ASSERT_EQ(std::fseek(f, 200L << 20, SEEK_SET), 0);  // sparse: no 200 MB written
    std::fputc('\n', f);
    std::fclose(f);
  }
  for (const std::string& e :
       {load_calibration(path).error(), load_pad(path).error(), load_mount(path).error()}) {
    EXPECT_NE(e.find(path + ": 209715201 bytes: larger than the limit of 4194304 bytes"),
              std::string::npos)
        << e;
  }
  std::remove(path.c_str());
  auto dir = load_pad("/");
  ASSERT_FALSE(dir.ok());
  EXPECT_NE(dir.error().find("/: cannot read: not a file"), std::string::npos) << dir.error();
}

// value() of an error is a checked failure (it was undefined behaviour).
TEST(ExpectedDeathTest, ValueOfAnErrorAbortsWithTheMessage) {
  const util::Expected<int> e = util::make_error("p.yaml", 3, "tags[0].id", "required key missing");
  EXPECT_EQ(e.error(), "p.yaml:3: tags[0].id: required key missing");
  EXPECT_DEATH((void)e.value(), "value\\(\\) of a failed Expected: p.yaml:3: tags\\[0\\].id");
}

// The companion's Expected is util's (it was a copy whose value() on an
// error was undefined behaviour): a loader's failure is checked too.
TEST(ExpectedDeathTest, TheCompanionsExpectedIsUtils) {
  static_assert(std::is_same_v<Expected<PadLayout>, util::Expected<PadLayout>>);
  static_assert(std::is_same_v<Error, util::Error>);
  const Expected<PadLayout> missing = load_pad("/nonexistent/pad.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_DEATH((void)missing->tags.size(),
               "value\\(\\) of a failed Expected: /nonexistent/pad.yaml");
}

}  // namespace
}  // namespace perch::companion
