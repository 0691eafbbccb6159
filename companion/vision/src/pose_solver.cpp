// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/pose_solver.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

namespace perch::companion {

const char* to_string(PoseStatus status) {
  switch (status) {
    case PoseStatus::kOk:
      return "ok";
    case PoseStatus::kNoPadTags:
      return "no_pad_tags";
    case PoseStatus::kSolverFailed:
      return "solver_failed";
    case PoseStatus::kRmsTooHigh:
      return "rms_too_high";
    case PoseStatus::kAmbiguous:
      return "ambiguous";
  }
  return "?";
}

const char* to_string(BranchChoice choice) {
  switch (choice) {
    case BranchChoice::kReprojection:
      return "reprojection";
    case BranchChoice::kAttitude:
      return "attitude";
    case BranchChoice::kPrevious:
      return "previous";
    case BranchChoice::kUndecided:
      return "undecided";
  }
  return "?";
}

const char* to_string(PoseSeed seed) {
  switch (seed) {
    case PoseSeed::kIppeAll:
      return "ippe_all";
    case PoseSeed::kIppeTag:
      return "ippe_tag";
    case PoseSeed::kPrevious:
      return "previous";
  }
  return "?";
}

namespace {

// Refined candidates closer than this (rotation angle) are one minimum.
constexpr double kSameBranchRad = 0.02;

struct Candidate {
  cv::Vec3d rvec, tvec;
  PoseSeed seed;
  double rms_norm = 0.0;  // normalised units
};

PadPose to_pose(const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  cv::Matx33d r;
  cv::Rodrigues(rvec, r);
  PadPose p;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      p.rotation_camera_from_pad(i, j) = r(i, j);
    p.landing_point_camera_m(i) = tvec[i];
  }
  return p;
}

void from_pose(const PadPose& p, cv::Vec3d& rvec, cv::Vec3d& tvec) {
  cv::Matx33d r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      r(i, j) = p.rotation_camera_from_pad(i, j);
    tvec[i] = p.landing_point_camera_m(i);
  }
  cv::Rodrigues(r, rvec);
}

double rms_normalised(const std::vector<cv::Point3d>& obj, const std::vector<cv::Point2d>& img,
                      const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  std::vector<cv::Point2d> proj;
  cv::projectPoints(obj, rvec, tvec, cv::Matx33d::eye(), cv::noArray(), proj);
  double sum = 0.0;
  for (std::size_t i = 0; i < obj.size(); ++i) {
    const cv::Point2d d = proj[i] - img[i];
    sum += d.dot(d);
  }
  return std::sqrt(sum / static_cast<double>(obj.size()));
}

