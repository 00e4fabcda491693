// Engine::reprocessFrame(): re-running an earlier frame of the closed loop with
// other parameters must reproduce what was computed then (same parameters), show
// the effect of the new parameters, and leave the live loop exactly untouched.
#include <gtest/gtest.h>

#include "pipeline/engine.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

const std::string kScene = "/samples/scenes/default.json";

void expectSameGrasp(const FrameResult& a, const FrameResult& b) {
  for (int c = 0; c < 2; ++c) {
    SCOPED_TRACE(c == 0 ? "left" : "right");
    ASSERT_EQ(a.grasp[c].valid, b.grasp[c].valid);
    EXPECT_DOUBLE_EQ(a.grasp[c].p1_px.x, b.grasp[c].p1_px.x);
    EXPECT_DOUBLE_EQ(a.grasp[c].p1_px.y, b.grasp[c].p1_px.y);
    EXPECT_DOUBLE_EQ(a.grasp[c].p2_px.x, b.grasp[c].p2_px.x);
    EXPECT_DOUBLE_EQ(a.grasp[c].p2_px.y, b.grasp[c].p2_px.y);
  }
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(a.control.velocity[i], b.control.velocity[i]) << "screw " << i;
}

TEST(EngineReprocessFrame, SameParametersReproduceThePastFrame) {
  Engine e;
  e.setKeptFrames(50);
  e.openScene(test::sourceDir() + kScene);
  std::vector<std::shared_ptr<const FrameResult>> run;
  for (int i = 0; i < 12; ++i) run.push_back(e.step());
  for (int past : {0, 3, 7, 10}) {
    SCOPED_TRACE("frame " + std::to_string(past));
    const auto r = e.reprocessFrame(past);
    ASSERT_NE(r, nullptr);
    EXPECT_TRUE(r->reprocessed);
    EXPECT_EQ(r->frame_index, past);
    expectSameGrasp(*r, *run[static_cast<std::size_t>(past)]);
    ASSERT_TRUE(r->left_tracking.has_value());
    EXPECT_EQ(r->left_tracking->status, run[static_cast<std::size_t>(past)]->left_tracking->status);
  }
  EXPECT_EQ(e.last(), run.back());  // last() is the live frame
}

TEST(EngineReprocessFrame, LeavesTheLiveLoopAndTheRobotUntouched) {
  Engine ref, e;
  e.setKeptFrames(50);
  ref.openScene(test::sourceDir() + kScene);
  e.openScene(test::sourceDir() + kScene);
  for (int i = 0; i < 8; ++i) {
    ref.step();
    e.step();
  }
  // What-if on frame 2 with a much smaller gain and another alpha, then back.
  const double lambda = e.parameters().getDouble("lambda_per_s");
  e.parameters().set("lambda_per_s", lambda / 10);
  const auto what_if = e.reprocessFrame(2);
  ASSERT_NE(what_if, nullptr);
  EXPECT_EQ(what_if->frame_index, 2);
  e.parameters().set("lambda_per_s", lambda);
  for (int i = 8; i < 20; ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    const auto a = ref.step(), b = e.step();
    ASSERT_NE(a, nullptr);
    ASSERT_NE(b, nullptr);
    expectSameGrasp(*a, *b);
    EXPECT_NEAR((a->robot.wMe.translation() - b->robot.wMe.translation()).norm(), 0.0, 1e-15);
  }
}

TEST(EngineReprocessFrame, NewParametersChangeThePastResult) {
  Engine e;
  e.setKeptFrames(50);
  e.openScene(test::sourceDir() + kScene);
  std::vector<std::shared_ptr<const FrameResult>> run;
  for (int i = 0; i < 5; ++i) run.push_back(e.step());
  e.parameters().set("lambda_per_s", e.parameters().getDouble("lambda_per_s") * 2);
  const auto r = e.reprocessFrame(3);
  ASSERT_NE(r, nullptr);
  ASSERT_TRUE(run[3]->control_ran && r->control_ran);
  // Proportional law (eq. 6.32): doubling lambda doubles the screw of the same frame
  // before saturation, from the same smoothed error.
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(r->control.velocity_unsaturated[i], 2 * run[3]->control.velocity_unsaturated[i], 1e-9) << i;
}

TEST(EngineReprocessFrame, FramesNotKeptGiveNull) {
  Engine e;
  e.openScene(test::sourceDir() + kScene);
  e.step();
  e.step();
  EXPECT_EQ(e.reprocessFrame(0), nullptr);  // nothing kept by default
  EXPECT_NE(e.reprocessFrame(1), nullptr);  // the current frame is reprocess()
  e.setKeptFrames(3);
  for (int i = 0; i < 6; ++i) e.step();
  EXPECT_EQ(e.reprocessFrame(2), nullptr);  // fell out of the 3 kept frames
  EXPECT_NE(e.reprocessFrame(5), nullptr);
  EXPECT_EQ(e.reprocessFrame(99), nullptr);
  e.reset();
  EXPECT_EQ(e.reprocessFrame(5), nullptr);
}

}  // namespace
}  // namespace gw
