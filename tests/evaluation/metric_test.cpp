// The rectangle metric (evaluation/grasp_metric.hpp) and the Jacquard grasp
// file reader: known answers.
#include "evaluation/grasp_metric.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "common/error.hpp"
#include "evaluation/jacquard_dataset.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

GraspRectangle rect(double x, double y, double angle, double open, double jaw) {
  GraspRectangle r;
  r.center_px = {x, y};
  r.angle_deg = angle;
  r.opening_px = open;
  r.jaw_px = jaw;
  return r;
}

TEST(GraspMetric, AngleDifferenceIsModulo180) {
  EXPECT_NEAR(angleDifferenceDeg(10, 190), 0, 1e-9);
  EXPECT_NEAR(angleDifferenceDeg(-85, 85), 10, 1e-9);
  EXPECT_NEAR(angleDifferenceDeg(0, 90), 90, 1e-9);
  EXPECT_NEAR(angleDifferenceDeg(350, 20), 30, 1e-9);
}

TEST(GraspMetric, RectangleIoUKnownAnswers) {
  const auto a = rect(50, 50, 0, 40, 20).rotated();
  EXPECT_NEAR(rectangleIoU(a, a), 1.0, 1e-6);
  EXPECT_NEAR(rectangleIoU(a, rect(70, 50, 0, 40, 20).rotated()), 1.0 / 3.0, 1e-4);  // half overlap
  EXPECT_NEAR(rectangleIoU(a, rect(50, 50, 180, 40, 20).rotated()), 1.0, 1e-6);
  EXPECT_NEAR(rectangleIoU(a, rect(500, 50, 0, 40, 20).rotated()), 0.0, 1e-9);
  // A 20 x 20 square against the same square turned 90 deg: identical.
  EXPECT_NEAR(rectangleIoU(rect(0, 0, 0, 20, 20).rotated(), rect(0, 0, 90, 20, 20).rotated()), 1.0, 1e-5);
  // Cross of 40x20 and its 90-deg turn: intersection 20x20 = 400, union 1200.
  EXPECT_NEAR(rectangleIoU(a, rect(50, 50, 90, 40, 20).rotated()), 1.0 / 3.0, 1e-4);
}

struct AngleCase {
  double angle_deg;
  bool success;
};

class MetricAngleSweep : public ::testing::TestWithParam<AngleCase> {};

TEST_P(MetricAngleSweep, SuccessNeedsAngleBelow30AndIoUAbove025) {
  const AngleCase c = GetParam();
  SCOPED_TRACE(c.angle_deg);
  // Prediction: opening 40 -> scored as 40 x 20; truth 40 x 20 at the same centre.
  const GraspMatch m = matchGrasp(rect(100, 100, c.angle_deg, 40, 9), {rect(100, 100, 0, 40, 20)});
  EXPECT_EQ(m.success, c.success);
  EXPECT_NEAR(m.angle_error_deg,
              std::abs(c.angle_deg) > 90 ? 180 - std::abs(c.angle_deg) : std::abs(c.angle_deg), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Angles, MetricAngleSweep,
                         ::testing::Values(AngleCase{0, true}, AngleCase{20, true}, AngleCase{29, true},
                                           AngleCase{31, false}, AngleCase{60, false}, AngleCase{170, true},
                                           AngleCase{-25, true}),
                         [](const auto& info) {
                           return test::testName(
                               std::to_string(static_cast<int>(info.param.angle_deg + 360)));
                         });

TEST(GraspMetric, SmallPredictionFailsOnIoU) {
  // Opening 10 -> 10 x 5 = 50 px2 inside a 40 x 20 truth: IoU 50 / 800 < 0.25.
  EXPECT_FALSE(matchGrasp(rect(100, 100, 0, 10, 9), {rect(100, 100, 0, 40, 20)}).success);
}

TEST(JacquardFile, ReadsRectanglesWithImageAngle) {
  const std::string p = test::tempDir() + "/0_x_grasps.txt";
  std::ofstream(p) << "470.5;253.25;68.2615;25.5;13\n\n523;400;-10;30;26\n";
  const auto g = readJacquardGrasps(p);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_DOUBLE_EQ(g[0].center_px.x, 470.5);
  EXPECT_DOUBLE_EQ(g[0].center_px.y, 253.25);
  EXPECT_DOUBLE_EQ(g[0].angle_deg, -68.2615);
  EXPECT_DOUBLE_EQ(g[0].opening_px, 25.5);
  EXPECT_DOUBLE_EQ(g[1].jaw_px, 26);
}

TEST(JacquardFile, MalformedLinesNameTheFileAndLine) {
  const std::string dir = test::tempDir();
  for (const std::string& text :
       {std::string("1;2;3;4\n"), std::string("1;2;x;4;5\n"), std::string(""), std::string("1;2;3;0;5\n")}) {
    SCOPED_TRACE(text);
    const std::string p = dir + "/bad_grasps.txt";
    std::ofstream(p) << text;
    try {
      readJacquardGrasps(p);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.path(), p);
      if (!text.empty()) EXPECT_NE(std::string(e.what()).find("line 1"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace gw
