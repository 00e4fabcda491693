// The closed-loop property sweep (pipeline/closed_loop_sweep.hpp) on a seeded sample:
// GW_PROPERTY_RUNS runs (default 60) with 2 threads. Never a NaN or an over-limit
// velocity at the actuator, never a stop without a reason, and every run ends converged
// or stopped within its frame budget; every converged run closes the grasp and most hold.
// The full 10^4-run figures are measured with grasp-cli sweep --property (docs/execution.md).
#include <gtest/gtest.h>

#include <cstdlib>

#include "pipeline/closed_loop_sweep.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

TEST(ClosedLoopProperty, EveryRunEndsConvergedOrStoppedWithAReason) {
  const char* env = std::getenv("GW_PROPERTY_RUNS");
  const int n = env ? std::atoi(env) : 60;
  const auto runs = runSweep(1000, n, 2, test::sourceDir() + "/samples/scenes");
  int converged4 = 0, servoable4 = 0, converged = 0, held = 0;
  for (const SweepRun& r : runs) {
    SCOPED_TRACE(::testing::Message() << "seed " << r.c.seed << " " << r.c.kind << " " << r.c.dof << " dof");
    EXPECT_NE(r.outcome, SweepOutcome::Violation) << r.reason();
    EXPECT_NE(r.outcome, SweepOutcome::BudgetExhausted) << r.reason();
    EXPECT_LE(r.frames, r.c.frame_budget);
    if (r.outcome == SweepOutcome::Stopped) EXPECT_FALSE(r.reason().empty());
    // No stable grasp on the object: the run must stop at once, saying so.
    if (r.no_stable_grasp) {
      EXPECT_EQ(r.outcome, SweepOutcome::Stopped);
      EXPECT_NE(r.reason().find("no stable grasp"), std::string::npos) << r.reason();
    }
    // Every converged run closed the grasp (robot still afterwards, else a Violation).
    if (r.outcome == SweepOutcome::Converged) {
      EXPECT_FALSE(r.execution.empty());
      ++converged;
      held += r.holds();
    }
    if (r.c.dof == 4 && r.servoable()) {
      ++servoable4;
      converged4 += r.outcome == SweepOutcome::Converged;
    }
  }
  // 4-d.o.f. starts inside the restrictions with a stable grasp: most converge (the 10^4
  // sweep measures the rate).
  ASSERT_GT(servoable4, 0);
  EXPECT_GE(double(converged4) / servoable4, 0.9) << sweepSummary(runs);
  // The converged runs' grasps hold (the 10^4 sweep measures the rate).
  ASSERT_GT(converged, 0);
  EXPECT_GE(double(held) / converged, 0.9) << sweepSummary(runs);
}

TEST(ClosedLoopProperty, ACaseIsReproducibleFromItsSeed) {
  const SweepCase a = sweepCase(42), b = sweepCase(42), c = sweepCase(43);
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_DOUBLE_EQ(a.start_yaw_deg, b.start_yaw_deg);
  EXPECT_DOUBLE_EQ(a.lambda_per_s, b.lambda_per_s);
  EXPECT_FALSE(a.start_yaw_deg == c.start_yaw_deg && a.lambda_per_s == c.lambda_per_s);
  EXPECT_LE(std::abs(a.start_x_m), 0.05);
  EXPECT_LE(std::abs(a.start_yaw_deg), 150.0);
}

}  // namespace
}  // namespace gw