// Levenberg-Marquardt on the normalised reprojection error
//   E = sum_i |pi(R P_i + t) - m_i|^2
// with the rotation updated on the left, R <- exp([d]x) R, t <- t + dt,
// and the analytic Jacobian: for X = R P + t,
//   dpi/dX = [1/Z 0 -X/Z^2; 0 1/Z -Y/Z^2],  dX/dd = -[R P]x,  dX/dt = I.
// The same minimum as cv::solvePnPRefineLM (OpenCV's version spends most
// of its time in projectPoints' general Jacobians); a step is taken only
// when it lowers E.
void refine_lm(const std::vector<cv::Point3d>& obj, const std::vector<cv::Point2d>& img,
               cv::Vec3d& rvec, cv::Vec3d& tvec) {
  cv::Matx33d r0;
  cv::Rodrigues(rvec, r0);
  Eigen::Matrix3d rot;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      rot(i, j) = r0(i, j);
  }
  Eigen::Vector3d t(tvec[0], tvec[1], tvec[2]);
  auto cost = [&](const Eigen::Matrix3d& r, const Eigen::Vector3d& tr) {
    double e = 0.0;
    for (std::size_t i = 0; i < obj.size(); ++i) {
      const Eigen::Vector3d x = r * Eigen::Vector3d(obj[i].x, obj[i].y, obj[i].z) + tr;
      if (!(std::abs(x.z()) > 1e-12)) return 1e300;
      const double du = x.x() / x.z() - img[i].x;
      const double dv = x.y() / x.z() - img[i].y;
      e += du * du + dv * dv;
    }
    return e;
  };
  double e = cost(rot, t);
  double lambda = 1e-3;
  for (int iter = 0; iter < 50 && e < 1e299; ++iter) {
    Eigen::Matrix<double, 6, 6> jtj = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> jtr = Eigen::Matrix<double, 6, 1>::Zero();
    for (std::size_t i = 0; i < obj.size(); ++i) {
      const Eigen::Vector3d rp = rot * Eigen::Vector3d(obj[i].x, obj[i].y, obj[i].z);
      const Eigen::Vector3d x = rp + t;
      const double iz = 1.0 / x.z();
      Eigen::Matrix<double, 2, 3> dpi;
      dpi << iz, 0.0, -x.x() * iz * iz, 0.0, iz, -x.y() * iz * iz;
      Eigen::Matrix3d skew;
      skew << 0.0, -rp.z(), rp.y(), rp.z(), 0.0, -rp.x(), -rp.y(), rp.x(), 0.0;
      Eigen::Matrix<double, 2, 6> j;
      j.leftCols<3>() = -dpi * skew;
      j.rightCols<3>() = dpi;
      const Eigen::Vector2d res(x.x() * iz - img[i].x, x.y() * iz - img[i].y);
      jtj.noalias() += j.transpose() * j;
      jtr.noalias() += j.transpose() * res;
    }
    bool stepped = false;
    while (lambda < 1e12) {
      Eigen::Matrix<double, 6, 6> a = jtj;
      a.diagonal() *= 1.0 + lambda;
      const Eigen::Matrix<double, 6, 1> dx = a.ldlt().solve(-jtr);
      if (!dx.allFinite()) break;
      const Eigen::Vector3d w = dx.head<3>();
      const double angle = w.norm();
      const Eigen::Matrix3d step = angle > 0.0
                                       ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix()
                                       : Eigen::Matrix3d::Identity();
      const Eigen::Matrix3d rot_new = step * rot;
      const Eigen::Vector3d t_new = t + dx.tail<3>();
      const double e_new = cost(rot_new, t_new);
      if (e_new < e) {
        const double gain = e - e_new;
        rot = rot_new;
        t = t_new;
        e = e_new;
        lambda = std::max(1e-9, lambda * 0.1);
        stepped = !(gain <= 1e-14 * e + 1e-30) && dx.norm() > 1e-13;
        break;
      }
      lambda *= 10.0;
    }
    if (!stepped) break;
  }
  cv::Matx33d r1;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      r1(i, j) = rot(i, j);
  }
  cv::Rodrigues(r1, rvec);
  tvec = cv::Vec3d(t.x(), t.y(), t.z());
}

// Gauss-Newton on (rvec, tvec) with a soft prior on the pad normal.
void refine_with_normal_prior(const std::vector<cv::Point3d>& obj,
                              const std::vector<cv::Point2d>& img, double f_px,
                              const Eigen::Vector3d& normal_hint, const PoseConfig& config,
                              cv::Vec3d& rvec, cv::Vec3d& tvec) {
  const int n_pts = static_cast<int>(obj.size());
  const int n_res = 2 * n_pts + 3;
  auto residuals = [&](const Eigen::Matrix<double, 6, 1>& x, Eigen::VectorXd& r) {
    const cv::Vec3d rv(x(0), x(1), x(2));
    cv::Matx33d rot;
    cv::Rodrigues(rv, rot);
    r.resize(n_res);
    const double w_pt = f_px / config.corner_sigma_px;
    for (int i = 0; i < n_pts; ++i) {
      const cv::Vec3d p =
          rot * cv::Vec3d(obj[i].x, obj[i].y, obj[i].z) + cv::Vec3d(x(3), x(4), x(5));
      r(2 * i) = w_pt * (p[0] / p[2] - img[i].x);
      r(2 * i + 1) = w_pt * (p[1] / p[2] - img[i].y);
    }
    const Eigen::Vector3d n(rot(0, 2), rot(1, 2), rot(2, 2));
    r.tail<3>() = (n - normal_hint) / config.normal_prior_sigma_rad;
  };
  Eigen::Matrix<double, 6, 1> x;
  x << rvec[0], rvec[1], rvec[2], tvec[0], tvec[1], tvec[2];
  Eigen::VectorXd r0, r1;
  Eigen::MatrixXd jac(n_res, 6);
  for (int iter = 0; iter < 8; ++iter) {
    residuals(x, r0);
    for (int k = 0; k < 6; ++k) {
      Eigen::Matrix<double, 6, 1> xk = x;
      const double step = k < 3 ? 1e-6 : 1e-6 * std::max(1.0, std::abs(x(5)));
      xk(k) += step;
      residuals(xk, r1);
      jac.col(k) = (r1 - r0) / step;
    }
    const Eigen::Matrix<double, 6, 1> dx =
        (jac.transpose() * jac).ldlt().solve(-jac.transpose() * r0);
    if (!dx.allFinite()) break;
    x += dx;
    if (dx.norm() < 1e-10) break;
  }
  rvec = cv::Vec3d(x(0), x(1), x(2));
  tvec = cv::Vec3d(x(3), x(4), x(5));
}

