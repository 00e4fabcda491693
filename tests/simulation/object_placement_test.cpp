// Moving an object of the simulated world by a motion of its image (the squeeze of a
// closing gripper): known answers for a camera looking straight at the object plane,
// and SimulatedWorld::placeObject with rewind.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "simulation/simulated_world.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

CameraIntrinsics camera() {
  CameraIntrinsics c;
  c.width_px = 640;
  c.height_px = 480;
  c.u0_px = 320;
  c.v0_px = 240;
  c.f_m = 0.008;
  c.du_m = c.dv_m = 1e-5;  // 800 px focal length
  return c;
}

PlanarObject square() {
  PlanarObject o = PlanarObject::rectangle("square", 0.04, 0.04);
  o.x_m = 0.01;
  o.y_m = -0.02;
  o.yaw_rad = 0.3;
  o.depth_m = 0.5;
  return o;
}

TEST(ObjectPlacement, TheIdentityMotionKeepsThePlacement) {
  const PlanarObject o = square();
  const auto p =
      placementAfterImageMotion(o, Eigen::Isometry3d::Identity(), camera(), [](cv::Point2d q) { return q; });
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x_m, o.x_m, 1e-12);
  EXPECT_NEAR(p->y_m, o.y_m, 1e-12);
  EXPECT_NEAR(p->yaw_rad, o.yaw_rad, 1e-12);
}

TEST(ObjectPlacement, AnImageShiftIsAPlaneShiftScaledByDepthOverFocal) {
  // 16 px along u at 0.5 m with an 800 px focal length: 1 cm along X_w.
  const PlanarObject o = square();
  const auto p = placementAfterImageMotion(o, Eigen::Isometry3d::Identity(), camera(),
                                           [](cv::Point2d q) { return q + cv::Point2d(16, -8); });
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x_m, o.x_m + 0.01, 1e-12);
  EXPECT_NEAR(p->y_m, o.y_m - 0.005, 1e-12);
  EXPECT_NEAR(p->yaw_rad, o.yaw_rad, 1e-12);
}

TEST(ObjectPlacement, AnImageRotationAboutTheOriginsImageTurnsTheObject) {
  const PlanarObject o = square();
  const Eigen::Isometry3d wMc = Eigen::Isometry3d::Identity();
  const Eigen::Matrix3d H = objectToImageHomography(o, wMc, camera());
  const Eigen::Vector3d c = H * Eigen::Vector3d(0, 0, 1);
  const cv::Point2d pivot(c.x() / c.z(), c.y() / c.z());
  const double a = 20 * M_PI / 180;
  const auto p = placementAfterImageMotion(o, wMc, camera(), [&](cv::Point2d q) {
    const cv::Point2d d = q - pivot;
    return pivot + cv::Point2d(std::cos(a) * d.x - std::sin(a) * d.y, std::sin(a) * d.x + std::cos(a) * d.y);
  });
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x_m, o.x_m, 1e-12);
  EXPECT_NEAR(p->y_m, o.y_m, 1e-12);
  EXPECT_NEAR(p->yaw_rad, o.yaw_rad + a, 1e-12);  // +u towards +v is +X_w towards +Y_w here
}

TEST(ObjectPlacement, PlaceObjectMovesItAndRewindPutsItBack) {
  Scene s = loadScene(test::sourceDir() + "/samples/scenes/default.json");
  SimulatedWorld w(s);
  const PlanarObject before = w.scene().objects[0];
  w.placeObject(0, Placement{before.x_m + 0.01, before.y_m, before.yaw_rad + 0.1});
  EXPECT_DOUBLE_EQ(w.scene().objects[0].x_m, before.x_m + 0.01);
  EXPECT_DOUBLE_EQ(w.scene().objects[0].yaw_rad, before.yaw_rad + 0.1);
  EXPECT_THROW(w.placeObject(99, Placement{}), ParameterError);
  EXPECT_THROW(w.placeObject(0, Placement{NAN, 0, 0}), ParameterError);
  w.rewind();
  EXPECT_DOUBLE_EQ(w.scene().objects[0].x_m, before.x_m);
  EXPECT_DOUBLE_EQ(w.scene().objects[0].yaw_rad, before.yaw_rad);
}

}  // namespace
}  // namespace gw
