#include <gtest/gtest.h>

#include <cmath>

#include "support/test_support.hpp"
#include "tracking/contour_geometry.hpp"
#include "tracking_fixtures.hpp"

namespace gw {
namespace {

TEST(ContourGeometry, RectangleMomentsAreKnown) {
  const auto d = test::describePolygon(test::rotatedRect({50, 40}, 80, 20, 30));
  EXPECT_NEAR(d.moments.area_px2, 1600, 1e-6);
  EXPECT_NEAR(d.moments.centroid_px.x, 50, 1e-9);
  EXPECT_NEAR(d.moments.centroid_px.y, 40, 1e-9);
  // rotatedRect turns counter-clockwise on screen: -30 deg from +u towards +v.
  EXPECT_NEAR(d.moments.theta_min_rad * 180 / CV_PI, -30, 1e-6);
  EXPECT_NEAR(d.moments.inertia_min, 1600 * 20.0 * 20 / 12, 1e-3);
  EXPECT_NEAR(d.moments.inertia_max, 1600 * 80.0 * 80 / 12, 1e-3);
}

TEST(ContourGeometry, HolesAreSubtracted) {
  const auto d = test::describePolygon({{0, 0}, {100, 0}, {100, 100}, {0, 100}},
                                       {{{60, 40}, {80, 40}, {80, 60}, {60, 60}}});
  EXPECT_NEAR(d.moments.area_px2, 10000 - 400, 1e-6);
  EXPECT_NEAR(d.moments.centroid_px.x, (10000 * 50 - 400 * 70) / 9600.0, 1e-9);
  EXPECT_NEAR(d.moments.centroid_px.y, 50, 1e-9);
}

TEST(ContourGeometry, SkewnessSignPointsAwayFromTheHeavyEnd) {
  // Right triangle: mass concentrated at u = 0 (the long vertical side), tail towards +u.
  const auto d = test::describePolygon({{0, 0}, {90, 0}, {0, 30}});
  const double s = axisSkewness(d, d.moments.centroid_px, {1, 0});
  EXPECT_GT(s, 0.3);
  EXPECT_NEAR(axisSkewness(d, d.moments.centroid_px, {-1, 0}), -s, 1e-12);
  const auto r = test::describePolygon(test::rotatedRect({0, 0}, 80, 20, 10));
  EXPECT_NEAR(axisSkewness(r, r.moments.centroid_px, {1, 0}), 0.0, 1e-9);
}

TEST(ContourGeometry, LineMeetsSquareTwiceAndNearestPairIsKept) {
  const auto d = test::describePolygon({{0, 0}, {100, 0}, {100, 100}, {0, 100}});
  const auto hits = lineContourIntersections(d, {-10, 50}, {110, 50});
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_NEAR(hits[0].point_px.x, 0, 1e-9);
  EXPECT_NEAR(hits[1].point_px.x, 100, 1e-9);
  // Points given in reverse: each keeps its nearest intersection.
  const auto pair = nearestHitPair(d, {95, 50}, {3, 50});
  ASSERT_TRUE(pair);
  EXPECT_NEAR(pair->first.point_px.x, 100, 1e-9);
  EXPECT_NEAR(pair->second.point_px.x, 0, 1e-9);
  EXPECT_EQ(d.point(pair->first.loc), cv::Point2d(100, 50));
  EXPECT_FALSE(nearestHitPair(d, {-10, 150}, {110, 150}));                   // misses
  const auto through = lineContourIntersections(d, {-10, -10}, {110, 110});  // through two vertices
  EXPECT_EQ(through.size(), 2u);
}

// A pixel chain (every integer point of a 60 x 180 rectangle's border, as perception
// returns it) cut by lines through its vertices: along every row and column inside, and
// in both directions, the line meets the border exactly twice, at the known columns/rows.
// (Before the vertex sides were computed once per vertex, a row through two vertices of
// a vertical edge lost the hit there through rounding: "grasp line misses contour".)
TEST(ContourGeometry, LinesThroughPixelChainVerticesMeetItTwice) {
  std::vector<cv::Point2d> chain;
  for (int x = 171; x < 231; ++x) chain.emplace_back(x, 220);
  for (int y = 220; y < 400; ++y) chain.emplace_back(231, y);
  for (int x = 231; x > 171; --x) chain.emplace_back(x, 400);
  for (int y = 400; y > 220; --y) chain.emplace_back(171, y);
  const auto d = test::describePolygon(chain);
  for (int y = 221; y < 400; ++y)
    for (const double dx : {59.0, -59.0, 1.0}) {
      SCOPED_TRACE(::testing::Message() << "row " << y << " dx " << dx);
      const cv::Point2d a(dx > 0 ? 172 : 230, y);
      const auto hits = lineContourIntersections(d, a, a + cv::Point2d(dx, 0));
      ASSERT_EQ(hits.size(), 2u);
      EXPECT_NEAR(std::min(hits[0].point_px.x, hits[1].point_px.x), 171, 1e-9);
      EXPECT_NEAR(std::max(hits[0].point_px.x, hits[1].point_px.x), 231, 1e-9);
      EXPECT_TRUE(nearestHitPair(d, a, a + cv::Point2d(dx, 0)));
    }
  for (int x = 172; x < 231; ++x) {
    SCOPED_TRACE(::testing::Message() << "column " << x);
    const auto hits = lineContourIntersections(d, {double(x), 300}, {double(x), 250});
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[0].point_px.y, 400, 1e-9);  // sorted by t: the line runs up (-v)
    EXPECT_NEAR(hits[1].point_px.y, 220, 1e-9);
  }
}

TEST(ContourGeometry, ResamplingIsUniformAndCurvaturePeaksAtCorners) {
  const std::vector<cv::Point2d> sq{{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  const auto r = resampleByArcLength(sq, 40);
  ASSERT_EQ(r.points.size(), 40u);
  EXPECT_NEAR(r.perimeter_px, 400, 1e-9);
  EXPECT_NEAR(cv::norm(r.points[1] - r.points[0]), 10, 1e-9);
  EXPECT_NEAR(r.source_index[15], 1.5, 1e-9);
  const auto k = turningAngles(r.points, 2);
  EXPECT_NEAR(k[10], CV_PI / 2, 1e-9);  // corner (100,0) at sample 10: full 90 deg turn
  EXPECT_NEAR(k[11], CV_PI / 4, 1e-9);  // one sample after: half of it
  EXPECT_NEAR(k[5], 0, 1e-9);
}

}  // namespace
}  // namespace gw