// Standard deviation (rad) of the pad normal's direction at (rvec, tvec)
// for image noise sigma_norm (normalised units) on every coordinate:
// Cov = sigma^2 (J^T J)^-1 over the 6 pose parameters, propagated to the
// normal n = R e_z (numeric Jacobians).
double normal_sigma_rad(const std::vector<cv::Point3d>& obj, const cv::Vec3d& rvec,
                        const cv::Vec3d& tvec, double sigma_norm) {
  const int n_res = 2 * static_cast<int>(obj.size());
  auto project = [&](const Eigen::Matrix<double, 6, 1>& x, Eigen::VectorXd& r) {
    cv::Matx33d rot;
    cv::Rodrigues(cv::Vec3d(x(0), x(1), x(2)), rot);
    r.resize(n_res);
    for (std::size_t i = 0; i < obj.size(); ++i) {
      const cv::Vec3d p =
          rot * cv::Vec3d(obj[i].x, obj[i].y, obj[i].z) + cv::Vec3d(x(3), x(4), x(5));
      r(2 * i) = p[0] / p[2];
      r(2 * i + 1) = p[1] / p[2];
    }
  };
  auto normal = [](const Eigen::Matrix<double, 6, 1>& x) {
    cv::Matx33d rot;
    cv::Rodrigues(cv::Vec3d(x(0), x(1), x(2)), rot);
    return Eigen::Vector3d(rot(0, 2), rot(1, 2), rot(2, 2));
  };
  Eigen::Matrix<double, 6, 1> x;
  x << rvec[0], rvec[1], rvec[2], tvec[0], tvec[1], tvec[2];
  Eigen::VectorXd r0, r1;
  project(x, r0);
  Eigen::MatrixXd jac(n_res, 6);
  Eigen::Matrix<double, 3, 6> jn;
  const Eigen::Vector3d n0 = normal(x);
  for (int k = 0; k < 6; ++k) {
    Eigen::Matrix<double, 6, 1> xk = x;
    const double step = k < 3 ? 1e-6 : 1e-6 * std::max(1.0, std::abs(x(5)));
    xk(k) += step;
    project(xk, r1);
    jac.col(k) = (r1 - r0) / step;
    jn.col(k) = (normal(xk) - n0) / step;
  }
  const Eigen::Matrix<double, 6, 6> info = jac.transpose() * jac;
  const Eigen::Matrix<double, 6, 6> cov =
      sigma_norm * sigma_norm * info.completeOrthogonalDecomposition().pseudoInverse();
  const double var = (jn * cov * jn.transpose()).trace();
  return var > 0.0 ? std::sqrt(var) : 0.0;
}

double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

