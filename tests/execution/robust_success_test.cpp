// Robust success (robust_success.hpp): seeded, reproducible, sensible.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "exec_shapes.hpp"
#include "execution/grasp_execution.hpp"
#include "execution/robust_success.hpp"

namespace gw {
namespace {

using test::kC;

ExecutionParams robustParams(int n, std::int64_t seed, double mu) {
  ExecutionParams p;
  p.mu = mu;
  p.samples = n;
  p.seed = seed;
  return p;
}

TEST(RobustSuccess, SameSeedSameAnswer) {
  const ExecutionObject obj{{test::squarePoly(kC, 100, 8)}};
  const ExecutionGrasp g{kC, 0, 130};
  const auto a = robustSuccess(obj, g, test::pxGripper(10), robustParams(40, 7, 0.15));
  const auto b = robustSuccess(obj, g, test::pxGripper(10), robustParams(40, 7, 0.15));
  EXPECT_EQ(a.holds, b.holds);
  EXPECT_EQ(a.by_outcome, b.by_outcome);
  EXPECT_EQ(a.samples, 40);
  int total = 0;
  for (const int n : a.by_outcome) total += n;
  EXPECT_EQ(total, 40);
}

TEST(RobustSuccess, ACentredSquareHoldsAlwaysAndAnEdgeGraspRarely) {
  const ExecutionObject obj{{test::squarePoly(kC, 100, 0)}};
  const auto centred = robustSuccess(obj, {kC, 0, 130}, test::pxGripper(10), robustParams(50, 3, 0.3));
  EXPECT_DOUBLE_EQ(centred.probability, 1.0);
  // The pads' strip at the square's edge: half the draws miss it.
  const auto edge =
      robustSuccess(obj, {kC + cv::Point2d(0, 54), 0, 130}, test::pxGripper(10), robustParams(50, 3, 0.3));
  EXPECT_LT(edge.probability, 0.9);
  EXPECT_GT(edge.by_outcome[static_cast<int>(ExecutionOutcome::Misses)], 0);
}

TEST(RobustSuccess, ZeroSamplesIsEmpty) {
  const auto r = robustSuccess(ExecutionObject{{test::squarePoly(kC, 100, 0)}}, {kC, 0, 130},
                               test::pxGripper(10), robustParams(0, 1, 0.3));
  EXPECT_EQ(r.samples, 0);
  EXPECT_EQ(r.probability, 0);
}

TEST(RobustSuccess, ACancelSetBeforehandDrawsNothing) {
  const std::atomic<bool> cancel{true};
  const auto r = robustSuccess(ExecutionObject{{test::squarePoly(kC, 100, 8)}}, {kC, 0, 130},
                               test::pxGripper(10), robustParams(40, 7, 0.15), &cancel);
  EXPECT_EQ(r.samples, 0);
  EXPECT_EQ(r.holds, 0);
  EXPECT_EQ(r.probability, 0);
}

TEST(RobustSuccess, ACancelledRunKeepsTheFirstDrawsOfTheWholeRun) {
  const ExecutionObject obj{{test::squarePoly(kC, 100, 8)}};
  const ExecutionGrasp g{kC, 0, 130};
  const int requested = 200000;
  std::atomic<bool> cancel{false};
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    cancel = true;
  });
  const auto stopped = robustSuccess(obj, g, test::pxGripper(10), robustParams(requested, 7, 0.15), &cancel);
  stopper.join();
  ASSERT_LT(stopped.samples, requested);  // stopped part way
  // The draws made are the first ones of the uncancelled run with the same seed.
  const auto first = robustSuccess(obj, g, test::pxGripper(10), robustParams(stopped.samples, 7, 0.15));
  EXPECT_EQ(stopped.holds, first.holds);
  EXPECT_EQ(stopped.by_outcome, first.by_outcome);
  EXPECT_DOUBLE_EQ(stopped.probability, first.probability);
}

TEST(GraspExecution, DefaultFrictionIsTanBeta) {
  EXPECT_NEAR(frictionFor(ExecutionParams{}, 10), std::tan(10 * kDegToRad), 1e-15);
  ExecutionParams p;
  p.mu = 0.7;
  EXPECT_EQ(frictionFor(p, 10), 0.7);
}

TEST(GraspExecution, PreGraspOpeningIsTheExtentPlusClearance) {
  GraspParams gp;
  gp.clearance_px = 5;
  gp.finger_width_px = 10;
  const ExecutionObject obj{{test::squarePoly(kC, 100, 0)}};
  EXPECT_NEAR(preGraspOpening(obj, kC, 0, gp), 110, 1e-9);
  EXPECT_NEAR(preGraspOpening(obj, kC + cv::Point2d(10, 0), 0, gp), 130, 1e-9);
  EXPECT_EQ(preGraspOpening(obj, kC + cv::Point2d(0, 90), 0, gp), gp.max_opening_px);
}

TEST(Simulation, RejectsAnUnresolvedFriction) {
  ExecutionParams p;  // mu = -1: the caller must resolve it
  EXPECT_THROW(
      simulateExecution(ExecutionObject{{test::squarePoly(kC, 10, 0)}}, {kC, 0, 20}, test::pxGripper(5), p),
      ParameterError);
}

}  // namespace
}  // namespace gw
