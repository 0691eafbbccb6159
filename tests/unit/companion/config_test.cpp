// Calibration dialects, size policy, pad and mount validation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "perch/companion/calibration.hpp"
#include "perch/companion/mount.hpp"
#include "perch/companion/pad.hpp"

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
  EXPECT_NE(negative.error().find("(id 7): side_m must be positive"), std::string::npos);

  auto range =
      parse_pad(std::string(kPadHead) + "  - {id: 587, side_m: 0.1, centre_m: [0, 0]}\n", "p.yaml");
  ASSERT_FALSE(range.ok());
  EXPECT_NE(range.error().find("id out of range"), std::string::npos);

  auto no_side = parse_pad(std::string(kPadHead) + "  - {id: 3, centre_m: [0, 0]}\n", "p.yaml");
  ASSERT_FALSE(no_side.ok());
  EXPECT_NE(no_side.error().find("p.yaml:3: tag 0 (id 3)"), std::string::npos) << no_side.error();
  EXPECT_NE(no_side.error().find("side_m"), std::string::npos);

  auto family = parse_pad("family: aruco\ntags: []\n", "p.yaml");
  ASSERT_FALSE(family.ok());
  EXPECT_NE(family.error().find("p.yaml:1: unknown tag family 'aruco'"), std::string::npos);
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
  EXPECT_NE(bad.error().find("m.yaml:1: rotation_body_from_camera is not a rotation"),
            std::string::npos)
      << bad.error();
}

}  // namespace
}  // namespace perch::companion
