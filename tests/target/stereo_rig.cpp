#include "stereo_rig.hpp"

namespace gw::test {

StereoCalibration idealRig() {
  return StereoCalibration::symmetric(CameraIntrinsics::ideal({640, 480}, 800), 0.12, 0.0);
}

cv::Point2d projectInto(const StereoCalibration& c, int cam, const Eigen::Vector3d& P_l) {
  const Eigen::Vector3d P = cam == 0 ? P_l : Eigen::Vector3d(P_l - Eigen::Vector3d(c.baseline_m, 0, 0));
  return *project(cam == 0 ? c.left : c.right, P);
}

LandmarkSegment landmarkOf(const StereoCalibration& c, const Eigen::Vector3d& A, const Eigen::Vector3d& B) {
  LandmarkSegment lm;
  lm.border = ImageBorder::Bottom;
  for (int cam = 0; cam < 2; ++cam) lm.p_px[cam] = {projectInto(c, cam, A), projectInto(c, cam, B)};
  lm.depth_m = {A.z(), A.z()};
  return lm;
}

ObjectDescription rectObject(const StereoCalibration& c, int cam, const Eigen::Vector3d& C, double w,
                             double h) {
  ObjectDescription o;
  Contour ct;
  const Eigen::Vector3d corner[4] = {
      C + Eigen::Vector3d(-w / 2, -h / 2, 0), C + Eigen::Vector3d(w / 2, -h / 2, 0),
      C + Eigen::Vector3d(w / 2, h / 2, 0), C + Eigen::Vector3d(-w / 2, h / 2, 0)};
  for (int k = 0; k < 4; ++k)
    for (int t = 0; t < 50; ++t)
      ct.points.push_back(projectInto(c, cam, corner[k] + (corner[(k + 1) % 4] - corner[k]) * (t / 50.0)));
  o.contours.push_back(ct);
  return o;
}

}  // namespace gw::test
