// libFuzzer target: the grasp-execution simulator (core/execution) on inputs
// decoded from the bytes (tests/support/random_execution_input.hpp): random
// polygons, holes, degenerate contours, any grasp and gripper. It must never
// crash, never throw anything but gw::Error, and never report a NaN.
#include <cstdio>
#include <cstdlib>

#include "../support/random_execution_input.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const gw::test::RandomExecutionCase c = gw::test::executionCaseFromBytes(data, size);
  gw::fuzz::expectOnlyGwErrors([&] {
    const gw::ExecutionResult r = gw::simulateExecution(c.object, c.grasp, c.gripper, c.params);
    if (!gw::test::executionResultFinite(r)) {
      std::fprintf(stderr, "finding: the simulator reported a non-finite number (%s)\n", r.message.c_str());
      std::abort();
    }
  });
  return 0;
}
