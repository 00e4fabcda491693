// Convergence waits for a grasp that is ready (ControlInput::grasp_ready, set by the
// pipeline when the grasp's simulated closing at the target holds).
#include <gtest/gtest.h>

#include "control/control_law.hpp"
#include "geometry_loop.hpp"

namespace gw {
namespace {

TEST(ConvergeOnReady, AtTheTargetAnUnreadyGraspKeepsTheLoopMovingUntilItIsReady) {
  test::GeometryLoop w;  // at the target: the error is below the threshold from the first frame
  ControlParams p;
  p.convergence_frames = 3;
  ControlLaw law(p);
  const auto cams = controlCameras(w.calib);
  ControlInput unready = w.input();
  unready.grasp_ready = false;
  unready.ready_note = "at the target, not converged: slips";
  for (int i = 0; i < 6; ++i) {
    const ControlOutput o = law.compute(unready, cams);
    EXPECT_EQ(o.state, ControlState::Moving) << "frame " << i;
    EXPECT_EQ(o.awaiting_grasp, i >= 2) << "frame " << i;  // K = 3 frames below the threshold
    EXPECT_TRUE(o.velocity.allFinite());
    if (o.awaiting_grasp) EXPECT_EQ(o.reason_text, unready.ready_note);
    EXPECT_EQ(law.framesBelowThreshold(), i + 1);
  }
  const ControlOutput ready = law.compute(w.input(), cams);  // the count was kept
  EXPECT_EQ(ready.state, ControlState::Converged);
  EXPECT_FALSE(ready.awaiting_grasp);
  EXPECT_TRUE(ready.velocity.isZero());
}

TEST(ConvergeOnReady, AnUnreadyGraspAwayFromTheTargetIsNotAwaited) {
  test::GeometryLoop w;
  w.wMe = poseXyzYaw(0.02, 0.01, 0.0, 0.1);  // off the target
  ControlLaw law;
  ControlInput in = w.input();
  in.grasp_ready = false;
  const ControlOutput o = law.compute(in, controlCameras(w.calib));
  EXPECT_EQ(o.state, ControlState::Moving);
  EXPECT_FALSE(o.awaiting_grasp);
  EXPECT_EQ(law.framesBelowThreshold(), 0);
}

}  // namespace
}  // namespace gw
