// The closed-loop property sweep (pipeline/closed_loop_sweep.hpp) on a seeded sample:
// GW_PROPERTY_RUNS runs (default 60) with 2 threads. Never a NaN or an over-limit
// velocity at the actuator, never a stop without a reason, and every run ends converged
// or stopped within its frame budget; every converged run closes the grasp and most hold.
// The full 10^4-run figures are measured with grasp-cli sweep --property (docs/execution.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "pipeline/closed_loop_sweep.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

/// P(X >= k) for X ~ Binomial(n, p).
double binomialTailAtLeast(int k, int n, double p) {
  double below = 0, term = std::pow(1 - p, n);  // P(X = 0)
  for (int i = 0; i < k; ++i) {
    below += term;
    term *= (n - i) / double(i + 1) * p / (1 - p);  // P(X = i + 1)
  }
  return std::max(0.0, 1 - below);
}

TEST(ClosedLoopProperty, TheBinomialTailHasItsKnownValues) {
  EXPECT_DOUBLE_EQ(binomialTailAtLeast(0, 19, 0.05), 1.0);
  EXPECT_NEAR(binomialTailAtLeast(1, 19, 0.05), 1 - std::pow(0.95, 19), 1e-12);
  EXPECT_NEAR(binomialTailAtLeast(2, 19, 0.05), 1 - std::pow(0.95, 19) - 19 * 0.05 * std::pow(0.95, 18),
              1e-12);
  EXPECT_LT(binomialTailAtLeast(12, 60, 0.05), 0.01);  // a 20 % slip rate in 60 runs
  EXPECT_GT(binomialTailAtLeast(2, 19, 0.05), 0.01);
}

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
  // The converged runs' grasps hold (the 10^4 sweep measures the rate, about 1.5 % slip): the
  // slips counted must be likely (P >= 1 %) under a 5 % slip rate, so a sample of 19 runs may
  // carry 2 slips while a slip rate of 20 % in 60 runs fails.
  ASSERT_GT(converged, 0);
  EXPECT_GE(binomialTailAtLeast(converged - held, converged, 0.05), 0.01) << sweepSummary(runs);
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
