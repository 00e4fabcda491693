#include "pipeline/ground_truth.hpp"

#include <cmath>

namespace gw {

std::optional<Eigen::Isometry3d> desiredPose(const Scene& scene, const StereoCalibration& calib,
                                             const Eigen::Isometry3d& wMe, const TargetResult& t,
                                             const ImageGrasp& left) {
  const PlanarObject* obj = scene.target();
  if (!obj || !left.valid || !t.valid()) return std::nullopt;
  const Eigen::Isometry3d wMc = wMe * calib.left_mount.eMc();
  Eigen::Vector3d W[2], Q[2];
  const cv::Point2d px[2] = {left.p1_px, left.p2_px};
  for (int i = 0; i < 2; ++i) {
    const cv::Point2d x = calib.left.normalized(px[i]);
    const Eigen::Vector3d d = wMc.linear() * Eigen::Vector3d(x.x, x.y, 1), o = wMc.translation();
    if (std::abs(d.z()) < 1e-12) return std::nullopt;
    W[i] = o + ((obj->depth_m - o.z()) / d.z()) * d;
    Q[i] = calib.left_mount.eMc() * t.target_P_m[0][i];
  }
  const double yaw = std::atan2(W[1].y() - W[0].y(), W[1].x() - W[0].x()) -
                     std::atan2(Q[1].y() - Q[0].y(), Q[1].x() - Q[0].x());
  Eigen::Isometry3d wMe_star = Eigen::Isometry3d::Identity();
  wMe_star.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  wMe_star.translation() = 0.5 * (W[0] + W[1]) - wMe_star.linear() * (0.5 * (Q[0] + Q[1]));
  return wMe_star;
}

void fillGroundTruth(FrameResult& r, const SimulatedWorld& world, const StereoCalibration& calib,
                     const StereoFrame& f, std::optional<Eigen::Isometry3d>& wMe_star) {
  r.robot.available = true;
  r.robot.wMe = f.wMe_truth ? *f.wMe_truth : world.robot().pose();
  if (r.target.computed_this_frame && r.target.valid())
    wMe_star = desiredPose(world.scene(), calib, r.robot.wMe, r.target, r.grasp[0]);
  r.robot.desired_known = wMe_star.has_value();
  r.robot.position_error_m = NAN;
  r.robot.yaw_error_deg = NAN;
  if (wMe_star) {
    r.robot.wMe_star = *wMe_star;
    r.robot.position_error_m = (r.robot.wMe.translation() - wMe_star->translation()).norm();
    double dy = (yawOf(r.robot.wMe) - yawOf(*wMe_star)) * 180 / M_PI;
    while (dy > 180) dy -= 360;
    while (dy <= -180) dy += 360;
    r.robot.yaw_error_deg = dy;
  }
}

}  // namespace gw
