#pragma once
// A pure-geometry closed loop for the control-law tests: two 3D grasp points fixed
// in the world, a stereo head on a velocity-controlled gripper, exact projection
// (no images). The desired gripper pose is the identity (world frame = desired e).
#include <array>
#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "camera/camera_model.hpp"
#include "control/control_law.hpp"

namespace gw::test {

struct GeometryLoop {
  StereoCalibration calib =
      StereoCalibration::symmetric(CameraIntrinsics::ideal({640, 480}, 800), 0.12, 0.05);
  std::array<Eigen::Vector3d, 2> P_w{Eigen::Vector3d(-0.03, 0.01, 0.30),
                                     Eigen::Vector3d(0.035, -0.005, 0.30)};
  Eigen::Isometry3d wMe = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d wMe_star = Eigen::Isometry3d::Identity();
  double dt_s = 0.04;
  double pixel_noise_px = 0;
  unsigned seed = 1;

  /// Projection of the grasp points for gripper pose wMe into both cameras; Z in the camera frame.
  void project(const Eigen::Isometry3d& pose, std::array<std::array<cv::Point2d, 2>, 2>& px,
               std::array<std::array<double, 2>, 2>& Z) const {
    for (int c = 0; c < 2; ++c) {
      const CameraSide side = c == 0 ? CameraSide::Left : CameraSide::Right;
      const Eigen::Isometry3d cMw = calib.mount(side).cMe() * pose.inverse();
      for (int i = 0; i < 2; ++i) {
        const Eigen::Vector3d Pc = cMw * P_w[i];
        auto p = gw::project(calib.camera(side), Pc);
        px[c][i] = p ? *p : cv::Point2d(NAN, NAN);
        Z[c][i] = Pc.z();
      }
    }
  }

  ControlInput input(std::mt19937* rng = nullptr) const {
    ControlInput in;
    in.grasp_valid = in.target_valid = in.target_feasible = true;
    project(wMe, in.current_px, in.current_Z_m);
    project(wMe_star, in.target_px, in.target_Z_m);
    if (rng && pixel_noise_px > 0) {
      std::normal_distribution<double> n(0, pixel_noise_px);
      for (auto& cam : in.current_px)
        for (auto& p : cam) p += cv::Point2d(n(*rng), n(*rng));
    }
    return in;
  }

  /// Moves the gripper with screw v (gripper frame) for dt.
  void move(const Vector6& v) {
    Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
    d.translation() = v.head<3>() * dt_s;
    const double a = v.tail<3>().norm() * dt_s;
    if (a > 0) d.linear() = Eigen::AngleAxisd(a, v.tail<3>().normalized()).toRotationMatrix();
    wMe = wMe * d;
  }

  double positionError_m() const { return (wMe.translation() - wMe_star.translation()).norm(); }
  double rotationError_deg() const {
    return Eigen::AngleAxisd((wMe_star.inverse() * wMe).linear()).angle() * 180.0 / M_PI;
  }
};

}  // namespace gw::test
