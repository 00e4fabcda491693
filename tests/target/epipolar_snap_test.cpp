// snapToEpipolarRows (target/stereo_pairing.hpp): the right grasp points move along the
// right contour onto the rows of the left points (parallel head), only where the
// contour is steep and the move is small. Known answers on a pixel-chain rectangle.
#include <gtest/gtest.h>

#include "target/stereo_pairing.hpp"

namespace gw {
namespace {

StereoCalibration snapRig() {
  return StereoCalibration::symmetric(CameraIntrinsics::ideal({640, 480}, 800), 0.12, 0.0);
}

/// Every integer border point of the rectangle [u0, u1] x [v0, v1] (as perception traces it).
ObjectDescription pixelRect(int u0, int u1, int v0, int v1) {
  Contour ct;
  for (int x = u0; x < u1; ++x) ct.points.emplace_back(x, v0);
  for (int y = v0; y < v1; ++y) ct.points.emplace_back(u1, y);
  for (int x = u1; x > u0; --x) ct.points.emplace_back(x, v1);
  for (int y = v1; y > v0; --y) ct.points.emplace_back(u0, y);
  ObjectDescription o;
  o.contours.push_back(ct);
  return o;
}

// The landmark scene at 165 deg: a horizontal grasp across a tall rectangle; the external
// tracking put the right points 4 px above the left rows (a vertical disparity).
TEST(EpipolarSnap, PointsOnSteepEdgesMoveOntoTheLeftRows) {
  const ObjectDescription right = pixelRect(171, 231, 220, 400);
  const std::array<cv::Point2d, 2> left = {cv::Point2d(471, 313.5), cv::Point2d(411, 313.5)};
  std::array<cv::Point2d, 2> r = {cv::Point2d(231, 309.5), cv::Point2d(171, 309.5)};
  EXPECT_EQ(snapToEpipolarRows(snapRig(), left, right, r), 2);
  EXPECT_NEAR(cv::norm(r[0] - cv::Point2d(231, 313.5)), 0, 1e-9);
  EXPECT_NEAR(cv::norm(r[1] - cv::Point2d(171, 313.5)), 0, 1e-9);
  EXPECT_NEAR(stereoPairingCost(snapRig(), left, r), 0, 1e-9);
  // Already on the rows: nothing moves.
  EXPECT_EQ(snapToEpipolarRows(snapRig(), left, right, r), 0);
}

TEST(EpipolarSnap, PointsOnEdgesAlongTheRowsOrTooFarStay) {
  const ObjectDescription right = pixelRect(171, 231, 220, 400);
  // Vertical grasp: the points are on the top and bottom edges, which run along the rows.
  const std::array<cv::Point2d, 2> left = {cv::Point2d(320, 222), cv::Point2d(320, 398)};
  std::array<cv::Point2d, 2> r = {cv::Point2d(200, 220), cv::Point2d(200, 400)};
  EXPECT_EQ(snapToEpipolarRows(snapRig(), left, right, r), 0);
  EXPECT_EQ(r[0], cv::Point2d(200, 220));
  EXPECT_EQ(r[1], cv::Point2d(200, 400));
  // Horizontal grasp 60 px long whose left rows are 20 px away: more than max(1.5, 6) px.
  const std::array<cv::Point2d, 2> far_left = {cv::Point2d(470, 330), cv::Point2d(411, 330)};
  std::array<cv::Point2d, 2> f = {cv::Point2d(231, 310), cv::Point2d(171, 310)};
  EXPECT_EQ(snapToEpipolarRows(snapRig(), far_left, right, f), 0);
  EXPECT_EQ(f[0], cv::Point2d(231, 310));
  // No object: nothing moves.
  EXPECT_EQ(snapToEpipolarRows(snapRig(), far_left, ObjectDescription{}, f), 0);
}

}  // namespace
}  // namespace gw
