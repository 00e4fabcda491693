// The restrictions of thesis 6.3.1 in the control law: full observability
// of the tracked object (stop with zero velocity and the reason) and the d.o.f. warning
// for 6-d.o.f. control on a 4-d.o.f. grasp translation.
#include <gtest/gtest.h>

#include "control/control_law.hpp"
#include "geometry_loop.hpp"

namespace gw {
namespace {

ControlInput moving(test::GeometryLoop& w) {
  w.wMe = poseXyzYaw(0.02, 0.01, 0.0, 0.1);
  return w.input();
}

struct BoxCase {
  const char* name;
  int camera;
  bool touches;
  cv::Rect2d box_px;
  bool stops;
};
std::ostream& operator<<(std::ostream& os, const BoxCase& c) { return os << c.name; }

class ObjectObservability : public ::testing::TestWithParam<BoxCase> {};

TEST_P(ObjectObservability, StopsOnlyWhenTheObjectTouchesOrLeavesAnImage) {
  const BoxCase c = GetParam();
  SCOPED_TRACE(c.name);
  test::GeometryLoop w;
  ControlInput in = moving(w);
  const cv::Rect2d inside(100, 100, 200, 150);
  in.object = {ObjectView{true, false, inside}, ObjectView{true, false, inside}};
  in.object[static_cast<std::size_t>(c.camera)] = ObjectView{true, c.touches, c.box_px};
  ControlLaw law;
  const ControlOutput o = law.compute(in, controlCameras(w.calib));
  if (!c.stops) {
    EXPECT_EQ(o.state, ControlState::Moving) << o.reason_text;
    EXPECT_FALSE(o.velocity.isZero());
    return;
  }
  EXPECT_EQ(o.state, ControlState::Stopped);
  EXPECT_EQ(o.reason, StopReason::ObjectOutOfImage) << toString(o.reason) << ": " << o.reason_text;
  EXPECT_TRUE(o.velocity.isZero());
  EXPECT_NE(o.reason_text.find(c.camera == 0 ? "left image" : "right image"), std::string::npos)
      << o.reason_text;
  EXPECT_NE(o.reason_text.find(c.touches ? "touches" : "leaves"), std::string::npos) << o.reason_text;
}

// 640 x 480 images, image_margin_px = 2: the last admissible pixel column is 637.
INSTANTIATE_TEST_SUITE_P(
    Boxes, ObjectObservability,
    ::testing::Values(BoxCase{"inside", 0, false, {100, 100, 200, 150}, false},
                      BoxCase{"at_the_margin", 1, false, {2, 2, 636, 476}, false},
                      BoxCase{"one_px_into_the_margin_left", 1, false, {1, 100, 50, 50}, true},
                      BoxCase{"one_px_into_the_margin_right", 0, false, {500, 100, 139, 50}, true},
                      BoxCase{"bottom_row", 1, false, {100, 300, 50, 180}, true},
                      BoxCase{"touching_flag", 0, true, {100, 100, 50, 50}, true},
                      BoxCase{"far_outside", 1, false, {-400, -300, 50, 50}, true}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(ObjectObservability, NotCheckedWithoutAnObjectDescription) {
  test::GeometryLoop w;
  ControlInput in = moving(w);  // object[] left unknown (e.g. a caller without perception)
  ControlLaw law;
  EXPECT_EQ(law.compute(in, controlCameras(w.calib)).state, ControlState::Moving);
}

TEST(DofRestriction, SixDofOnAFourDofTranslationIsWarnedWhateverTheState) {
  test::GeometryLoop w;
  const auto cams = controlCameras(w.calib);
  ControlParams p;
  p.dof = 6;
  ControlLaw law(p);
  ControlInput in = moving(w);
  in.translation_dof = 4;
  in.translation_name = "moments";
  ControlOutput o = law.compute(in, cams);
  EXPECT_EQ(o.state, ControlState::Moving);
  EXPECT_NE(o.dof_warning.find("6-d.o.f. control on a 4-d.o.f. grasp translation (moments)"),
            std::string::npos)
      << o.dof_warning;
  in.grasp_valid = false;  // stopped: the warning is still there
  EXPECT_FALSE(law.compute(in, cams).dof_warning.empty());
  in = moving(w);
  in.translation_dof = 6;  // homography: 6 d.o.f. allowed
  EXPECT_TRUE(law.compute(in, cams).dof_warning.empty());
  p.dof = 4;
  law.setParams(p);
  in.translation_dof = 4;
  EXPECT_TRUE(law.compute(in, cams).dof_warning.empty());
}

}  // namespace
}  // namespace gw
