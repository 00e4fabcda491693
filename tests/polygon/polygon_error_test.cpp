// Errors of polygonal approximations (thesis 4.3.2): the O(1) chord sums
// against a brute-force sum, and the known values on simple shapes.
#include <gtest/gtest.h>

#include "polygon/polygon_error.hpp"
#include "polygon_fixtures.hpp"

namespace gw {
namespace {

double bruteE2(const std::vector<cv::Point2d>& p, int a, int b) {
  const int n = static_cast<int>(p.size());
  const cv::Point2d d = p[b] - p[a];
  double s = 0;
  for (int i = (a + 1) % n; i != b; i = (i + 1) % n) {
    const double c = d.x * (p[i].y - p[a].y) - d.y * (p[i].x - p[a].x);
    s += c * c / (d.x * d.x + d.y * d.y);
  }
  return s;
}

TEST(ChordCost, MatchesBruteForceOnEveryChord) {
  const auto pts = test::randomContour(7, 40);
  const ChordCost cost(pts);
  for (int a = 0; a < 40; a += 3)
    for (int b = 0; b < 40; ++b) {
      if (a == b) continue;
      SCOPED_TRACE(testing::Message() << "chord " << a << " -> " << b);
      EXPECT_NEAR(cost.e2(a, b), bruteE2(pts, a, b), 1e-6 * (1 + bruteE2(pts, a, b)));
    }
}

TEST(PolygonErrors, SquareApproximatedByItsCornersHasZeroError) {
  std::vector<int> corners;
  const auto pts = test::sampledPolygon({{0, 0}, {20, 0}, {20, 20}, {0, 20}}, 1.0, &corners);
  const PolygonErrors e = polygonErrors(pts, corners);
  EXPECT_EQ(e.n_d, 4);
  EXPECT_EQ(e.n_points, 80);
  EXPECT_DOUBLE_EQ(e.e2_px2, 0.0);
  EXPECT_DOUBLE_EQ(e.einf_px, 0.0);
  EXPECT_DOUBLE_EQ(e.eo, 4.0 / 80.0);  // Eo = n_d / N when E2 = 0
}

TEST(PolygonErrors, TriangleOfASquareKnownValues) {
  // Square 0..10 sampled every 1 px; drop corner (10,10): the points of the two
  // edges meeting there lie at distance |x + y - 10| / sqrt(2) from the diagonal.
  std::vector<int> corners;
  const auto pts = test::sampledPolygon({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 1.0, &corners);
  const PolygonErrors e = polygonErrors(pts, {corners[0], corners[1], corners[3]});
  double e2 = 0;
  for (int k = 1; k < 10; ++k) e2 += 2 * (k * k) / 2.0;  // (10,k) and (k,10): distance k/sqrt2
  e2 += 100 / 2.0;                                       // the corner itself: 10/sqrt2
  EXPECT_NEAR(e.e2_px2, e2, 1e-9);
  EXPECT_NEAR(e.einf_px, 10 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(e.eo, e2 * 3 / (40.0 * 40.0), 1e-12);
}

TEST(PolygonErrors, RejectsBadVertexLists) {
  const auto pts = test::randomContour(1, 20);
  EXPECT_THROW(polygonErrors(pts, {}), std::invalid_argument);
  EXPECT_THROW(polygonErrors(pts, {3, 2, 10}), std::invalid_argument);
  EXPECT_THROW(polygonErrors(pts, {0, 25}), std::invalid_argument);
}

TEST(PolygonErrors, FunctionNamesRoundTrip) {
  for (auto f : {PolygonErrorFunction::E2, PolygonErrorFunction::EInf, PolygonErrorFunction::Eo})
    EXPECT_EQ(polygonErrorFunctionFromName(name(f)), f);
  EXPECT_ANY_THROW(polygonErrorFunctionFromName("l1"));
}

}  // namespace
}  // namespace gw
