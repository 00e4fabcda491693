// Runs of the closed-loop property sweep (pipeline/closed_loop_sweep.hpp) that used to fail,
// replayed from their seeds (docs/execution.md, "Why the remaining runs failed" and
// "Convergence on a grasp that holds").
#include <gtest/gtest.h>

#include "execution/grasp_execution.hpp"
#include "pipeline/closed_loop_sweep.hpp"
#include "pipeline/engine.hpp"
#include "pipeline/grasp_readiness.hpp"
#include "simulation/simulated_world.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

SweepRun replay(std::uint64_t seed, std::vector<std::pair<std::string, ParamValue>> params = {}) {
  SweepCase c = sweepCase(seed);
  c.params = std::move(params);
  return runSweepCase(c, test::sourceDir() + "/samples/scenes");
}

// Seed 608: the landmark (a rectangle) gripped along a row, 6 d.o.f. Its moments have two
// equally stable solutions, mirrored about the centroid's row; the external tracking used to
// keep the better quality, which alternated with the noise, and the right points jumped 8 px
// off the left points' rows: the loop stalled at 4 px. The stereo-consistent choice converges.
TEST(SweepRegression, LandmarkMirroredSolutionNoLongerStallsTheLoop) {
  const SweepRun on = replay(608);
  ASSERT_EQ(on.c.kind, "landmark");
  ASSERT_EQ(on.c.dof, 6);
  EXPECT_EQ(on.outcome, SweepOutcome::Converged) << on.reason();
  EXPECT_TRUE(on.holds()) << on.execution << ": " << on.execution_reason;
  const SweepRun off = replay(608, {{"stereo_consistent_translation", ParamValue(false)}});
  EXPECT_EQ(off.outcome, SweepOutcome::Stopped) << "the replay no longer shows the stall: " << off.reason();
  EXPECT_EQ(off.stop_reason, StopReason::Stalled);
}

// Seed 453: a random polygon, 6 d.o.f. The loop converges on a grasp that fails beta by a few
// degrees (grasp_tolerance 1 lets it be tracked), and the closed grasp slips. Waiting for a
// stable grasp that holds at the target (converge_on_hold) re-selects, and it holds.
TEST(SweepRegression, ConvergingOnAGraspThatFailsBetaNoLongerSlips) {
  const SweepRun on = replay(453, {{"converge_on_hold", ParamValue(true)}});
  ASSERT_EQ(on.c.kind, "random_polygon");
  ASSERT_EQ(on.c.dof, 6);
  EXPECT_EQ(on.outcome, SweepOutcome::Converged) << on.reason();
  EXPECT_TRUE(on.holds()) << on.execution << ": " << on.execution_reason;
  const SweepRun off = replay(453);
  EXPECT_EQ(off.outcome, SweepOutcome::Converged) << off.reason();
  EXPECT_FALSE(off.holds()) << "the replay no longer shows the slip: " << off.execution;
}

// Seed 244: a silhouette, 4 d.o.f. At the target a jaw's pre-grasp position lies on another
// part of the shape (blocked); with converge_on_hold the closing simulated on the perceived
// shape sees it, and the loop converges on another grasp that holds.
TEST(SweepRegression, ConvergingOnABlockedGraspNoLongerHappens) {
  const SweepRun on = replay(244, {{"converge_on_hold", ParamValue(true)}});
  ASSERT_EQ(on.c.kind, "silhouette");
  ASSERT_EQ(on.c.dof, 4);
  EXPECT_EQ(on.outcome, SweepOutcome::Converged) << on.reason();
  EXPECT_TRUE(on.holds()) << on.execution << ": " << on.execution_reason;
  const SweepRun off = replay(244);
  EXPECT_EQ(off.outcome, SweepOutcome::Converged) << off.reason();
  EXPECT_EQ(off.execution, "blocked") << "the replay no longer shows the blocked jaw";
}

// Seed 886: a random polygon, 4 d.o.f., whose grasps pass beta by a degree or two. With
// converge_on_hold the grasp at the target failed beta and was re-selected, and the tracker
// then fell back, frame after frame, to the window's older grasps 70 px away: the loop
// switched targets until its budget ended. The re-selected grasp is now the window's only
// entry and every later search prefers a grasp that holds: the loop converges and holds.
TEST(SweepRegression, ReselectingNoLongerSwitchesBetweenDistantTargets) {
  const SweepRun on = replay(886, {{"converge_on_hold", ParamValue(true)}});
  ASSERT_EQ(on.c.kind, "random_polygon");
  ASSERT_EQ(on.c.dof, 4);
  EXPECT_EQ(on.outcome, SweepOutcome::Converged) << on.reason();
  EXPECT_TRUE(on.holds()) << on.execution << ": " << on.execution_reason;
}

// Seed 782: a random polygon, 4 d.o.f. The loop converges with a pad on the polygon's edge
// 13.7 deg off the closing direction (beta's cone is 10 deg) and the true grasp slips. On the
// perceived contour as sampled, the staircase of the traced edge holds; on its Douglas-Peucker
// polygon of tolerance 0.5 px (hold_polygon_tolerance_px) the closing slips as the true one.
TEST(SweepRegression, ThePerceivedPolygonPredictsTheSlipOfTheConvergedGrasp) {
  const SweepCase c = sweepCase(782);
  ASSERT_EQ(c.kind, "random_polygon");
  Engine e;
  e.parameters().set("control_dof", std::to_string(c.dof));
  e.parameters().set("lambda_per_s", c.lambda_per_s);
  e.parameters().set("convergence_threshold_px", 1.5);
  e.parameters().set("servo_execute", true);
  e.setSource(std::make_unique<SimulatedWorld>(sweepScene(c, test::sourceDir() + "/samples/scenes")));
  std::shared_ptr<const FrameResult> converged, closed;
  for (int f = 0; f <= c.frame_budget && !closed; ++f) {
    auto r = e.step();
    ASSERT_TRUE(r);
    (r->execution ? closed : converged) = r;
  }
  ASSERT_TRUE(closed) << "the replay no longer converges";
  EXPECT_EQ(closed->execution->result.outcome, ExecutionOutcome::Slips) << "the replay no longer slips";
  const GraspParams gp = GraspParams::fromParameters(e.parameters());
  const ObjectDescription* obj = converged->left_perception.selectedObject();
  ASSERT_NE(obj, nullptr);
  EXPECT_EQ(closingAtTarget(*obj, converged->target, gp, {}, 0).outcome, ExecutionOutcome::Holds);
  EXPECT_EQ(closingAtTarget(*obj, converged->target, gp, {}, 0.5).outcome, ExecutionOutcome::Slips);
}

}  // namespace
}  // namespace gw
