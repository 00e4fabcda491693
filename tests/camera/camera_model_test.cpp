// Projection <-> triangulation round trips (eq. 4.6-4.8, 4.14-4.15), OpenCV
// camera-matrix conversion and camera mounts (eq. 4.20).
#include <gtest/gtest.h>

#include <cmath>

#include "camera/camera_model.hpp"
#include "common/error.hpp"

namespace gw {
namespace {

TEST(CameraIntrinsics, FocalLengthInPixelsFollowsTsai) {
  CameraIntrinsics c;
  c.f_m = 0.008;
  c.ku = 1.1;
  c.du_m = 1e-5;
  c.kv = 0.9;
  c.dv_m = 2e-5;
  EXPECT_DOUBLE_EQ(c.fx_px(), 0.008 * 1.1 / 1e-5);
  EXPECT_DOUBLE_EQ(c.fy_px(), 0.008 * 0.9 / 2e-5);
  // eq. 4.14 for a point on the optical axis plus an X offset.
  auto p = project(c, Eigen::Vector3d(0.1, -0.05, 1.0));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, c.u0_px + c.fx_px() * 0.1, 1e-9);
  EXPECT_NEAR(p->y, c.v0_px - c.fy_px() * 0.05, 1e-9);
}

TEST(CameraIntrinsics, CameraMatrixRoundTrip) {
  const cv::Matx33d K(812.5, 0, 330.25, 0, 790.0, 241.75, 0, 0, 1);
  const CameraIntrinsics c = CameraIntrinsics::fromCameraMatrix(K, {640, 480}, 5e-6);
  EXPECT_DOUBLE_EQ(c.du_m, 5e-6);
  EXPECT_EQ(c.width_px, 640);
  EXPECT_EQ(c.height_px, 480);
  const cv::Matx33d back = c.toCameraMatrix();
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(back.val[i], K.val[i], 1e-9) << i;
  EXPECT_NO_THROW(c.validate());
  const Eigen::Matrix3d Ke = c.K();
  EXPECT_NEAR(Ke(0, 0), 812.5, 1e-9);
  EXPECT_NEAR(Ke(1, 2), 241.75, 1e-9);
}

TEST(CameraIntrinsics, BadCameraMatricesAreRefused) {
  EXPECT_THROW(CameraIntrinsics::fromCameraMatrix(cv::Matx33d(-1, 0, 1, 0, 1, 1, 0, 0, 1), {10, 10}),
               ParameterError);
  EXPECT_THROW(CameraIntrinsics::fromCameraMatrix(cv::Matx33d(500, 3, 1, 0, 500, 1, 0, 0, 1), {10, 10}),
               ParameterError);
  EXPECT_THROW(CameraIntrinsics::fromCameraMatrix(cv::Matx33d(500, 0, 1, 0, 500, 1, 0, 0, 2), {10, 10}),
               ParameterError);
  CameraIntrinsics c;
  c.f_m = std::nan("");
  EXPECT_THROW(c.validate("left"), ParameterError);
  try {
    c.validate("left");
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("left: f_m"), std::string::npos) << e.what();
  }
}

TEST(CameraIntrinsics, NormalizedCoordinatesInvert) {
  const CameraIntrinsics c =
      CameraIntrinsics::fromCameraMatrix(cv::Matx33d(700, 0, 300, 0, 650, 200, 0, 0, 1), {640, 480});
  const cv::Point2d p(123.25, 456.5);
  const cv::Point2d x = c.normalized(p);
  EXPECT_NEAR(x.x, (123.25 - 300) / 700, 1e-12);
  EXPECT_NEAR(x.y, (456.5 - 200) / 650, 1e-12);
  const cv::Point2d q = c.pixel(x);
  EXPECT_NEAR(q.x, p.x, 1e-9);
  EXPECT_NEAR(q.y, p.y, 1e-9);
}

TEST(Projection, BehindTheCameraIsRejected) {
  CameraIntrinsics c;
  EXPECT_FALSE(project(c, Eigen::Vector3d(0, 0, 0)));
  EXPECT_FALSE(project(c, Eigen::Vector3d(0, 0, -1)));
  EXPECT_FALSE(project(c, Eigen::Vector3d(std::nan(""), 0, 1)));
}

TEST(CameraMount, TransformFollowsEquation420) {
  const CameraMount m{0.01, -0.02, 0.1, 0.3};
  const Eigen::Isometry3d cMe = m.cMe();
  EXPECT_NEAR(cMe(0, 0), std::cos(0.3), 1e-12);
  EXPECT_NEAR(cMe(0, 1), -std::sin(0.3), 1e-12);
  EXPECT_NEAR(cMe(1, 0), std::sin(0.3), 1e-12);
  EXPECT_NEAR(cMe(0, 3), 0.01, 1e-12);
  EXPECT_NEAR(cMe(2, 3), 0.1, 1e-12);
  EXPECT_TRUE((m.eMc() * cMe).isApprox(Eigen::Isometry3d::Identity(), 1e-12));
  const CameraMount back = CameraMount::fromCMe(cMe);
  EXPECT_NEAR(back.alpha_rad, 0.3, 1e-12);
  EXPECT_NEAR(back.ty_m, -0.02, 1e-12);
  Eigen::Isometry3d tilted = cMe;
  tilted.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_THROW(CameraMount::fromCMe(tilted), ParameterError);
}

