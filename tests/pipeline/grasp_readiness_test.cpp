// Convergence on a grasp that holds (pipeline/grasp_readiness.hpp): the simulated closing at
// the target points on the perceived object, and the re-selection of the first stable
// candidate that holds, on a 200 x 60 px rectangle (u 100..300, v 100..160).
#include <gtest/gtest.h>

#include <cmath>

#include "execution/grasp_execution.hpp"
#include "perception/perception.hpp"
#include "pipeline/behavior.hpp"
#include "pipeline/grasp_readiness.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

ObjectDescription readinessRectangle() {
  const PerceptionResult per = perceive(
      test::drawPolygon({480, 320}, {{100, 100}, {300, 100}, {300, 160}, {100, 160}}), PerceptionParams{});
  const ObjectDescription* o = per.selectedObject();
  return o ? *o : ObjectDescription{};
}

TargetResult targetAt(cv::Point2d p1, cv::Point2d p2) {
  TargetResult t;
  t.status = TargetStatus::Ok;
  t.target_px[0] = {p1, p2};
  return t;
}

Grasp candidate(cv::Point2d p1, cv::Point2d p2, int failed) {
  Grasp g;
  g.p1_px = p1;
  g.p2_px = p2;
  g.eval.failed_count = failed;
  return g;
}

TEST(GraspReadiness, TheClosingAtTheTargetHoldsAcrossTheLongSidesAndIsBlockedHalfWay) {
  const ObjectDescription obj = readinessRectangle();
  ASSERT_FALSE(obj.empty());
  const GraspParams gp;  // 9 px pads, 5 px clearance, mu = tan 10 deg
  const ExecutionResult across = closingAtTarget(obj, targetAt({200, 100}, {200, 160}), gp, {});
  EXPECT_EQ(across.outcome, ExecutionOutcome::Holds) << across.message;
  // Jaws 30 + 2 * 5 px apart centred at v = 115: the lower jaw starts inside the material.
  const ExecutionResult half = closingAtTarget(obj, targetAt({200, 100}, {200, 130}), gp, {});
  EXPECT_EQ(half.outcome, ExecutionOutcome::Blocked) << half.message;
  EXPECT_NE(notReadyNote(half).find("blocked"), std::string::npos) << notReadyNote(half);
  TargetResult none;
  EXPECT_EQ(closingAtTarget(obj, none, gp, {}).outcome, ExecutionOutcome::Misses);
}

TEST(GraspReadiness, ReselectionTakesTheFirstStableCandidateThatHolds) {
  const ObjectDescription obj = readinessRectangle();
  GraspSearchResult r;
  r.grasps = {candidate({200, 100}, {200, 130}, 0),   // stable, blocked
              candidate({150, 100}, {150, 160}, 0),   // stable, holds
              candidate({250, 100}, {250, 160}, 1)};  // unstable
  r.selected = 0;
  EXPECT_EQ(selectHoldingGrasp(r, obj, GraspParams{}, {}), 1);
  EXPECT_EQ(r.selected, 1);
  r.grasps[1].eval.failed_count = 1;  // the one that holds is not stable: nothing selected anew
  r.selected = 0;
  EXPECT_EQ(selectHoldingGrasp(r, obj, GraspParams{}, {}), -1);
  EXPECT_EQ(r.selected, 0);
}

// A trapezoid whose two sides lean `lean_deg` off the vertical, apart towards +v (a wedge),
// closed horizontally across at v = 200: with mu = tan 10 deg the true polygon is squeezed
// out when the lean is beyond 10 deg (no rotation helps a symmetric wedge). Its perceived contour is traced
// on the pixel grid: the inclined side becomes a staircase of 1 px steps.
struct Leaning {
  std::vector<cv::Point2d> polygon;
  ObjectDescription perceived;
};
Leaning leaning(double lean_deg) {
  const double dx = 100 * std::tan(lean_deg * M_PI / 180);  // over the side's 100 px height
  Leaning l;
  l.polygon = {{200 + dx / 2, 150}, {300 - dx / 2, 150}, {300 + dx / 2, 250}, {200 - dx / 2, 250}};
  const PerceptionResult per = perceive(test::drawPolygon({480, 400}, l.polygon), PerceptionParams{});
  if (const ObjectDescription* o = per.selectedObject()) l.perceived = *o;
  return l;
}

