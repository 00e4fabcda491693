// Gripper symmetry: every shipped scene converges from gripper yaw offsets
// 0..180 deg in 15 deg steps, in 4 and 6 d.o.f., because the target generator assigns
// p1, p2 to the targets needing the smaller rotation (never the 180 deg saddle of
// point-feature IBVS) and the right grasp points sit on the epipolar rows of the left
// ones (no vertical disparity the robot cannot remove).
#include <gtest/gtest.h>

#include <filesystem>

#include "pipeline/closed_loop_sweep.hpp"
#include "pipeline/engine.hpp"
#include "simulation/simulated_world.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

struct YawCase {
  std::string scene;
  int dof;
  double yaw_deg;
};
std::ostream& operator<<(std::ostream& os, const YawCase& c) {
  return os << c.scene << " " << c.dof << "dof yaw " << c.yaw_deg << " deg";
}

std::vector<YawCase> cases() {
  std::vector<std::string> scenes;
  for (const auto& f : std::filesystem::directory_iterator(test::sourceDir() + "/samples/scenes"))
    if (f.path().extension() == ".json") scenes.push_back(f.path().stem().string());
  std::sort(scenes.begin(), scenes.end());
  std::vector<YawCase> out;
  for (const std::string& s : scenes)
    for (int yaw = 0; yaw <= 180; yaw += 15)
      for (int dof : {4, 6}) out.push_back({s, dof, double(yaw)});
  return out;
}

class YawSymmetry : public ::testing::TestWithParam<YawCase> {};

TEST_P(YawSymmetry, ConvergesFromTheYawOffset) {
  const YawCase c = GetParam();
  SCOPED_TRACE(::testing::Message() << c);
  Scene scene = loadScene(test::sourceDir() + "/samples/scenes/" + c.scene + ".json");
  scene.motion = MotionScript{};
  scene.wMe0 = poseXyzYaw(0, 0, 0, c.yaw_deg * M_PI / 180);
  Engine e;
  e.parameters().set("control_dof", std::to_string(c.dof));
  e.parameters().set("lambda_per_s", 1.0);
  e.parameters().set("convergence_threshold_px", 1.5);
  e.setSource(std::make_unique<SimulatedWorld>(scene));
  std::shared_ptr<const FrameResult> r, first_target;
  for (int k = 0; k < 900 && !e.finished(); ++k) {
    r = e.step();
    ASSERT_NE(r, nullptr);
    ASSERT_TRUE(r->control.velocity.allFinite());
    if (!first_target && r->target.computed_this_frame && r->target.valid()) first_target = r;
  }
  ASSERT_NE(first_target, nullptr) << "no target was computed";
  // The chosen assignment needs at most a quarter turn (or the other one is infeasible).
  const TargetResult& t = first_target->target;
  if (t.feasible() == t.alternative_feasible) {
    EXPECT_LE(std::abs(t.rotation_deg), 90.0 + 1.0 + 1e-9) << t.rotation_deg;
    EXPECT_LE(std::abs(t.rotation_deg), std::abs(t.alternative_rotation_deg) + 1.0 + 1e-9);
  } else {
    EXPECT_TRUE(t.feasible()) << "an infeasible target was kept over a feasible one";
  }
  ASSERT_EQ(r->control.state, ControlState::Converged)
      << toString(r->control.reason) << ": " << r->control.reason_text << ", pixel error "
      << r->control.pixel_error_px << " px";
}

INSTANTIATE_TEST_SUITE_P(ShippedScenes, YawSymmetry, ::testing::ValuesIn(cases()), [](const auto& info) {
  return test::testName(info.param.scene + "_" + std::to_string(info.param.dof) + "dof_yaw" +
                        std::to_string(static_cast<int>(info.param.yaw_deg)));
});

}  // namespace
}  // namespace gw
