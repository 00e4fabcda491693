// The gripper profile (grasp/gripper_profile.hpp): JSON round trip, errors naming
// the file and the field, px/mm conversion, and the one source of truth with GraspParams.
#include <gtest/gtest.h>

#include <fstream>

#include "common/error.hpp"
#include "grasp/grasp.hpp"
#include "grasp/gripper_profile.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

std::string writeProfile(const std::string& name, const std::string& text) {
  const std::string path = test::tempDir() + "/gripper_" + name + ".json";
  std::ofstream(path) << text;
  return path;
}

TEST(GripperProfile, ShippedSamplesLoad) {
  const std::string dir = test::sourceDir() + "/samples/grippers/";
  const GripperProfile r = loadGripperProfile(dir + "robotiq_2f85.json");
  EXPECT_EQ(r.unit, LengthUnit::Mm);
  EXPECT_DOUBLE_EQ(r.max_opening, 85);
  const GripperProfile px = loadGripperProfile(dir + "single_image_px.json");
  EXPECT_EQ(px.unit, LengthUnit::Px);
  // The px sample is the grasp parameters' defaults: the search does not change with it.
  GraspParams gp;
  applyGripper(px, gp);
  EXPECT_EQ(gripperOf(gp).jaw_width, GraspParams{}.finger_width_px);
  EXPECT_EQ(gp.max_opening_px, GraspParams{}.max_opening_px);
  EXPECT_EQ(gp.clearance_px, GraspParams{}.clearance_px);
}

TEST(GripperProfile, RoundTripsThroughJson) {
  GripperProfile g;
  g.name = "test";
  g.unit = LengthUnit::Mm;
  g.min_opening = 2;
  g.max_opening = 40;
  g.jaw_width = 12.5;
  g.clearance = 3;
  const std::string path = writeProfile("roundtrip", "");
  saveGripperProfile(g, path);
  const GripperProfile r = loadGripperProfile(path);
  EXPECT_EQ(r.name, "test");
  EXPECT_EQ(r.unit, LengthUnit::Mm);
  EXPECT_DOUBLE_EQ(r.min_opening, 2);
  EXPECT_DOUBLE_EQ(r.max_opening, 40);
  EXPECT_DOUBLE_EQ(r.jaw_width, 12.5);
  EXPECT_DOUBLE_EQ(r.clearance, 3);
}

struct BadProfile {
  const char* name;
  const char* text;
  const char* field;
};
class GripperProfileErrors : public ::testing::TestWithParam<BadProfile> {};

TEST_P(GripperProfileErrors, NameTheFileAndTheField) {
  const auto& c = GetParam();
  const std::string path = writeProfile(c.name, c.text);
  try {
    loadGripperProfile(path);
    FAIL() << "no error for " << c.text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos) << e.what();
  }
}
INSTANTIATE_TEST_SUITE_P(
    Files, GripperProfileErrors,
    ::testing::Values(
        BadProfile{"unit", R"({"unit": "inch", "max_opening": 85, "jaw_width": 20})", "unit"},
        BadProfile{"nounit", R"({"max_opening": 85, "jaw_width": 20})", "unit"},
        BadProfile{"negative", R"({"unit": "mm", "max_opening": -3, "jaw_width": 20})", "max_opening"},
        BadProfile{"jaw", R"({"unit": "mm", "max_opening": 85, "jaw_width": 0})", "jaw_width"},
        BadProfile{"order", R"({"unit": "px", "min_opening": 90, "max_opening": 85, "jaw_width": 2})",
                   "min_opening"},
        BadProfile{"typo", R"({"unit": "px", "max_opening": 85, "jaw_widht": 2})", "jaw_widht"},
        BadProfile{"json", R"({"unit": "px", )", "JSON"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(GripperProfile, MissingFileNamesIt) {
  EXPECT_THROW(loadGripperProfile("/nonexistent/gripper.json"), InputError);
}

TEST(GripperProfile, MmConvertsWithTheCameraScale) {
  GripperProfile g;
  g.unit = LengthUnit::Mm;
  g.max_opening = 85;
  g.jaw_width = 20;
  g.clearance = 5;
  const double s = pxPerMm(800, 400);  // 2 px per mm
  EXPECT_DOUBLE_EQ(s, 2);
  const GripperProfile px = g.toPx(s);
  EXPECT_EQ(px.unit, LengthUnit::Px);
  EXPECT_DOUBLE_EQ(px.max_opening, 170);
  EXPECT_DOUBLE_EQ(px.jaw_width, 40);
  EXPECT_DOUBLE_EQ(px.clearance, 10);
  EXPECT_THROW(g.toPx(0), ParameterError);
  EXPECT_THROW(pxPerMm(800, 0), ParameterError);
  GraspParams gp;
  applyGripper(g, gp, s);
  EXPECT_DOUBLE_EQ(gp.max_opening_px, 170);
  EXPECT_DOUBLE_EQ(gp.finger_width_px, 40);
}

}  // namespace
}  // namespace gw
