#pragma once
// Camera and stereo-head models of thesis 4.1.
//
// Frames (all right-handed, metres):
//   c  camera frame (c = l, r): origin at the optical centre, Z along the optical
//      axis (towards the scene), X along +u (image columns), Y along +v (rows).
//   e  end-effector (gripper) frame; the head is rigidly mounted on it (4.1.2).
//   w  world frame (simulation only).
// Poses are named aMb: the Eigen::Isometry3d taking coordinates in b to a
// (P_a = aMb * P_b), i.e. the thesis's  ^aT_b  (eq. 4.1).
//
// Pixel coordinates (u, v) are in pixels, u along columns, v along rows, origin
// at the centre of the top-left pixel. Normalized coordinates x = (u-u0)/fx,
// y = (v-v0)/fy are the metric image-plane coordinates at unit depth.
#include <optional>
#include <string>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "common/enum_table.hpp"

namespace gw {

enum class CameraSide { Left, Right };
inline constexpr auto kCameraSideTable =
    makeEnumTable<CameraSide>("camera side", {{CameraSide::Left, "left"}, {CameraSide::Right, "right"}});
constexpr const auto& enumTable(CameraSide) { return kCameraSideTable; }
inline const char* toString(CameraSide side) { return enumName(side); }

/// Intrinsic parameters of one camera: Tsai's model without radial distortion
/// (table 4.1), plus the image parameters of table 4.3.
///
/// Units: u0, v0 in pixels; f, du, dv in metres (du, dv = size of one pixel,
/// metres per pixel); ku, kv dimensionless scale factors.
/// The focal lengths in pixels used by eq. 4.14-4.15 are
///   fx = F_u / d_u = f ku / du,   fy = F_v / d_v = f kv / dv.
/// Decision: the thesis prints F_u = f d_u (eq. 4.9-4.10), which would make
/// eq. 4.14 dimensionally inconsistent (u in metres); Tsai's model, and the
/// thesis's own "scale factors are adimensional", give F_u = f ku, F_v = f kv.
struct CameraIntrinsics {
  double u0_px = 319.5;  ///< principal point column (u0)
  double v0_px = 239.5;  ///< principal point row (v0)
  double f_m = 0.006;    ///< focal length (f)
  double ku = 1.0;       ///< pixel scale factor along u (k_u), dimensionless
  double kv = 1.0;       ///< pixel scale factor along v (k_v), dimensionless
  double du_m = 7.5e-6;  ///< pixel length along u (d_u), metres per pixel
  double dv_m = 7.5e-6;  ///< pixel length along v (d_v), metres per pixel
  int width_px = 640;    ///< dim_u (table 4.3)
  int height_px = 480;   ///< dim_v (table 4.3)

  double fx_px() const { return f_m * ku / du_m; }  ///< F_u / d_u (eq. 4.14), pixels
  double fy_px() const { return f_m * kv / dv_m; }  ///< F_v / d_v (eq. 4.15), pixels
  double Fu_m() const { return f_m * ku; }          ///< F_u (eq. 4.9, see above), metres
  double Fv_m() const { return f_m * kv; }          ///< F_v (eq. 4.10), metres
  cv::Size imageSize() const { return {width_px, height_px}; }

  /// OpenCV camera matrix [fx 0 u0; 0 fy v0; 0 0 1].
  cv::Matx33d toCameraMatrix() const;
  Eigen::Matrix3d K() const;
  /// From an OpenCV camera matrix. A camera matrix fixes only fx, fy, u0, v0,
  /// so the metric parameters are chosen as: ku = kv = 1, du = pixel_size_m,
  /// f = fx du, dv = f / fy. Throws ParameterError for fx, fy <= 0, a non-zero
  /// skew (|K01| > 1e-9 fx) or a last row other than (0 0 1).
  static CameraIntrinsics fromCameraMatrix(const cv::Matx33d& K, cv::Size image_size,
                                           double pixel_size_m = 7.5e-6);
  /// A camera with focal length fx = fy = focal_px and the principal point at the
  /// image centre ((w-1)/2, (h-1)/2).
  static CameraIntrinsics ideal(cv::Size image_size, double focal_px, double pixel_size_m = 7.5e-6);

  /// Throws ParameterError("<where>: f_m must be > 0 ...") if a value is not finite or not positive.
  void validate(const std::string& where = "camera") const;

  /// Normalized coordinates (x, y) = ((u-u0)/fx, (v-v0)/fy), dimensionless.
  cv::Point2d normalized(const cv::Point2d& p_px) const;
  /// Inverse of normalized(): u = u0 + fx x, v = v0 + fy y.
  cv::Point2d pixel(const cv::Point2d& x_norm) const;
  bool contains(const cv::Point2d& p_px) const;  ///< inside [-0.5, dim-0.5)
};

/// Projection of a point P^c (metres, camera frame) onto the image of the
/// camera, eq. 4.14-4.15:  u = u0 + F_u X / (d_u Z),  v = v0 + F_v Y / (d_v Z).
/// std::nullopt when Z <= 1e-9 m (behind or on the camera plane) or not finite.
std::optional<cv::Point2d> project(const CameraIntrinsics& cam, const Eigen::Vector3d& P_c_m);

/// Camera configuration (4.1.2): the rigid transformation ^cT_e from the
/// end-effector frame to the camera frame with parallel Z axes (eq. 4.19-4.20,
/// table 4.4): P^c = Rz(alpha) P^e + (tx, ty, tz).
struct CameraMount {
  double tx_m = 0.0;       ///< ^c t_xe
  double ty_m = 0.0;       ///< ^c t_ye
  double tz_m = 0.0;       ///< ^c t_ze
  double alpha_rad = 0.0;  ///< ^c alpha_e, rotation about Z

