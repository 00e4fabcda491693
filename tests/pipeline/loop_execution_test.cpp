// The grasp closed at convergence (pipeline/loop_execution.hpp): the default scene's
// converged servo ends in `holds` with the robot still; the squeeze moves the object in
// the world and the last frame shows it; jaws given on the slanted faces of a wedge slip
// with a tiny mu and hold with a large one; an opening too small is blocked.
#include <gtest/gtest.h>

#include "pipeline/engine.hpp"
#include "pipeline/frame_csv.hpp"
#include "pipeline/loop_execution.hpp"
#include "simulation/simulated_world.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

struct LoopRun {
  std::vector<std::shared_ptr<const FrameResult>> frames;
  const SimulatedWorld* world = nullptr;
};

LoopRun servo(Engine& e, const Scene& scene, int max_frames = 700) {
  e.parameters().set("lambda_per_s", 1.0);
  e.parameters().set("convergence_threshold_px", 1.5);  // as the closed-loop tests with noise
  e.setSource(std::make_unique<SimulatedWorld>(scene));
  LoopRun run;
  run.world = dynamic_cast<const SimulatedWorld*>(e.source());
  while (static_cast<int>(run.frames.size()) < max_frames && !e.finished()) {
    auto r = e.step();
    if (!r) break;
    run.frames.push_back(r);
  }
  return run;
}

Scene defaultScene() { return loadScene(test::sourceDir() + "/samples/scenes/default.json"); }

TEST(LoopExecution, TheEngineDeclaresTheSimulatorsParametersOnce) {
  Engine e;
  for (const ParamSpec& s : ExecutionParams::specs()) EXPECT_TRUE(e.parameters().has(s.name)) << s.name;
  EXPECT_TRUE(e.parameters().has("servo_execute"));
  EXPECT_FALSE(e.parameters().getBool("servo_execute"));
}

TEST(LoopExecution, ConvergedDefaultSceneHoldsAndTheRobotStaysStill) {
  Engine e;
  e.parameters().set("servo_execute", true);
  const LoopRun run = servo(e, defaultScene());
  ASSERT_GE(run.frames.size(), 2u);
  const FrameResult& conv = *run.frames[run.frames.size() - 2];
  const FrameResult& last = *run.frames.back();
  ASSERT_EQ(conv.control.state, ControlState::Converged);
  EXPECT_FALSE(conv.execution.has_value());
  ASSERT_TRUE(last.execution.has_value());
  EXPECT_TRUE(e.finished());
  EXPECT_EQ(e.step(), nullptr);
  const LoopExecution& x = *last.execution;
  EXPECT_EQ(x.converged_frame, conv.frame_index);
  EXPECT_EQ(last.frame_index, conv.frame_index + 1);
  EXPECT_EQ(x.result.outcome, ExecutionOutcome::Holds) << executionSummary(x);
  EXPECT_GT(x.result.epsilon, 0);
  EXPECT_EQ(x.result.contacts.size() >= 2, true);
  // The jaws are on the target grasp points of the left image.
  EXPECT_NEAR(x.grasp.center_px.x, 0.5 * (conv.target.target_px[0][0].x + conv.target.target_px[0][1].x),
              1e-9);
  // Zero velocity after execution: the frame's command and the robot.
  EXPECT_TRUE(last.control.velocity.isZero(0));
  ASSERT_NE(run.world, nullptr);
  EXPECT_TRUE(run.world->robot().velocity().isZero());
  EXPECT_EQ(last.robot.wMe.translation(), conv.robot.wMe.translation());
  ASSERT_EQ(last.messages.size(), 1u);
  EXPECT_EQ(last.messages[0].rfind("execution: holds", 0), 0u) << last.messages[0];
  // The per-frame record of the last frame carries the outcome.
  FrameCsv csv;
  csv.add(conv);
  csv.add(last);
  EXPECT_NE(csv.text().find(",holds,"), std::string::npos);
  EXPECT_EQ(csv.text().find(",holds,"), csv.text().rfind(",holds,"));
}

TEST(LoopExecution, WithoutTheParameterTheRunEndsAtConvergence) {
  Engine e;
  const LoopRun run = servo(e, defaultScene());
  ASSERT_FALSE(run.frames.empty());
  EXPECT_EQ(run.frames.back()->control.state, ControlState::Converged);
  EXPECT_FALSE(run.frames.back()->execution.has_value());
  EXPECT_TRUE(e.finished());
}

