// Sub-sample grasp points of the external tracking (trackExternal, subsample): the right grasp
// points are the translated grasp line's crossings of the contour polyline, so a shape moved
// by a fraction of its sample spacing moves them by that fraction, where the nearest contour
// sample moves by 0 or by a whole spacing.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "grasp/grasp.hpp"
#include "tracking/grasp_tracker.hpp"
#include "tracking/moments_translator.hpp"
#include "tracking_fixtures.hpp"

namespace gw {
namespace {

constexpr double kSpacingPx = 4.0;

/// A 200 x 60 px rectangle from u = x0 whose long edges are sampled on a fixed grid of u
/// (multiples of 4 px, as a contour traced from pixels and sampled again in every frame):
/// moving it along u moves its short edges, not the samples of its long edges.
ObjectDescription gridSampledRectangle(double x0) {
  const double x1 = x0 + 200;
  std::vector<cv::Point2d> outline{{x0, 100}};
  const double first = std::floor(x0 / kSpacingPx) * kSpacingPx + kSpacingPx;
  for (double u = first; u < x1 - 1e-9; u += kSpacingPx) outline.emplace_back(u, 100);
  outline.emplace_back(x1, 100);
  outline.emplace_back(x1, 160);
  for (double u = std::ceil(x1 / kSpacingPx) * kSpacingPx - kSpacingPx; u > x0 + 1e-9; u -= kSpacingPx)
    outline.emplace_back(u, 160);
  outline.emplace_back(x0, 160);
  return test::describePolygon(outline, {}, 1000.0);  // no densifying: the samples above
}

/// The left grasp: across the long edges through the centroid (u = 200, a grid sample).
TrackingResult leftGrasp() {
  TrackingResult left;
  auto obj = std::make_shared<const ObjectDescription>(gridSampledRectangle(100));
  const GraspPoints g = test::graspAcross(*obj, 90);
  left.has_grasp = true;
  left.grasp = makeGrasp(*obj, g.p1, g.p2, GraspParams{});
  left.object = obj;
  return left;
}

class SubsamplePoints : public ::testing::TestWithParam<double> {};

TEST_P(SubsamplePoints, ARightShapeMovedByAFractionOfASampleMovesThePointsByThatFraction) {
  const double shift_px = GetParam();
  const TrackingResult left = leftGrasp();
  ASSERT_NEAR(left.grasp.p1_px.x, 200, 1e-9);
  ASSERT_NEAR(left.grasp.p2_px.x, 200, 1e-9);
  const ObjectDescription right = gridSampledRectangle(100 + shift_px);
  const MomentsTranslator tr;
  const ExternalTrackingResult on = trackExternal(left, right, tr, GraspParams{}, 7, true);
  const ExternalTrackingResult off = trackExternal(left, right, tr, GraspParams{}, 7, false);
  ASSERT_TRUE(on.has_grasp) << on.message;
  ASSERT_TRUE(off.has_grasp) << off.message;
  for (const cv::Point2d& p : {on.grasp.p1_px, on.grasp.p2_px}) {
    EXPECT_NEAR(p.x - 200, shift_px, 1e-6);  // the centroid's shift: the translated line's
    EXPECT_TRUE(std::abs(p.y - 100) < 1e-9 || std::abs(p.y - 160) < 1e-9);  // on a long edge
  }
  // The nearest sample: a whole number of spacings away, not the fraction.
  for (const cv::Point2d& p : {off.grasp.p1_px, off.grasp.p2_px}) {
    const double moved = (p.x - 200) / kSpacingPx;
    EXPECT_NEAR(moved, std::round(moved), 1e-9);
    EXPECT_GT(std::abs(p.x - 200 - shift_px), 0.25);
  }
  // The evaluation is the nearest samples' in both cases (thesis 5.3.3's p'_g).
  EXPECT_EQ(on.grasp.p1_loc, off.grasp.p1_loc);
  EXPECT_EQ(on.grasp.eval.failed_count, off.grasp.eval.failed_count);
}

INSTANTIATE_TEST_SUITE_P(Shifts, SubsamplePoints, ::testing::Values(0.3, 1.1, 2.5, 3.7));

}  // namespace
}  // namespace gw