TEST(StereoCalibration, SymmetricHeadMatchesEquation45) {
  const auto s = StereoCalibration::symmetric(CameraIntrinsics{}, 0.12, 0.1);
  // ^r x_l = {-b, 0, 0, 0, 0, 0}
  const Eigen::Isometry3d rMl = s.rMl();
  EXPECT_NEAR(rMl.translation().x(), -0.12, 1e-12);
  EXPECT_NEAR(rMl.translation().y(), 0, 1e-12);
  EXPECT_NEAR(rMl.translation().z(), 0, 1e-12);
  EXPECT_NEAR(s.mountBaseline_m(), 0.12, 1e-12);
  EXPECT_NEAR(s.left_mount.centreInEndEffector().z(), -0.1, 1e-12);
  EXPECT_NO_THROW(s.validate());
}

struct RoundTripCase {
  double X, Y, Z;  // point in the end-effector frame, metres
  double fl, fr;   // focal lengths of left/right camera, pixels
  double dv0;      // principal point offset of the right camera, pixels
};

void PrintTo(const RoundTripCase& c, std::ostream* os) {
  *os << "P_e (" << c.X << ", " << c.Y << ", " << c.Z << ") m, f " << c.fl << "/" << c.fr << " px, dv0 "
      << c.dv0 << " px";
}

class ProjectionTriangulation : public ::testing::TestWithParam<RoundTripCase> {};

TEST_P(ProjectionTriangulation, RoundTrip) {
  const RoundTripCase k = GetParam();
  SCOPED_TRACE(::testing::Message() << "P_e = (" << k.X << ", " << k.Y << ", " << k.Z << ") fl=" << k.fl
                                    << " fr=" << k.fr);
  StereoCalibration s = StereoCalibration::symmetric(CameraIntrinsics::ideal({640, 480}, k.fl), 0.1, 0.05);
  s.right = CameraIntrinsics::fromCameraMatrix(
      cv::Matx33d(k.fr, 0, 319.5 + k.dv0, 0, k.fr * 1.01, 239.5 - k.dv0, 0, 0, 1), {640, 480});
  const Eigen::Vector3d P_e(k.X, k.Y, k.Z);
  auto pl = projectFromEndEffector(s, CameraSide::Left, P_e);
  auto pr = projectFromEndEffector(s, CameraSide::Right, P_e);
  ASSERT_TRUE(pl && pr);
  const StereoPoint sp = triangulate(s, *pl, *pr);
  ASSERT_TRUE(sp.valid);
  EXPECT_GT(sp.disparity, 0);
  const Eigen::Vector3d P_l = s.left_mount.cMe() * P_e;
  const Eigen::Vector3d P_r = s.right_mount.cMe() * P_e;
  EXPECT_LT((sp.P_l_m - P_l).norm(), 1e-9 * (1 + P_l.norm()));
  EXPECT_LT((sp.P_r_m - P_r).norm(), 1e-9 * (1 + P_r.norm()));
  // Reprojection gives back the pixels.
  auto ql = project(s.left, sp.P_l_m);
  auto qr = project(s.right, sp.P_r_m);
  ASSERT_TRUE(ql && qr);
  EXPECT_NEAR(ql->x, pl->x, 1e-6);
  EXPECT_NEAR(ql->y, pl->y, 1e-6);
  EXPECT_NEAR(qr->x, pr->x, 1e-6);
  EXPECT_NEAR(qr->y, pr->y, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Sweep, ProjectionTriangulation,
                         ::testing::Values(RoundTripCase{0, 0, 0.3, 800, 800, 0},
                                           RoundTripCase{0.05, -0.03, 0.25, 800, 800, 0},
                                           RoundTripCase{-0.1, 0.08, 0.6, 600, 600, 0},
                                           RoundTripCase{0.02, 0.02, 1.5, 1000, 950, 3},
                                           RoundTripCase{-0.2, -0.1, 0.9, 700, 720, -5},
                                           RoundTripCase{0.0, 0.15, 3.0, 1200, 1180, 1.5}),
                         [](const auto& info) { return "point" + std::to_string(info.index); });

TEST(Triangulation, IdenticalCamerasReduceToEquation46) {
  const CameraIntrinsics c = CameraIntrinsics::ideal({640, 480}, 800);
  const auto s = StereoCalibration::symmetric(c, 0.12, 0.0);
  const cv::Point2d pl(350, 200), pr(310, 200);
  const StereoPoint sp = triangulate(s, pl, pr);
  ASSERT_TRUE(sp.valid);
  // Z = b F_u / (d_u |disparity|)
  EXPECT_NEAR(sp.P_l_m.z(), 0.12 * c.Fu_m() / (c.du_m * 40.0), 1e-12);
  EXPECT_NEAR(sp.disparity_px, 40.0, 1e-12);
  EXPECT_FALSE(triangulate(s, pl, pl).valid);  // zero disparity
}

TEST(Pose, XyzYaw) {
  const Eigen::Isometry3d T = poseXyzYaw(1, 2, 3, 2.5);
  EXPECT_NEAR(yawOf(T), 2.5, 1e-12);
  EXPECT_NEAR(T.translation().y(), 2, 1e-12);
}

}  // namespace
}  // namespace gw
