// Each FrameResult carries the parameter set it was computed with: a frame kept with
// earlier parameters still says so after the parameters change (a viewer drawing from it
// shows the alpha its regions came from), frames run with the same revision share one
// snapshot, and re-running a kept frame gives the current parameters.
#include <gtest/gtest.h>

#include "grasp/grasp.hpp"
#include "pipeline/engine.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

const std::string kScene = "/samples/scenes/default.json";

TEST(FrameParameters, AKeptFrameKeepsTheParametersItWasComputedWith) {
  Engine e;
  e.setKeptFrames(10);
  e.openScene(test::sourceDir() + kScene);
  e.parameters().set("alpha_deg", 20.0);
  const auto first = e.step();
  const auto second = e.step();
  ASSERT_NE(first, nullptr);
  ASSERT_NE(first->parameters, nullptr);
  EXPECT_EQ(first->parameters, second->parameters);  // one snapshot per revision
  EXPECT_DOUBLE_EQ(first->paramsOf<GraspParams>().alpha_deg, 20.0);

  e.parameters().set("alpha_deg", 35.0);
  EXPECT_DOUBLE_EQ(first->paramsOf<GraspParams>().alpha_deg, 20.0);  // not the current value
  EXPECT_DOUBLE_EQ(first->parameters->getDouble("alpha_deg"), 20.0);

  const auto third = e.step();
  EXPECT_NE(third->parameters, first->parameters);
  EXPECT_DOUBLE_EQ(third->paramsOf<GraspParams>().alpha_deg, 35.0);

  const auto again = e.reprocessFrame(first->frame_index);  // what-if: the current parameters
  ASSERT_NE(again, nullptr);
  EXPECT_DOUBLE_EQ(again->paramsOf<GraspParams>().alpha_deg, 35.0);
  EXPECT_DOUBLE_EQ(first->paramsOf<GraspParams>().alpha_deg, 20.0);
}

TEST(FrameParameters, AResultBuiltByHandGivesTheDefaults) {
  const FrameResult r;
  EXPECT_EQ(r.parameters, nullptr);
  EXPECT_DOUBLE_EQ(r.paramsOf<GraspParams>().alpha_deg, GraspParams{}.alpha_deg);
}

}  // namespace
}  // namespace gw
