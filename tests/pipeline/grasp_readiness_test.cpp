// Convergence on a grasp that holds (pipeline/grasp_readiness.hpp): the simulated closing at
// the target points on the perceived object, and the re-selection of the first stable
// candidate that holds, on a 200 x 60 px rectangle (u 100..300, v 100..160).
#include <gtest/gtest.h>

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

TEST(GraspReadiness, IsAControlParameterOfTheBehaviorOffByDefault) {
  const ParameterSet all(behaviorParameterSpecs());
  ASSERT_TRUE(all.has("converge_on_hold"));
  ASSERT_TRUE(all.has("hold_reselections"));
  const ReadinessParams p = ReadinessParams::fromParameters(all);
  EXPECT_FALSE(p.converge_on_hold);
  EXPECT_EQ(p.max_reselections, 3);
  EXPECT_EQ(all.spec("converge_on_hold").group, "control");
}

}  // namespace
}  // namespace gw