// Both IPPE_SQUARE solutions of one tag, as pad poses.
void add_square_seeds(const TagDetection& d, const PadTag& tag, const Calibration& calib,
                      std::vector<Candidate>& out) {
  // IPPE_SQUARE wants the corners of a square of side s centred at the
  // origin in the order (-s/2, s/2), (s/2, s/2), (s/2, -s/2), (-s/2, -s/2):
  // in the tag's bitmap coordinates (u, v) that is libapriltag's p[0..3].
  const double h = tag.side_m / 2.0;
  const std::vector<cv::Point3d> square{{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
  std::vector<cv::Point2d> square_px(d.corners_px.begin(), d.corners_px.end());
  std::vector<cv::Point2d> square_img;
  cv::undistortPoints(square_px, square_img, cv::Mat(calib.camera_matrix()),
                      calib.distortion_mat());
  std::vector<cv::Mat> rvecs, tvecs;
  cv::solvePnPGeneric(square, square_img, cv::Matx33d::eye(), cv::noArray(), rvecs, tvecs, false,
                      cv::SOLVEPNP_IPPE_SQUARE);
  // Square frame (u, v, w) to pad frame: P_pad = c + Rz(yaw) (-v, u, 0)
  // with w along pad z, so pad_from_square = [Rz(yaw) * S, c] where
  // S maps u -> pad y, v -> -pad x, w -> pad z.
  Eigen::Matrix3d s;
  s << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const Eigen::Matrix3d pad_r_square =
      Eigen::AngleAxisd(tag.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * s;
  const Eigen::Vector3d pad_t_square(tag.centre_pad_m.x(), tag.centre_pad_m.y(), 0.0);
  for (std::size_t i = 0; i < rvecs.size(); ++i) {
    const PadPose cam_square = to_pose(cv::Vec3d(rvecs[i]), cv::Vec3d(tvecs[i]));
    // camera_from_pad = camera_from_square * square_from_pad.
    PadPose cam_pad;
    cam_pad.rotation_camera_from_pad =
        cam_square.rotation_camera_from_pad * pad_r_square.transpose();
    cam_pad.landing_point_camera_m =
        cam_square.landing_point_camera_m - cam_pad.rotation_camera_from_pad * pad_t_square;
    Candidate c{{}, {}, PoseSeed::kIppeTag};
    from_pose(cam_pad, c.rvec, c.tvec);
    out.push_back(c);
  }
}

// The pad's points (pad frame) and where they were seen: pixels, and
// normalised image coordinates (undistorted).
struct Correspondences {
  std::vector<cv::Point3d> obj;
  std::vector<cv::Point2d> img_px;
  std::vector<cv::Point2d> img;
};

// Step 1: every detected tag of the pad gives its four corners (and its
// centre); est gets the tags used and the point count.
Correspondences gather_points(const std::vector<TagDetection>& detections, const PadLayout& pad,
                              const Calibration& calib, const PoseConfig& config,
                              PoseEstimate& est) {
  Correspondences c;
  for (const auto& d : detections) {
    const PadTag* tag = pad.find(d.id);
    if (!tag) continue;
    est.tag_ids.push_back(d.id);
    const auto corners = tag_corners_pad_m(*tag, tag->side_m);
    for (int k = 0; k < 4; ++k) {
      c.obj.emplace_back(corners[k].x(), corners[k].y(), 0.0);
      c.img_px.push_back(d.corners_px[k]);
    }
    if (config.use_centres) {
      c.obj.emplace_back(tag->centre_pad_m.x(), tag->centre_pad_m.y(), 0.0);
      c.img_px.push_back(d.centre_px);
    }
  }
  est.point_count = static_cast<int>(c.obj.size());
  if (est.tag_ids.empty()) return c;
  cv::undistortPoints(c.img_px, c.img, cv::Mat(calib.camera_matrix()), calib.distortion_mat());
  return c;
}

// Step 2: the seeds. IPPE over all points, IPPE_SQUARE of every tag, and
// the previous pose.
std::vector<Candidate> seed_candidates(const Correspondences& c,
                                       const std::vector<TagDetection>& detections,
                                       const PadLayout& pad, const Calibration& calib,
                                       const PoseHints& hints) {
  std::vector<Candidate> candidates;
  try {
    std::vector<cv::Mat> rvecs, tvecs;
    if (c.obj.size() >= 4) {
      cv::solvePnPGeneric(c.obj, c.img, cv::Matx33d::eye(), cv::noArray(), rvecs, tvecs, false,
                          cv::SOLVEPNP_IPPE);
      for (std::size_t i = 0; i < rvecs.size(); ++i) {
        candidates.push_back({cv::Vec3d(rvecs[i]), cv::Vec3d(tvecs[i]), PoseSeed::kIppeAll});
      }
    }
    // IPPE_SQUARE of every tag: each tag alone has its own pair of mirror
    // solutions; refined over all tags' points, the wrong ones are
    // rejected by the other tags' corners.
    for (const auto& d : detections) {
      const PadTag* tag = pad.find(d.id);
      if (tag) add_square_seeds(d, *tag, calib, candidates);
    }
  } catch (const cv::Exception&) {
    // Degenerate point sets; the previous pose may still serve as a seed.
  }
  if (hints.previous) {
    Candidate p{{}, {}, PoseSeed::kPrevious};
    from_pose(*hints.previous, p.rvec, p.tvec);
    candidates.push_back(p);
  }
  return candidates;
}

// Step 3: each seed refined over all points (LM); the best normalised RMS
// (>= 1e299 when no candidate is in front of the camera).
double refine_candidates(const Correspondences& c, std::vector<Candidate>& candidates) {
  double best_rms = 1e300;
  for (auto& cand : candidates) {
    refine_lm(c.obj, c.img, cand.rvec, cand.tvec);
    cand.rms_norm = cand.tvec[2] > 0.0 ? rms_normalised(c.obj, c.img, cand.rvec, cand.tvec) : 1e300;
    best_rms = std::min(best_rms, cand.rms_norm);
  }
  return best_rms;
}

// Step 4: the planar ambiguity. The reprojection decides when the best pose
// on the other branch (a different local minimum) is worse by more than
// ambiguity_sigmas corner sigmas in total squared error; otherwise the
// attitude, else continuity with the previous pose, else nothing does.
// Fills est's branch gap, normal sigma, mirror half angle and choice, and
// returns the chosen candidate.
const Candidate* choose_branch(const Correspondences& c, const std::vector<Candidate>& candidates,
                               double best_rms, double f_px, const PoseHints& hints,
                               const PoseConfig& config, PoseEstimate& est) {
  const Candidate* best = &candidates.front();
  for (const auto& cand : candidates) {
    if (cand.rms_norm < best->rms_norm) best = &cand;
  }
  const PadPose best_pose = to_pose(best->rvec, best->tvec);
  double other_rms = -1.0;  // normalised
  for (const auto& cand : candidates) {
    if (rotation_angle(to_pose(cand.rvec, cand.tvec).rotation_camera_from_pad,
                       best_pose.rotation_camera_from_pad) > kSameBranchRad &&
        (other_rms < 0.0 || cand.rms_norm < other_rms)) {
      other_rms = cand.rms_norm;
    }
  }
  const double n_pts = static_cast<double>(c.obj.size());
  const double gap_px2 =
      other_rms < 0.0 ? 1e300 : n_pts * f_px * f_px * (other_rms * other_rms - best_rms * best_rms);
  // Corner noise for the decision: the fit's own residual (corrected for
  // the 6 fitted parameters), not below the floor.
  const double dof = std::max(1.0, 2.0 * n_pts - 6.0);
  const double sigma_px =
      std::max(config.branch_sigma_floor_px, best_rms * f_px * std::sqrt(2.0 * n_pts / dof));
  const double decisive_px2 = std::pow(config.ambiguity_sigmas * sigma_px, 2);
  est.branch_gap_px2 = gap_px2 < 1e299 ? gap_px2 : -1.0;
  // One minimum only: it decides when its normal is known well enough that
  // an error of ambiguity_sigmas sigmas can neither reach halfway to the
  // mirror pose (the mirror of the normal about the line of sight to the
  // points' centroid) nor exceed flip_tolerance_rad.
  est.normal_sigma_rad = normal_sigma_rad(c.obj, best->rvec, best->tvec, sigma_px / f_px);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : c.obj)
    centroid += best_pose.rotation_camera_from_pad * Eigen::Vector3d(p.x, p.y, p.z);
  centroid = centroid / n_pts + best_pose.landing_point_camera_m;
  est.mirror_half_angle_rad = std::acos(std::clamp(
      std::abs(best_pose.rotation_camera_from_pad.col(2).dot(centroid.normalized())), 0.0, 1.0));
  const bool data_decides = other_rms < 0.0
                                ? config.ambiguity_sigmas * est.normal_sigma_rad <=
                                      std::max(est.mirror_half_angle_rad, config.flip_tolerance_rad)
                                : gap_px2 > decisive_px2;

  const double tol = config.ambiguity_rms_px / f_px;
  const Candidate* chosen = best;
  if (hints.pad_normal_camera) {
    est.choice = BranchChoice::kAttitude;
  } else if (data_decides) {
    est.choice = BranchChoice::kReprojection;
  } else if (hints.previous) {
    est.choice = BranchChoice::kPrevious;
  } else {
    est.choice = BranchChoice::kUndecided;
  }
  if (est.choice == BranchChoice::kAttitude || est.choice == BranchChoice::kPrevious) {
    double chosen_score = 1e300;
    for (const auto& cand : candidates) {
      if (cand.rms_norm > best_rms + tol) continue;
      const PadPose p = to_pose(cand.rvec, cand.tvec);
      const double score =
          est.choice == BranchChoice::kAttitude
              ? std::acos(std::clamp(
                    p.rotation_camera_from_pad.col(2).dot(*hints.pad_normal_camera), -1.0, 1.0))
              : rotation_angle(p.rotation_camera_from_pad,
                               hints.previous->rotation_camera_from_pad);
      if (score < chosen_score) {
        chosen_score = score;
        chosen = &cand;
      }
    }
  }
  return chosen;
}

// The RMS (px) of the best candidate on the other branch than `pose`: the
// best whose normal differs noticeably; -1 when there is none.
double alternative_rms_px(const std::vector<Candidate>& candidates, const PadPose& pose,
                          double f_px) {
  double alternative = -1.0;
  for (const auto& cand : candidates) {
    const PadPose p = to_pose(cand.rvec, cand.tvec);
    if (rotation_angle(p.rotation_camera_from_pad, pose.rotation_camera_from_pad) >
        kSameBranchRad) {
      const double r = cand.rms_norm * f_px;
      if (alternative < 0.0 || r < alternative) alternative = r;
    }
  }
  return alternative;
}

// The reprojection RMS in pixels with the full camera model.
double reprojection_rms_px(const Correspondences& c, const cv::Vec3d& rvec, const cv::Vec3d& tvec,
                           const Calibration& calib) {
  std::vector<cv::Point2d> proj;
  cv::projectPoints(c.obj, rvec, tvec, cv::Mat(calib.camera_matrix()), calib.distortion_mat(),
                    proj);
  double sum = 0.0;
  for (std::size_t i = 0; i < c.obj.size(); ++i) {
    const cv::Point2d d = proj[i] - c.img_px[i];
    sum += d.dot(d);
  }
  return std::sqrt(sum / static_cast<double>(c.obj.size()));
}

}  // namespace

PoseEstimate solve_pad_pose(const std::vector<TagDetection>& detections, const PadLayout& pad,
                            const Calibration& calib, const PoseHints& hints,
                            const PoseConfig& config) {
  PoseEstimate est;
  const Correspondences c = gather_points(detections, pad, calib, config, est);
  if (est.tag_ids.empty()) return est;  // kNoPadTags
  std::vector<Candidate> candidates = seed_candidates(c, detections, pad, calib, hints);
  if (candidates.empty()) {
    est.status = PoseStatus::kSolverFailed;
    return est;
  }
  const double best_rms = refine_candidates(c, candidates);
  if (!(best_rms < 1e299)) {
    est.status = PoseStatus::kSolverFailed;
    return est;
  }
  const double f_px = 0.5 * (calib.fx_px + calib.fy_px);
  const Candidate* chosen = choose_branch(c, candidates, best_rms, f_px, hints, config, est);
  est.seed = chosen->seed;
  // Step 5: the chosen pose, refined with the attitude's pad normal as a
  // prior when there is one.
  cv::Vec3d rvec = chosen->rvec;
  cv::Vec3d tvec = chosen->tvec;
  if (hints.pad_normal_camera && config.normal_prior_sigma_rad > 0.0) {
    refine_with_normal_prior(c.obj, c.img, f_px, *hints.pad_normal_camera, config, rvec, tvec);
    est.normal_prior_used = true;
  }
  est.pose = to_pose(rvec, tvec);
  est.alternative_rms_px = alternative_rms_px(candidates, est.pose, f_px);
  // Step 6: the gate.
  est.rms_px = reprojection_rms_px(c, rvec, tvec, calib);
  if (!(est.rms_px <= config.max_rms_px)) {
    est.status = PoseStatus::kRmsTooHigh;
  } else if (est.choice == BranchChoice::kUndecided) {
    est.status = PoseStatus::kAmbiguous;
  } else {
    est.status = PoseStatus::kOk;
  }
  return est;
}

std::vector<cv::Point2d> project_pad_points(const std::vector<cv::Point3d>& points_pad_m,
                                            const PadPose& pose, const Calibration& calib) {
  cv::Matx33d r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      r(i, j) = pose.rotation_camera_from_pad(i, j);
  }
  cv::Vec3d rvec;
  cv::Rodrigues(r, rvec);
  const cv::Vec3d tvec(pose.landing_point_camera_m.x(), pose.landing_point_camera_m.y(),
                       pose.landing_point_camera_m.z());
  std::vector<cv::Point2d> px;
  cv::projectPoints(points_pad_m, rvec, tvec, cv::Mat(calib.camera_matrix()),
                    calib.distortion_mat(), px);
  return px;
}

}  // namespace perch::companion