  Eigen::Isometry3d cMe() const;  ///< eq. 4.20
  Eigen::Isometry3d eMc() const;  ///< inverse of cMe()
  /// Optical centre of the camera in the end-effector frame (metres).
  Eigen::Vector3d centreInEndEffector() const { return eMc().translation(); }
  /// The mount whose cMe equals the given pose; ParameterError unless its
  /// rotation is about Z only (within 1e-6 rad).
  static CameraMount fromCMe(const Eigen::Isometry3d& cMe);
};

/// The stereo head of 4.1.1 plus its mounting on the end-effector (4.1.2).
/// External parameters (eq. 4.3-4.5): parallel optical axes, the right camera
/// at +baseline along the left camera's X axis (^r x_l = {-b, 0, 0, 0, 0, 0}).
/// The mounts are what the simulator renders with; baseline_m is what
/// triangulation uses (eq. 4.6). symmetric() keeps both consistent.
struct StereoCalibration {
  CameraIntrinsics left;
  CameraIntrinsics right;
  double baseline_m = 0.12;  ///< b_{l,r} (table 4.2)
  CameraMount left_mount;    ///< ^l T_e
  CameraMount right_mount;   ///< ^r T_e

  const CameraIntrinsics& camera(CameraSide s) const { return s == CameraSide::Left ? left : right; }
  CameraIntrinsics& camera(CameraSide s) { return s == CameraSide::Left ? left : right; }
  const CameraMount& mount(CameraSide s) const { return s == CameraSide::Left ? left_mount : right_mount; }
  CameraMount& mount(CameraSide s) { return s == CameraSide::Left ? left_mount : right_mount; }

  /// ^r T_l from the mounts (= cMe_r * eMc_l); eq. 4.4 when the mounts are ideal.
  Eigen::Isometry3d rMl() const;
  /// Distance between the optical centres given by the mounts (should equal baseline_m).
  double mountBaseline_m() const;

  /// Identical cameras, optical centres at (-b/2, 0, -setback) and (+b/2, 0,
  /// -setback) in the end-effector frame (the gripper's tool point lies
  /// `setback_m` in front of the cameras along their optical axes).
  static StereoCalibration symmetric(const CameraIntrinsics& cam, double baseline_m, double setback_m);

  /// Throws ParameterError naming the field (prefixed by `where`) for invalid values
  /// (intrinsics, baseline <= 0, non-finite mounts).
  void validate(const std::string& where = "calibration") const;
};

/// Result of a stereo triangulation (eq. 4.6-4.8).
struct StereoPoint {
  bool valid = false;              ///< false when the disparity is (near) zero or a value is not finite
  Eigen::Vector3d P_l_m{0, 0, 0};  ///< the point in the left camera frame
  Eigen::Vector3d P_r_m{0, 0, 0};  ///< the same point in the right camera frame
  double disparity = 0.0;          ///< x^l - x^r in normalized units (> 0 for points in front)
  double disparity_px = 0.0;       ///< (u^l - u0^l) - (u^r - u0^r), pixels (the denominator of eq. 4.6)
};

/// Triangulation with each camera's own intrinsics (SPEC decision, thesis 4.1.1):
///   Z = b / |x^l - x^r|,  x^c = (u^c - u0^c) / fx^c            (eq. 4.6 with eq. 4.9)
///   X^c = Z x^c,  Y^c = Z y^c,  y^c = (v^c - v0^c) / fy^c       (eq. 4.7-4.8)
/// For identical cameras this is exactly eq. 4.6: Z = b F_u / (d_u |disparity_px|).
/// Parallel optical axes give Z^r = Z^l (the thesis's eq. 4.11 "Z^r = Z^l - b"
/// is read as X^r = X^l - b, which follows from eq. 4.5); P_r_m uses the right
/// camera's own (u^r, v^r). Invalid when |x^l - x^r| < 1e-12.
StereoPoint triangulate(const StereoCalibration& calib, const cv::Point2d& p_l_px, const cv::Point2d& p_r_px);

/// A point given in the end-effector frame projected into camera `side` (eq. 4.20 then 4.14-4.15).
std::optional<cv::Point2d> projectFromEndEffector(const StereoCalibration& calib, CameraSide side,
                                                  const Eigen::Vector3d& P_e_m);

/// Rotation about Z (yaw) of a pose, radians in (-pi, pi]: atan2(R10, R00).
double yawOf(const Eigen::Isometry3d& pose);
/// Pose from translation (metres) and a rotation about Z (radians).
Eigen::Isometry3d poseXyzYaw(double x_m, double y_m, double z_m, double yaw_rad);

}  // namespace gw