class LeaningSide : public ::testing::TestWithParam<double> {};

TEST_P(LeaningSide, ThePolygonOfThePerceivedContourHoldsOrSlipsAsTheTrueOneDoes) {
  const double lean_deg = GetParam();
  const Leaning l = leaning(lean_deg);
  ASSERT_FALSE(l.perceived.empty());
  const GraspParams gp;  // beta 10 deg: mu = tan 10 deg, 9 px pads
  ExecutionParams ep;
  ep.mu = frictionFor(ep, gp.beta_deg);
  ep.record_trace = false;
  Grasp jaws;
  jaws.p1_px = {200, 200};
  jaws.p2_px = {300, 200};
  const ExecutionOutcome truth =
      simulateExecution(ExecutionObject{{l.polygon}}, executionGraspOf(jaws, gp), gripperOf(gp), ep).outcome;
  EXPECT_EQ(truth, lean_deg > gp.beta_deg ? ExecutionOutcome::Slips : ExecutionOutcome::Holds)
      << "beta's cone decides the true polygon";
  const TargetResult t = targetAt(jaws.p1_px, jaws.p2_px);
  const ExecutionResult polygon = closingAtTarget(l.perceived, t, gp, {}, 0.5);
  EXPECT_EQ(polygon.outcome, truth) << polygon.message;
}

// The staircase itself has stretches parallel to the pads: simulated on the contour as
// sampled, the closing holds where the true polygon slips (the reason for the polygon).
TEST(GraspReadiness, TheSampledStaircaseHoldsWhereTheTruePolygonSlips) {
  const Leaning l = leaning(13);
  ASSERT_FALSE(l.perceived.empty());
  const TargetResult t = targetAt({200, 200}, {300, 200});
  EXPECT_EQ(closingAtTarget(l.perceived, t, GraspParams{}, {}, 0).outcome, ExecutionOutcome::Holds);
  EXPECT_EQ(closingAtTarget(l.perceived, t, GraspParams{}, {}, 0.5).outcome, ExecutionOutcome::Slips);
}

TEST(GraspReadiness, ThePolygonKeepsTheStraightSidesOfARectangle) {
  const ObjectDescription obj = readinessRectangle();
  const ExecutionObject dp = readinessObject(obj, 0.5);
  ASSERT_EQ(dp.contours.size(), 1u);
  EXPECT_LE(dp.contours[0].size(), 12u);  // four sides and the corners' roundings
  EXPECT_GE(dp.contours[0].size(), 4u);
  EXPECT_EQ(closingAtTarget(obj, targetAt({200, 100}, {200, 160}), GraspParams{}, {}, 0.5).outcome,
            ExecutionOutcome::Holds);
}

INSTANTIATE_TEST_SUITE_P(Lean, LeaningSide, ::testing::Values(2.0, 5.0, 8.0, 11.0, 12.0, 13.0, 15.0, 20.0));

TEST(GraspReadiness, IsAControlParameterOfTheBehaviorOffByDefault) {
  const ParameterSet all(behaviorParameterSpecs());
  ASSERT_TRUE(all.has("converge_on_hold"));
  ASSERT_TRUE(all.has("hold_reselections"));
  const ReadinessParams p = ReadinessParams::fromParameters(all);
  EXPECT_FALSE(p.converge_on_hold);
  EXPECT_EQ(p.max_reselections, 3);
  EXPECT_DOUBLE_EQ(p.polygon_tolerance_px, 0.5);
  EXPECT_TRUE(all.has("hold_polygon_tolerance_px"));
  EXPECT_EQ(all.spec("converge_on_hold").group, "control");
}

}  // namespace
}  // namespace gw
