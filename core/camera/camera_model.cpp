#include "camera/camera_model.hpp"

#include <cmath>
#include <sstream>

#include "common/error.hpp"

namespace gw {

namespace {

void requirePositive(double v, const std::string& where, const char* field) {
  if (!std::isfinite(v) || v <= 0.0) {
    std::ostringstream os;
    os << where << ": " << field << " must be a finite number > 0 (got " << v << ")";
    throw ParameterError(os.str());
  }
}

void requireFinite(double v, const std::string& where, const char* field) {
  if (!std::isfinite(v)) {
    std::ostringstream os;
    os << where << ": " << field << " must be a finite number (got " << v << ")";
    throw ParameterError(os.str());
  }
}

}  // namespace

cv::Matx33d CameraIntrinsics::toCameraMatrix() const {
  return cv::Matx33d(fx_px(), 0, u0_px, 0, fy_px(), v0_px, 0, 0, 1);
}

Eigen::Matrix3d CameraIntrinsics::K() const {
  Eigen::Matrix3d k;
  k << fx_px(), 0, u0_px, 0, fy_px(), v0_px, 0, 0, 1;
  return k;
}

CameraIntrinsics CameraIntrinsics::fromCameraMatrix(const cv::Matx33d& K, cv::Size image_size,
                                                    double pixel_size_m) {
  const double fx = K(0, 0), fy = K(1, 1);
  requirePositive(fx, "camera matrix", "fx (K[0][0])");
  requirePositive(fy, "camera matrix", "fy (K[1][1])");
  requireFinite(K(0, 2), "camera matrix", "u0 (K[0][2])");
  requireFinite(K(1, 2), "camera matrix", "v0 (K[1][2])");
  requirePositive(pixel_size_m, "camera matrix", "pixel_size_m");
  if (std::abs(K(0, 1)) > 1e-9 * fx)
    throw ParameterError("camera matrix: non-zero skew K[0][1] is not supported by the model of table 4.1");
  if (std::abs(K(1, 0)) > 1e-12 || std::abs(K(2, 0)) > 1e-12 || std::abs(K(2, 1)) > 1e-12 ||
      std::abs(K(2, 2) - 1.0) > 1e-9)
    throw ParameterError("camera matrix: expected [fx 0 u0; 0 fy v0; 0 0 1]");
  CameraIntrinsics c;
  c.u0_px = K(0, 2);
  c.v0_px = K(1, 2);
  c.ku = c.kv = 1.0;
  c.du_m = pixel_size_m;
  c.f_m = fx * pixel_size_m;
  c.dv_m = c.f_m / fy;
  c.width_px = image_size.width;
  c.height_px = image_size.height;
  return c;
}

CameraIntrinsics CameraIntrinsics::ideal(cv::Size image_size, double focal_px, double pixel_size_m) {
  return fromCameraMatrix(cv::Matx33d(focal_px, 0, (image_size.width - 1) / 2.0, 0, focal_px,
                                      (image_size.height - 1) / 2.0, 0, 0, 1),
                          image_size, pixel_size_m);
}

void CameraIntrinsics::validate(const std::string& where) const {
  requireFinite(u0_px, where, "u0_px");
  requireFinite(v0_px, where, "v0_px");
  requirePositive(f_m, where, "f_m");
  requirePositive(ku, where, "ku");
  requirePositive(kv, where, "kv");
  requirePositive(du_m, where, "du_m");
  requirePositive(dv_m, where, "dv_m");
  if (width_px <= 0 || height_px <= 0 || width_px > 100000 || height_px > 100000) {
    std::ostringstream os;
    os << where << ": width_px x height_px must be in [1, 100000] (got " << width_px << " x " << height_px
       << ")";
    throw ParameterError(os.str());
  }
}

cv::Point2d CameraIntrinsics::normalized(const cv::Point2d& p) const {
  return {(p.x - u0_px) / fx_px(), (p.y - v0_px) / fy_px()};
}

cv::Point2d CameraIntrinsics::pixel(const cv::Point2d& x) const {
  return {u0_px + fx_px() * x.x, v0_px + fy_px() * x.y};
}

bool CameraIntrinsics::contains(const cv::Point2d& p) const {
  return p.x >= -0.5 && p.y >= -0.5 && p.x < width_px - 0.5 && p.y < height_px - 0.5;
}

std::optional<cv::Point2d> project(const CameraIntrinsics& cam, const Eigen::Vector3d& P) {
  if (!P.allFinite() || P.z() <= 1e-9) return std::nullopt;
  // eq. 4.14-4.15: u = u0 + F_u X / (d_u Z).
  return cv::Point2d(cam.u0_px + cam.Fu_m() * P.x() / (cam.du_m * P.z()),
                     cam.v0_px + cam.Fv_m() * P.y() / (cam.dv_m * P.z()));
}

Eigen::Isometry3d CameraMount::cMe() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(alpha_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(tx_m, ty_m, tz_m);
  return T;
}

Eigen::Isometry3d CameraMount::eMc() const { return cMe().inverse(); }

CameraMount CameraMount::fromCMe(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.linear();
  const double off = std::abs(R(0, 2)) + std::abs(R(1, 2)) + std::abs(R(2, 0)) + std::abs(R(2, 1));
  if (off > 1e-6 || std::abs(R(2, 2) - 1.0) > 1e-6)
    throw ParameterError(
        "camera mount: the rotation between camera and end-effector must be about Z only (eq. 4.19)");
  CameraMount m;
  m.tx_m = T.translation().x();
  m.ty_m = T.translation().y();
  m.tz_m = T.translation().z();
  m.alpha_rad = std::atan2(R(1, 0), R(0, 0));
  return m;
}

Eigen::Isometry3d StereoCalibration::rMl() const { return right_mount.cMe() * left_mount.eMc(); }

double StereoCalibration::mountBaseline_m() const {
  return (left_mount.centreInEndEffector() - right_mount.centreInEndEffector()).norm();
}

StereoCalibration StereoCalibration::symmetric(const CameraIntrinsics& cam, double baseline_m,
                                               double setback_m) {
  StereoCalibration s;
  s.left = s.right = cam;
  s.baseline_m = baseline_m;
  // Optical centre at (cx, 0, -setback) in e  =>  ^cT_e translation = -(cx, 0, -setback).
  s.left_mount = CameraMount{+baseline_m / 2, 0.0, setback_m, 0.0};
  s.right_mount = CameraMount{-baseline_m / 2, 0.0, setback_m, 0.0};
  return s;
}

void StereoCalibration::validate(const std::string& where) const {
  left.validate(where + ": left");
  right.validate(where + ": right");
  requirePositive(baseline_m, where, "baseline_m");
  for (CameraSide s : {CameraSide::Left, CameraSide::Right}) {
    const CameraMount& m = mount(s);
    const std::string w = where + ": " + toString(s) + " mount";
    requireFinite(m.tx_m, w, "tx_m");
    requireFinite(m.ty_m, w, "ty_m");
    requireFinite(m.tz_m, w, "tz_m");
    requireFinite(m.alpha_rad, w, "alpha_rad");
  }
}

StereoPoint triangulate(const StereoCalibration& calib, const cv::Point2d& p_l, const cv::Point2d& p_r) {
  StereoPoint sp;
  const cv::Point2d xl = calib.left.normalized(p_l);
  const cv::Point2d xr = calib.right.normalized(p_r);
  sp.disparity = xl.x - xr.x;
  sp.disparity_px = (p_l.x - calib.left.u0_px) - (p_r.x - calib.right.u0_px);
  if (!std::isfinite(sp.disparity) || !std::isfinite(xl.y) || !std::isfinite(xr.y) ||
      std::abs(sp.disparity) < 1e-12 || !(calib.baseline_m > 0))
    return sp;
  const double Z = calib.baseline_m / std::abs(sp.disparity);  // eq. 4.6
  sp.P_l_m = Eigen::Vector3d(Z * xl.x, Z * xl.y, Z);           // eq. 4.7-4.8, c = l
  sp.P_r_m = Eigen::Vector3d(Z * xr.x, Z * xr.y, Z);           // eq. 4.7-4.8, c = r
  sp.valid = true;
  return sp;
}

std::optional<cv::Point2d> projectFromEndEffector(const StereoCalibration& calib, CameraSide side,
                                                  const Eigen::Vector3d& P_e) {
  return project(calib.camera(side), calib.mount(side).cMe() * P_e);
}

double yawOf(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d R = pose.linear();
  return std::atan2(R(1, 0), R(0, 0));
}

Eigen::Isometry3d poseXyzYaw(double x, double y, double z, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

}  // namespace gw
