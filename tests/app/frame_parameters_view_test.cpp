// The viewers draw a frame with the parameters it was computed with: after alpha changes,
// stepping back to a frame kept with the earlier alpha draws that alpha's threshold line
// (the frame's regions came from it), and the frame re-run with the new alpha draws the new one.
#include <gtest/gtest.h>

#include "docks.hpp"
#include "grasp/grasp.hpp"
#include "widgets/curvature_plot.hpp"
#include "workbench_fixture.hpp"

using namespace gw;
using gw::test::sceneDefault;
using gw::test::Workbench;

TEST(FrameParametersView, SteppingBackDrawsTheAlphaTheKeptFrameWasComputedWith) {
  Workbench b;
  b.open(sceneDefault());
  b.steps(3);
  ASSERT_EQ(b.frameIndex(), 3);
  const double alpha_then = b.session.parameters().getDouble("alpha_deg");
  const double alpha_now = alpha_then - 10;
  ASSERT_TRUE(b.session.editParameter("alpha_deg", ParamValue(alpha_now)));
  ASSERT_TRUE(b.session.engine()->waitIdle());
  widgets::CurvaturePlot* plot = b.window.curvatureDock()->plot();
  EXPECT_DOUBLE_EQ(plot->alphaDeg(), alpha_now);  // frame 3, re-run with the new alpha

  b.session.playback()->stepBack();  // frame 2, kept with the earlier alpha
  ASSERT_EQ(b.frameIndex(), 2);
  const app::FramePtr f = b.session.playback()->currentFrame();
  ASSERT_NE(f->parameters, nullptr);
  EXPECT_DOUBLE_EQ(f->paramsOf<GraspParams>().alpha_deg, alpha_then);
  EXPECT_DOUBLE_EQ(b.session.parameters().getDouble("alpha_deg"), alpha_now);
  EXPECT_DOUBLE_EQ(plot->alphaDeg(), alpha_then);

  b.session.playback()->stepForward();  // back to the re-run frame 3
  ASSERT_EQ(b.frameIndex(), 3);
  EXPECT_DOUBLE_EQ(plot->alphaDeg(), alpha_now);
}
