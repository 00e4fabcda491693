// A control step allocates nothing: this executable replaces the global operator new with a
// counting one and runs the law on the pure-geometry loop, counting the allocations made
// inside ControlLaw::compute(in, cams, out) after a warm-up (the first steps invert the
// interaction matrix and size the output's texts, the first converged step sizes its reason).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "../geometry_loop.hpp"
#include "control/control_law.hpp"

namespace {
std::atomic<long> g_allocations{0};

void* countedAlloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* countedAlignedAlloc(std::size_t n, std::align_val_t a) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t al = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return countedAlloc(n); }
void* operator new[](std::size_t n) { return countedAlloc(n); }
void* operator new(std::size_t n, std::align_val_t a) { return countedAlignedAlloc(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return countedAlignedAlloc(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace gw {
namespace {

constexpr int kWarmUp = 3;

/// Allocations inside the steps after the warm-up, and the states the loop went through.
struct Count {
  long allocations = 0;
  int moving = 0, converged = 0, steps = 0;
};

/// Runs the loop from a displaced pose to convergence and `extra` converged frames beyond.
Count runCounting(ControlParams p, int translation_dof, int extra) {
  test::GeometryLoop w;
  w.wMe = poseXyzYaw(0.02, -0.01, 0.02, 0.2);
  const auto cams = controlCameras(w.calib);
  ControlLaw law(p);
  ControlOutput out;
  Count n;
  for (int k = 0; k < 4000 && n.converged <= extra; ++k) {
    ControlInput in = w.input();  // allocations outside the counted region
    in.translation_dof = translation_dof;
    in.object[0] = in.object[1] = ObjectView{true, false, cv::Rect2d(100, 100, 200, 150)};
    const long before = g_allocations.load();
    law.compute(in, cams, out);
    // Warm-up: the first steps and the first converged one (its text sizes the reason's buffer).
    const bool warm_up = k < kWarmUp || (out.state == ControlState::Converged && n.converged == 0);
    if (!warm_up) n.allocations += g_allocations.load() - before;
    if (out.state == ControlState::Stopped) break;
    (out.state == ControlState::Moving ? n.moving : n.converged) += 1;
    ++n.steps;
    w.move(out.velocity);
  }
  return n;
}

TEST(ControlStepAllocation, TheCounterSeesAnAllocation) {
  const long before = g_allocations.load();
  auto* v = new std::vector<double>(100);
  const long seen = g_allocations.load() - before;
  delete v;
  EXPECT_EQ(seen, 2);  // the vector and its buffer
}

class ControlStepAllocation : public ::testing::TestWithParam<int> {};

TEST_P(ControlStepAllocation, MovingAndConvergedStepsAllocateNothing) {
  ControlParams p;
  p.dof = GetParam();
  p.lambda_per_s = 2.0;
  p.max_linear_mps = 0.2;
  p.max_angular_radps = 2.0;
  p.convergence_threshold_px = 0.1;
  // Translation d.o.f. 4: the 6-d.o.f. law carries its warning and its rank note (rank 5).
  const Count n = runCounting(p, 4, 20);
  EXPECT_GT(n.moving, 50);
  EXPECT_GT(n.converged, 20);
  EXPECT_EQ(n.allocations, 0) << "over " << n.steps - kWarmUp << " steps";
}
INSTANTIATE_TEST_SUITE_P(Dof, ControlStepAllocation, ::testing::Values(4, 6));

TEST(ControlStepAllocation, TheCurrentFeaturesStepAllocatesNothingEither) {
  // The current-features matrix is inverted every step, with fixed-size types too.
  ControlParams p;
  p.interaction = InteractionAt::Current;
  p.lambda_per_s = 2.0;
  p.max_linear_mps = 0.2;
  p.max_angular_radps = 2.0;
  const Count n = runCounting(p, 4, 0);
  EXPECT_GT(n.converged, 0);
  EXPECT_EQ(n.allocations, 0);
}

}  // namespace
}  // namespace gw
