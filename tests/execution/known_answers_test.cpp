// Known answers of the execution simulator (execution.hpp): a disc never
// rotates; a square turned 20 deg turns onto a face with little friction and
// holds without turning with much; pads on inclined faces slide when the
// normal leaves the cone; a U squeezed on its inner walls is blocked.
#include <gtest/gtest.h>

#include "exec_shapes.hpp"
#include "execution/execution.hpp"

namespace gw {
namespace {

using test::kC;

using test::discPoly;
using test::runGrasp;
using test::squarePoly;

struct DiscCase {
  double angle_deg, mu, jaw_px;
};
class DiscNeverRotates : public ::testing::TestWithParam<DiscCase> {};

TEST_P(DiscNeverRotates, HoldsWithoutTurning) {
  const auto c = GetParam();
  const auto r = runGrasp({discPoly(kC, 50)}, kC + cv::Point2d(0.3, -0.2), c.angle_deg, 120, c.jaw_px, c.mu);
  EXPECT_EQ(r.outcome, ExecutionOutcome::Holds) << r.message;
  EXPECT_DOUBLE_EQ(r.pose.rotation_deg, 0.0);
  EXPECT_NEAR(r.final_opening_px, 100, 0.1);
  EXPECT_GT(r.epsilon, 0);
}
INSTANTIATE_TEST_SUITE_P(Angles, DiscNeverRotates,
                         ::testing::Values(DiscCase{0, 0.05, 10}, DiscCase{33, 0.05, 10},
                                           DiscCase{90, 0.5, 30}, DiscCase{-71, 0.0, 4},
                                           DiscCase{145, 1.0, 80}, DiscCase{12, 0.2, 200}));

struct SquareCase {
  double jaw_px;  ///< 300: pads wider than the square (corners); 10: narrow pads on two faces
  double mu;
  bool turns;
};
class SquareAt20 : public ::testing::TestWithParam<SquareCase> {};

TEST_P(SquareAt20, TurnsOntoAFaceOrHoldsAsItIs) {
  const auto c = GetParam();
  const auto r = runGrasp({squarePoly(kC, 100, 20)}, kC, 0, 200, c.jaw_px, c.mu);
  ASSERT_EQ(r.outcome, ExecutionOutcome::Holds) << r.message;
  if (c.turns && c.jaw_px > 100) {
    // Corners on the pads: it turns until a face lies flat on them.
    EXPECT_NEAR(r.pose.rotation_deg, -20, 0.5);
    EXPECT_NEAR(r.final_opening_px, 100, 0.5);
  } else if (c.turns) {
    // Pad ends on two faces: it turns until the faces' normals enter the cone, 20 - atan(mu) deg.
    EXPECT_LE(r.pose.rotation_deg, -(20 - std::atan(c.mu) * kRadToDeg) + 0.5);
    EXPECT_GE(r.pose.rotation_deg, -20.5);
    EXPECT_NEAR(r.final_opening_px, 100, 1.0);
  } else {
    EXPECT_DOUBLE_EQ(r.pose.rotation_deg, 0.0);
    EXPECT_GT(r.final_opening_px, 106);
  }
  for (const auto& k : r.contacts) EXPECT_TRUE(std::isfinite(k.normal.x) && std::isfinite(k.normal.y));
}
INSTANTIATE_TEST_SUITE_P(PadsAndFriction, SquareAt20,
                         ::testing::Values(SquareCase{300, 0.05, true}, SquareCase{300, 1.0, false},
                                           SquareCase{10, 0.05, true}, SquareCase{10, 1.0, false}));

TEST(SquareAt20, WidePadsTouchTwoOppositeCornersOnALineAt25Deg) {
  const auto r = runGrasp({squarePoly(kC, 100, 20)}, kC, 0, 200, 300, 1.0);
  ASSERT_EQ(r.contacts.size(), 2u);
  const cv::Point2d l = r.contacts[1].point_px - r.contacts[0].point_px;
  EXPECT_NEAR(std::abs(std::atan2(l.y, l.x)) * kRadToDeg, 25, 1e-6);
  EXPECT_TRUE(r.contacts[0].on_pad_face);
}

TEST(SquareAt20, NarrowPadsTouchTwoFacesWithNormalsAt20Deg) {
  const auto r = runGrasp({squarePoly(kC, 100, 20)}, kC, 0, 200, 10, 1.0);
  ASSERT_EQ(r.contacts.size(), 2u);
  for (const auto& k : r.contacts) {
    EXPECT_FALSE(k.on_pad_face);
    EXPECT_NEAR(std::acos(std::abs(k.normal.x)) * kRadToDeg, 20, 1e-6);
  }
}

TEST(SquareAt20, InsideA45DegConeOutsideA3DegOne) {
  for (const double jaw : {300.0, 10.0}) {
    EXPECT_EQ(runGrasp({squarePoly(kC, 100, 20)}, kC, 0, 200, jaw, 1.0).pose.rotation_deg, 0.0) << jaw;
    EXPECT_LT(runGrasp({squarePoly(kC, 100, 20)}, kC, 0, 200, jaw, std::tan(3 * kDegToRad)).pose.rotation_deg,
              -5.0)
        << jaw;
  }
}

struct FaceCase {
  double face_deg, cone_deg;
};
class InclinedFaces : public ::testing::TestWithParam<FaceCase> {};

TEST_P(InclinedFaces, NarrowPadsSlideWhenTheNormalLeavesTheCone) {
  const auto c = GetParam();
  const auto poly = test::trapezoidPoly(kC, 120, 100, c.face_deg);
  const auto r = runGrasp({poly}, kC, 0, 200, 8, std::tan(c.cone_deg * kDegToRad));
  if (c.face_deg < c.cone_deg) {
    EXPECT_EQ(r.outcome, ExecutionOutcome::Holds) << r.message;
    EXPECT_NEAR(cv::norm(r.pose.translation_px), 0, 1e-9);
  } else {
    EXPECT_EQ(r.outcome, ExecutionOutcome::Slips) << r.message;
  }
}
INSTANTIATE_TEST_SUITE_P(FaceVsCone, InclinedFaces,
                         ::testing::Values(FaceCase{5, 10}, FaceCase{15, 20}, FaceCase{15, 10},
                                           FaceCase{25, 10}, FaceCase{8, 5}));

TEST(Approach, AUGrippedOnItsInnerWallsBySqueezingIsBlocked) {
  // Inner walls at u = 200 -+ 20; a squeeze there opens to 40 + 2 * 5 px: the jaws land on the arms.
  const auto r = runGrasp({test::uPoly(kC, 40, 20, 100, 20)}, kC, 0, 50, 10, 0.2);
  EXPECT_EQ(r.outcome, ExecutionOutcome::Blocked);
  EXPECT_NE(r.blocked_by.find("on the object at its pre-grasp position"), std::string::npos) << r.blocked_by;
}

TEST(Approach, AUGrippedAcrossBothArmsHolds) {
  const auto r = runGrasp({test::uPoly(kC, 40, 20, 100, 20)}, kC, 0, 100, 10, 0.2);
  EXPECT_EQ(r.outcome, ExecutionOutcome::Holds) << r.message;
  EXPECT_NEAR(r.final_opening_px, 80, 0.5);
}

TEST(Approach, AnObjectWiderThanTheOpeningMissesOrIsBlocked) {
  const auto r = runGrasp({squarePoly(kC, 100, 0)}, kC, 0, 60, 10, 0.5);
  EXPECT_TRUE(r.outcome == ExecutionOutcome::Blocked || r.outcome == ExecutionOutcome::Misses);
  EXPECT_FALSE(r.blocked_by.empty());
}

TEST(Approach, OpeningBeyondTheStrokeIsBlocked) {
  ExecutionParams p;
  p.mu = 0.5;
  const auto r =
      simulateExecution(ExecutionObject{{squarePoly(kC, 100, 0)}}, {kC, 0, 150}, test::pxGripper(10, 120), p);
  EXPECT_EQ(r.outcome, ExecutionOutcome::Blocked);
  EXPECT_NE(r.blocked_by.find("stroke"), std::string::npos);
}

TEST(Approach, NothingBetweenTheJawsMisses) {
  const auto r = runGrasp({squarePoly(kC, 100, 0)}, kC + cv::Point2d(0, 80), 0, 150, 10, 0.5);
  EXPECT_EQ(r.outcome, ExecutionOutcome::Misses);
  EXPECT_FALSE(r.first_touch[0].touched);
}

TEST(Approach, FirstTouchIsWhereTheSweptPadMeetsTheContour) {
  // Off-centre grasp: the jaws' strip meets the square's faces, not the grasp line's points only.
  const auto r = runGrasp({squarePoly(kC, 100, 0)}, kC + cv::Point2d(10, 0), 0, 160, 10, 0.5);
  ASSERT_TRUE(r.first_touch[0].touched && r.first_touch[1].touched);
  EXPECT_NEAR(r.first_touch[0].point_px.x, 150, 1e-9);
  EXPECT_NEAR(r.first_touch[0].half_opening_px, 60, 1e-9);  // jaw 1 touches first, pushes the square ...
  EXPECT_NEAR(r.first_touch[1].point_px.x, 260, 1e-9);      // ... and jaw 2 meets it 10 px further
  EXPECT_NEAR(r.first_touch[1].half_opening_px, 50, 1e-9);
  EXPECT_EQ(r.outcome, ExecutionOutcome::Holds);
  EXPECT_NEAR(r.pose.translation_px.x, 10, 1e-9);  // ... and pushes the square until it is centred
}

TEST(Trace, StartsAtThePreGraspAndEndsHeld) {
  const auto r = runGrasp({squarePoly(kC, 100, 20)}, kC, 0, 200, 300, 0.05);
  ASSERT_GT(r.trace.size(), 10u);
  EXPECT_EQ(r.trace.front().phase, "approach");
  EXPECT_DOUBLE_EQ(r.trace.front().half_opening1_px, 100);
  EXPECT_EQ(r.trace.back().phase, "held");
  EXPECT_DOUBLE_EQ(r.trace.back().pose.rotation_deg, r.pose.rotation_deg);
  for (std::size_t i = 1; i < r.trace.size(); ++i)
    EXPECT_LE(r.trace[i].half_opening1_px, r.trace[i - 1].half_opening1_px + 1e-9) << i;
}

}  // namespace
}  // namespace gw
