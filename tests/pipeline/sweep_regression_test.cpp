// Runs of the closed-loop property sweep (pipeline/closed_loop_sweep.hpp) that used to fail,
// replayed from their seeds (docs/execution.md, "Why the remaining runs failed").
#include <gtest/gtest.h>

#include "pipeline/closed_loop_sweep.hpp"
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

}  // namespace
}  // namespace gw
