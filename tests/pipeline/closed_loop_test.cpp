// The closed loop on rendered simulated scenes (fig. 3.5): convergence in 4 and 6
// d.o.f. from several initial poses, with and without image noise.
#include <gtest/gtest.h>

#include "pipeline/engine.hpp"
#include "simulation/simulated_world.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

struct LoopCase {
  std::string scene;
  int dof;
  double x_m, y_m, z_m, yaw_deg;
  bool noise;
  std::string tracker = "grasp_tracker";
};
std::ostream& operator<<(std::ostream& os, const LoopCase& c) {
  return os << c.scene << " " << c.dof << "dof start (" << c.x_m << ", " << c.y_m << ", " << c.z_m << " m, "
            << c.yaw_deg << " deg) noise " << c.noise << " tracker " << c.tracker;
}

struct LoopOutcome {
  std::shared_ptr<const FrameResult> last;
  int frames = 0;
};

LoopOutcome run(const LoopCase& c, int max_frames) {
  Scene scene = loadScene(test::sourceDir() + "/samples/scenes/" + c.scene + ".json");
  scene.wMe0 = poseXyzYaw(c.x_m, c.y_m, c.z_m, c.yaw_deg * M_PI / 180);
  if (!c.noise) {
    scene.render.noise_sigma_gray = 0;
    scene.render.blur_sigma_px = 0;
  }
  Engine e;
  e.parameters().set("control_dof", std::to_string(c.dof));
  e.parameters().set("lambda_per_s", 1.0);
  // The contour-snapped points of algorithm 5.2 jitter by a few tenths of a pixel as the
  // object moves over the pixel grid: 1 px; the moments follower is smooth: 0.5 px.
  e.parameters().set("closed_loop_tracker", c.tracker);
  e.parameters().set("convergence_threshold_px", c.noise ? 1.5 : c.tracker == "grasp_tracker" ? 1.0 : 0.5);
  e.setSource(std::make_unique<SimulatedWorld>(scene));
  LoopOutcome o;
  while (o.frames < max_frames && !e.finished()) {
    auto r = e.step();
    if (!r) break;
    ++o.frames;
    o.last = r;
    EXPECT_TRUE(r->control.velocity.allFinite());
  }
  return o;
}

class ClosedLoop : public ::testing::TestWithParam<LoopCase> {};

TEST_P(ClosedLoop, Converges) {
  const LoopCase c = GetParam();
  SCOPED_TRACE(::testing::Message() << c);
  const LoopOutcome o = run(c, 700);
  ASSERT_NE(o.last, nullptr);
  const FrameResult& r = *o.last;
  ASSERT_EQ(r.control.state, ControlState::Converged)
      << toString(r.control.state) << " " << toString(r.control.reason) << ": " << r.control.reason_text
      << " after " << o.frames << " frames, pixel error " << r.control.pixel_error_px;
  EXPECT_LT(r.control.pixel_error_px, c.noise ? 1.5 : 1.0);
  ASSERT_TRUE(r.robot.desired_known);
  if (c.dof == 4) {
    EXPECT_LT(r.robot.position_error_m, c.noise ? 0.005 : 0.003);
    EXPECT_LT(std::abs(r.robot.yaw_error_deg), c.noise ? 2.0 : 1.5);
  } else {  // 6 d.o.f.: the rotation about the grasp line is free, the pose is not unique
    EXPECT_EQ(r.control.rank, 5);
    EXPECT_LT(r.robot.position_error_m, 0.015);  // vs the 4-d.o.f. pose: a tilt about the grasp line
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, ClosedLoop,
    ::testing::Values(LoopCase{"default", 4, 0, 0, 0, 0, false},
                      LoopCase{"default", 4, 0.03, -0.02, 0.02, 30, false},
                      LoopCase{"default", 4, -0.02, 0.03, -0.03, -45, true},
                      LoopCase{"default", 6, 0.02, 0.01, 0, 20, false},
                      LoopCase{"plate_with_hole", 4, 0.02, 0.02, 0.0, 60, false},
                      LoopCase{"connector", 4, -0.03, 0.0, 0.02, -20, true},
                      LoopCase{"connector", 6, 0.0, -0.02, 0.0, 10, true},
                      LoopCase{"default", 4, 0.03, -0.02, 0.02, 30, false, "moments_follow"},
                      LoopCase{"plate_with_hole", 4, 0.02, 0.02, 0.0, 60, false, "moments_follow"},
                      LoopCase{"default", 6, 0.02, 0.01, 0, 20, false, "moments_follow"}),
    [](const auto& info) {
      return test::testName(info.param.scene + "_" + std::to_string(info.param.dof) + "dof_" +
                            std::to_string(info.index));
    });

TEST(ClosedLoopSafety, StopsWithAReasonWhenTheObjectLeavesTheView) {
  Scene scene = loadScene(test::sourceDir() + "/samples/scenes/default.json");
  scene.wMe0 = poseXyzYaw(0.5, 0, 0, 0);  // looking far away from the object
  Engine e;
  e.setSource(std::make_unique<SimulatedWorld>(scene));
  auto r = e.step();
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->control.state, ControlState::Stopped);
  // What the head sees there is only the shading of the table, cut by the image border: the
  // threshold would split it (not bimodal, touching the border), so auto segments with the
  // border model, which finds no object there.
  EXPECT_EQ(r->control.reason, StopReason::TrackingLost) << toString(r->control.reason);
  EXPECT_NE(r->control.reason_text.find("no object in the left image"), std::string::npos)
      << r->control.reason_text;
  // The thesis's threshold alone takes the shading for an object cut by the border.
  Engine t;
  t.parameters().set("segmentation_method", std::string("threshold"));
  t.setSource(std::make_unique<SimulatedWorld>(scene));
  auto rt = t.step();
  ASSERT_NE(rt, nullptr);
  EXPECT_EQ(rt->control.state, ControlState::Stopped);
  EXPECT_EQ(rt->control.reason, StopReason::ObjectOutOfImage) << toString(rt->control.reason);
  EXPECT_NE(rt->control.reason_text.find("touches the border of the left image"), std::string::npos)
      << rt->control.reason_text;
  EXPECT_TRUE(rt->control.velocity.isZero());
  EXPECT_TRUE(r->control.velocity.isZero());
  EXPECT_FALSE(r->messages.empty());
}