TEST(LoopExecution, TheObjectMovesInTheWorldAndRewindPutsItBack) {
  Engine e;
  e.parameters().set("servo_execute", true);
  Scene scene = defaultScene();
  const LoopRun run = servo(e, scene);
  ASSERT_TRUE(run.frames.back()->execution.has_value());
  const LoopExecution& x = *run.frames.back()->execution;
  const PlanarObject& moved = *run.world->scene().target();
  const PlanarObject& before = *scene.target();
  EXPECT_NEAR(std::hypot(moved.x_m - before.x_m, moved.y_m - before.y_m), x.translation_m, 1e-12);
  // The left image of the last frame is rendered with the moved object: it differs from
  // the converged frame's where the object moved (any squeeze moves it by > 0.1 px).
  const FrameResult& conv = *run.frames[run.frames.size() - 2];
  if (x.translation_m > 1e-5 || std::abs(x.rotation_deg) > 0.05) {
    cv::Mat diff;
    cv::absdiff(conv.left_gray, run.frames.back()->left_gray, diff);
    EXPECT_GT(cv::countNonZero(diff > 20), 0);
  }
  e.reset();
  EXPECT_EQ(run.world->scene().target()->x_m, before.x_m);
  EXPECT_EQ(run.world->scene().target()->yaw_rad, before.yaw_rad);
}

/// A world with a wedge (legs inclined +-12 deg to the image's v axis) in front of the
/// camera, and a converged frame whose target points lie across the wedge's legs.
struct Wedge {
  std::unique_ptr<SimulatedWorld> world;
  FrameResult frame;
  ParameterSet params{Engine().parameters()};
};

Wedge wedge() {
  Scene s = defaultScene();
  PlanarObject& o = s.objects[0];
  const double t = std::tan(12 * M_PI / 180), h = 0.02;  // half height
  o.outline_m = {{-0.02 - h * t, -h}, {0.02 + h * t, -h}, {0.02 - h * t, h}, {-0.02 + h * t, h}};
  o.holes_m.clear();
  o.texture = cv::Mat1b();
  o.yaw_rad = 0;
  Wedge w;
  w.world = std::make_unique<SimulatedWorld>(s);
  w.world->next();
  const auto rings = w.world->projectedObject(CameraSide::Left, 0);
  EXPECT_TRUE(rings.has_value());
  cv::Point2d mid(0, 0);  // the mean of the outline's vertices: mid-height, between the legs
  for (const cv::Point2d& p : rings->front()) mid += p * (1.0 / static_cast<double>(rings->front().size()));
  // The legs at that row: the grasp line along u through it.
  w.frame.target_ran = true;
  w.frame.target.status = TargetStatus::Ok;
  w.frame.target.target_px[0][0] = mid + cv::Point2d(-60, 0);
  w.frame.target.target_px[0][1] = mid + cv::Point2d(60, 0);
  w.params.set("clearance_px", 2.0);
  w.params.set("finger_width_px", 4.0);
  return w;
}

TEST(LoopExecution, SlantedFacesSlipWithATinyMuAndHoldWithALargeOne) {
  Wedge a = wedge();
  a.params.set("friction_mu", 0.01);
  const LoopExecution slip = executeInWorld(*a.world, a.frame, a.params);
  EXPECT_EQ(slip.result.outcome, ExecutionOutcome::Slips) << executionSummary(slip);
  EXPECT_TRUE(a.world->robot().velocity().isZero());
  Wedge b = wedge();
  b.params.set("friction_mu", 1.0);
  const LoopExecution hold = executeInWorld(*b.world, b.frame, b.params);
  EXPECT_EQ(hold.result.outcome, ExecutionOutcome::Holds) << executionSummary(hold);
  EXPECT_NEAR(hold.rotation_deg, 0, 0.5);
}

TEST(LoopExecution, AnOpeningTooSmallIsBlocked) {
  Wedge w = wedge();
  w.params.set("max_opening_px", 40.0);  // the wedge is > 100 px wide in the image
  const LoopExecution x = executeInWorld(*w.world, w.frame, w.params);
  EXPECT_EQ(x.result.outcome, ExecutionOutcome::Blocked) << executionSummary(x);
  EXPECT_FALSE(x.result.blocked_by.empty());
  EXPECT_EQ(x.translation_m, 0);
}

TEST(LoopExecution, NoTargetMissesWithTheReason) {
  Wedge w = wedge();
  w.frame.target_ran = false;
  const LoopExecution x = executeInWorld(*w.world, w.frame, w.params);
  EXPECT_EQ(x.result.outcome, ExecutionOutcome::Misses);
  EXPECT_NE(x.result.message.find("no target"), std::string::npos) << x.result.message;
}

}  // namespace
}  // namespace gw
