// The fuzz target's input decoding (tests/fuzz/fuzz_execution.cpp) fed with
// seeded random bytes, so the main suite covers it: random polygons, holes and
// degenerate contours never crash the simulator nor give NaN.
#include <gtest/gtest.h>

#include <random>

#include "support/random_execution_input.hpp"

namespace gw {
namespace {

TEST(RandomInput, NoCrashNoNaN) {
  std::mt19937_64 rng(20261224);
  std::vector<uint8_t> bytes(1024);
  int outcomes[4] = {};
  for (int i = 0; i < 400; ++i) {
    for (auto& b : bytes) b = static_cast<uint8_t>(rng());
    const test::RandomExecutionCase c = test::executionCaseFromBytes(bytes.data(), bytes.size());
    const ExecutionResult r = simulateExecution(c.object, c.grasp, c.gripper, c.params);
    ASSERT_TRUE(test::executionResultFinite(r)) << "case " << i << ": " << r.message;
    ++outcomes[static_cast<int>(r.outcome)];
  }
  // The loop reaches more than one outcome (it is not all `misses`).
  EXPECT_GT(outcomes[0] + outcomes[1], 0);
  EXPECT_GT(outcomes[2], 0);
}

}  // namespace
}  // namespace gw