TEST(ClosedLoopSafety, StopsWhenTheObjectTouchesTheBorder) {
  Scene scene = loadScene(test::sourceDir() + "/samples/scenes/default.json");
  scene.wMe0 = poseXyzYaw(0.16, 0, 0, 0);  // the wrench cut by the left border of the left image
  Engine e;
  e.setSource(std::make_unique<SimulatedWorld>(scene));
  auto r = e.step();
  ASSERT_NE(r, nullptr);
  ASSERT_TRUE(r->grasp[0].valid && r->grasp[1].valid) << r->grasp[0].status << " / " << r->grasp[1].status;
  EXPECT_EQ(r->control.state, ControlState::Stopped);
  EXPECT_EQ(r->control.reason, StopReason::ObjectOutOfImage) << r->control.reason_text;
  EXPECT_TRUE(r->control.velocity.isZero());
}

TEST(ClosedLoopSafety, SixDofOnTheMomentsTranslationIsWarned) {
  Engine e;
  e.openScene(test::sourceDir() + "/samples/scenes/default.json");
  e.parameters().set("control_dof", std::string("6"));
  auto r = e.step();
  ASSERT_NE(r, nullptr);
  EXPECT_NE(r->control.dof_warning.find("4-d.o.f. grasp translation"), std::string::npos);
  bool logged = false;
  for (const std::string& m : r->messages) logged |= m.find("WARNING") == 0 || m.find("warning: 6") == 0;
  EXPECT_TRUE(logged);
  e.parameters().set("control_dof", std::string("4"));
  EXPECT_TRUE(e.reprocess()->control.dof_warning.empty());
}

TEST(ClosedLoopSafety, ReprocessDoesNotMoveTheRobot) {
  Engine e;
  e.openScene(test::sourceDir() + "/samples/scenes/default.json");
  auto r1 = e.step();
  ASSERT_NE(r1, nullptr);
  auto r1b = e.reprocess();
  EXPECT_TRUE(r1b->reprocessed);
  EXPECT_TRUE(r1b->robot.wMe.isApprox(r1->robot.wMe));
  EXPECT_TRUE(r1b->control.velocity.isApprox(r1->control.velocity, 1e-9));
  EXPECT_EQ(r1b->search_ran, r1->search_ran);  // the state was restored: a search again
}

}  // namespace
}  // namespace gw

namespace gw {
namespace {
TEST(ClosedLoopParameters, SimulationParametersShowTheSceneAndChangeTheRendering) {
  Engine e;
  e.openScene(test::sourceDir() + "/samples/scenes/default.json");
  const Scene scene = loadScene(test::sourceDir() + "/samples/scenes/default.json");
  EXPECT_DOUBLE_EQ(e.parameters().getDouble("sim_noise_sigma_gray"), scene.render.noise_sigma_gray);
  auto r1 = e.step();
  e.parameters().set("sim_background_gray", 120.0);
  auto r2 = e.step();
  ASSERT_TRUE(r1 && r2);
  EXPECT_GT(cv::mean(r1->left_gray)[0] - cv::mean(r2->left_gray)[0], 30.0);
}
}  // namespace
}  // namespace gw
