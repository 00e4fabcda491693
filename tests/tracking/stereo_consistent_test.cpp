// Stereo-consistent external tracking (trackExternal with a pairing cost): on a rectangle
// the moments give two solutions (the 180 deg axis ambiguity, thesis 5.3.2), both stable;
// the pairing cost, not the quality, picks the one whose points lie on the left points' rows.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "grasp/grasp.hpp"
#include "tracking/grasp_tracker.hpp"
#include "tracking/moments_translator.hpp"
#include "tracking_fixtures.hpp"

namespace gw {
namespace {

/// A 200 x 60 px rectangle, u 100..300, v 100..160 (centroid (200, 130)), 1 px samples.
ObjectDescription rowRectangle() {
  return test::describePolygon({{100, 100}, {300, 100}, {300, 160}, {100, 160}}, {}, 1.0);
}

/// The left grasp across the short edges, 10 px above the centroid's row: v = 120.
TrackingResult rowGraspLeft() {
  TrackingResult left;
  auto obj = std::make_shared<const ObjectDescription>(rowRectangle());
  const GraspPoints g = test::graspAcross(*obj, 0, -10);
  left.has_grasp = true;
  left.grasp = makeGrasp(*obj, g.p1, g.p2, GraspParams{});
  left.object = obj;
  return left;
}

/// A pairing cost that wants both right points on row `v_px` (a parallel head: the rows).
PairingCost wantsRow(double v_px) {
  return [v_px](const cv::Point2d& a, const cv::Point2d& b) {
    return std::abs(a.y - v_px) + std::abs(b.y - v_px);
  };
}

TEST(StereoConsistentTracking, TheRectangleHasTwoStableSolutionsOnMirroredRows) {
  const TrackingResult left = rowGraspLeft();
  ASSERT_NEAR(left.grasp.p1_px.y, 120, 1.0);
  ASSERT_NEAR(left.grasp.p2_px.y, 120, 1.0);
  const MomentsTranslator tr;
  const ExternalTrackingResult r = trackExternal(left, rowRectangle(), tr, GraspParams{}, 1, true);
  ASSERT_TRUE(r.has_grasp) << r.message;
  ASSERT_EQ(r.translation.alternatives.size(), 1u);  // the mirrored solution
  const double v_primary = r.translation.grasp.points.p1_px.y;
  const double v_mirror = r.translation.alternatives[0].points.p1_px.y;
  EXPECT_NEAR(std::abs(v_primary - v_mirror), 20, 1.5);  // rows 120 and 140
}

class StereoConsistentRow : public ::testing::TestWithParam<double> {};

TEST_P(StereoConsistentRow, ThePairingCostChoosesTheSolutionOnTheWantedRow) {
  const double row_px = GetParam();
  const MomentsTranslator tr;
  const ExternalTrackingResult r =
      trackExternal(rowGraspLeft(), rowRectangle(), tr, GraspParams{}, 1, true, wantsRow(row_px));
  ASSERT_TRUE(r.has_grasp) << r.message;
  EXPECT_NEAR(r.grasp.p1_px.y, row_px, 1.0);
  EXPECT_NEAR(r.grasp.p2_px.y, row_px, 1.0);
  EXPECT_EQ(r.status, TrackingStatus::Tracked);
}

INSTANTIATE_TEST_SUITE_P(BothRows, StereoConsistentRow, ::testing::Values(120.0, 140.0));

TEST(StereoConsistentTracking, CandidatesEquallyBeyondTheToleranceAreRankedByTheCostToo) {
  // Criteria no grasp on the rectangle passes (alpha above 180 deg is impossible): every
  // candidate fails one criterion; with tolerance 0 both are beyond it by one, so the cost
  // still decides; the failed count is reported.
  GraspParams gp;
  gp.alpha_deg = 181;
  const MomentsTranslator tr;
  const ExternalTrackingResult r =
      trackExternal(rowGraspLeft(), rowRectangle(), tr, gp, 0, true, wantsRow(140));
  ASSERT_TRUE(r.has_grasp) << r.message;
  EXPECT_NEAR(r.grasp.p1_px.y, 140, 1.0);
  EXPECT_EQ(r.status, TrackingStatus::Unstable);
}

}  // namespace
}  // namespace gw
