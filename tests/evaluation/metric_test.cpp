// The rectangle metric (evaluation/grasp_metric.hpp) and the Jacquard grasp
// file reader: known answers.
#include "evaluation/grasp_metric.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <opencv2/imgproc.hpp>
#include "common/error.hpp"
#include "common/image_file.hpp"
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
  EXPECT_DOUBLE_EQ(g[0].angle_deg, 68.2615);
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

// A parallel-jaw grasp closes along the normal of the faces it squeezes: where
// its opening line, walked from the centre, leaves the object, the mask's
// gradient is parallel to it. On the dev ladder (straight rails and rungs) that
// holds for the reader's angle, not for its mirror image (-angle, the dev
// README's formula), which cuts a rail at ~45 deg.
TEST(JacquardFile, DevGraspsCrossTheObjectAtTheReadAngle) {
  GW_REQUIRE_SHARED_DATA();
  const std::string dir = test::sharedDataDir() + "/jacquard_dev";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no jacquard_dev folder";
  int views = 0, n_all = 0;
  double read_all = 0, mirrored_all = 0;
  for (const DatasetView& v : listJacquardViews(dir)) {
    if (v.mask_path.empty() || v.name.find("1a9fa4c2") == std::string::npos) continue;
    SCOPED_TRACE(v.name);
    ++views;
    cv::Mat1f soft;
    readImageFile(v.mask_path, ImageReadMode::Gray8).convertTo(soft, CV_32F, 1.0 / 255);
    cv::GaussianBlur(soft, soft, {0, 0}, 2);
    cv::Mat1f gu, gv;
    cv::Sobel(soft, gu, CV_32F, 1, 0);
    cv::Sobel(soft, gv, CV_32F, 0, 1);
    const cv::Rect inside({}, soft.size());
    // |cos| between the opening direction and the boundary normal where the line leaves the object.
    const auto alignment = [&](cv::Point2d c, cv::Point2d dir, double reach_px) {
      for (double t = 0; t <= reach_px; t += 0.5) {
        const cv::Point q(cvRound(c.x + t * dir.x), cvRound(c.y + t * dir.y));
        if (!inside.contains(q)) return 0.0;
        if (soft(q) < 0.5) {
          const cv::Point2d g(gu(q), gv(q));
          return std::abs(g.dot(dir)) / std::max(1e-9, std::hypot(g.x, g.y));
        }
      }
      return 0.0;
    };
    double read = 0, mirrored = 0;
    int n = 0;
    for (const GraspRectangle& g : readJacquardGrasps(v.grasps_path)) {
      ++n;
      for (const double sign : {1.0, -1.0}) {
        const double a = sign * g.angle_deg * CV_PI / 180;
        const cv::Point2d dir(std::cos(a), std::sin(a));
        const double m =
            0.5 * (alignment(g.center_px, dir, g.opening_px) + alignment(g.center_px, -dir, g.opening_px));
        (sign > 0 ? read : mirrored) += m;
      }
    }
    // A view whose rails are near an image axis barely changes under the mirror: the sums decide.
    EXPECT_GT(read / n, 0.9) << "mean |cos| " << read / n << " vs mirrored " << mirrored / n;
    EXPECT_GE(read, mirrored);
    read_all += read;
    mirrored_all += mirrored;
    n_all += n;
  }
  EXPECT_EQ(views, 5);
  EXPECT_LT(mirrored_all / n_all, read_all / n_all - 0.15)
      << "mean |cos| " << read_all / n_all << " vs mirrored " << mirrored_all / n_all << ", " << n_all
      << " grasps";
}

}  // namespace
}  // namespace gw
