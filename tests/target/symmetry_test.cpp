// Gripper symmetry in the target generator and the stereo pairing of the grasp points:
// known answers on a synthetic rectangle.
#include <gtest/gtest.h>

#include "stereo_rig.hpp"
#include "target/stereo_pairing.hpp"
#include "target/target_generator.hpp"

namespace gw {
namespace {

using test::idealRig;
using test::projectInto;
using test::rectObject;

// Rectangle 3 cm (X) x 6 cm (Y) centred at C, grasped horizontally 1 cm above its centre
// (p1 left, p2 right). The thesis's base, the top side 2 cm away, would turn the object by
// 180 deg (p1 onto the right target); the far side (4 cm) needs no turn: it is chosen.
// Landmark along +X at y = 8 cm, depth 0.4 m, bottom border (V_lnn = -Y).
TEST(GripperSymmetry, TheFarSideIsTakenWhenTheThesisBaseNeedsHalfATurn) {
  const StereoCalibration c = idealRig();
  const LandmarkSegment lm = test::landmarkOf(c, {-0.04, 0.08, 0.4}, {0.04, 0.08, 0.4});
  const Eigen::Vector3d C(0.0, -0.01, 0.45);
  TargetInput in;
  in.grasp_valid = in.new_grasp = true;
  ObjectDescription obj[2];
  for (int cam = 0; cam < 2; ++cam) {
    in.grasp_px[cam] = {projectInto(c, cam, C + Eigen::Vector3d(-0.015, -0.01, 0)),
                        projectInto(c, cam, C + Eigen::Vector3d(0.015, -0.01, 0))};
    obj[cam] = rectObject(c, cam, C, 0.03, 0.06);
    in.objects[cam] = &obj[cam];
  }
  const TargetResult r = computeTarget(in, c, lm, TargetParams{});
  ASSERT_EQ(r.status, TargetStatus::Ok) << r.message;
  EXPECT_TRUE(r.far_base);
  EXPECT_NEAR(r.rotation_deg, 0.0, 1e-6);
  EXPECT_NEAR(std::abs(r.alternative_rotation_deg), 180.0, 1e-6);
  EXPECT_TRUE(r.alternative_feasible);
  EXPECT_NEAR(r.d_lng_m, 0.04, 1e-9);
  EXPECT_NEAR(r.h_bb_m, 0.06, 1e-9);
  for (int cam = 0; cam < 2; ++cam) {
    SCOPED_TRACE(cam);
    EXPECT_NEAR(cv::norm(r.target_px[cam][0] - projectInto(c, cam, {-0.015, 0.04, 0.4})), 0, 1e-6);
    EXPECT_NEAR(cv::norm(r.target_px[cam][1] - projectInto(c, cam, {0.015, 0.04, 0.4})), 0, 1e-6);
    // The box still stands on the landmark line and extends into the free space.
    EXPECT_NEAR(cv::norm(r.target_box_px[cam][0] - projectInto(c, cam, {-0.015, 0.08, 0.4})), 0, 1e-6);
    EXPECT_NEAR(cv::norm(r.target_box_px[cam][2] - projectInto(c, cam, {0.015, 0.02, 0.4})), 0, 1e-6);
  }
}

TEST(StereoPairing, SwappedRightPointsAreDetected) {
  const StereoCalibration c = idealRig();
  const std::array<cv::Point2d, 2> l_slanted = {cv::Point2d(300, 200), cv::Point2d(380, 230)};
  const std::array<cv::Point2d, 2> r_slanted = {cv::Point2d(180, 200), cv::Point2d(260, 230)};
  EXPECT_FALSE(rightGraspSwapped(c, l_slanted, r_slanted));
  EXPECT_TRUE(rightGraspSwapped(c, l_slanted, {r_slanted[1], r_slanted[0]}));
  EXPECT_NEAR(stereoPairingCost(c, l_slanted, r_slanted), 0.0, 1e-9);
  // Horizontal grasp line: same rows either way; the disparities tell.
  const std::array<cv::Point2d, 2> l_flat = {cv::Point2d(300, 240), cv::Point2d(380, 240)};
  const std::array<cv::Point2d, 2> r_flat = {cv::Point2d(180, 240), cv::Point2d(260, 240)};
  EXPECT_FALSE(rightGraspSwapped(c, l_flat, r_flat));
  EXPECT_TRUE(rightGraspSwapped(c, l_flat, {r_flat[1], r_flat[0]}));
  EXPECT_NEAR(stereoPairingCost(c, l_flat, {r_flat[1], r_flat[0]}), 160.0, 1e-9);
  // Non-finite points never trigger a swap.
  EXPECT_FALSE(rightGraspSwapped(c, l_flat, {cv::Point2d(NAN, 240), r_flat[0]}));
}

}  // namespace
}  // namespace gw
