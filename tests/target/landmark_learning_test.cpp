// Landmark learning (alg. 6.1) on rendered templates, good and bad.
#include <gtest/gtest.h>

#include "stereo_rig.hpp"
#include "support/test_support.hpp"
#include "target/landmark_learning.hpp"

namespace gw {
namespace {

using test::idealRig;

/// Left/right images of a planar polygon (left-frame 3D corners).
std::pair<cv::Mat, cv::Mat> render(const StereoCalibration& c, const std::vector<Eigen::Vector3d>& P) {
  std::vector<cv::Point2d> l, r;
  for (const auto& p : P) {
    l.push_back(*project(c.left, p));
    r.push_back(*project(c.right, p - Eigen::Vector3d(c.baseline_m, 0, 0)));
  }
  return {test::drawPolygon({640, 480}, l), test::drawPolygon({640, 480}, r)};
}

std::vector<Eigen::Vector3d> rect(double cx, double cy, double w, double h, double angle_deg, double z) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : test::rotatedRect({cx, cy}, w, h, angle_deg)) out.emplace_back(p.x, p.y, z);
  return out;
}

TEST(LandmarkLearning, FindsTheSideNearestToTheBorder) {
  const StereoCalibration c = idealRig();
  const auto [L, R] = render(c, rect(0.06, 0.05, 0.08, 0.04, 5, 0.4));
  for (ImageBorder b : {ImageBorder::Bottom, ImageBorder::Top}) {
    SCOPED_TRACE(toString(b));
    const LandmarkLearningResult r = learnLandmark(L, R, b, c, std::nullopt);
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_EQ(r.images[0].corners.size(), 4u);
    EXPECT_NEAR(r.length_m, 0.08, 0.003);  // the 8 cm side
    EXPECT_NEAR(r.landmark.depth_m[0], 0.4, 0.01);
    const LandmarkFrame f = landmarkFrame(r.landmark, c, CameraSide::Left);
    const double y_expected = 0.05 + (b == ImageBorder::Bottom ? 0.02 : -0.02);
    EXPECT_NEAR(f.Pc.y(), y_expected, 0.003);
    EXPECT_NEAR(f.Pc.x(), 0.06, 0.003);
    EXPECT_LT(r.landmark.p_px[0][0].x, r.landmark.p_px[0][1].x);  // documented endpoint order
  }
  const LandmarkLearningResult side = learnLandmark(L, R, ImageBorder::Left, c, 0.5);
  ASSERT_TRUE(side.ok) << side.reason;
  EXPECT_DOUBLE_EQ(side.landmark.depth_m[1], 0.5);
  EXPECT_LT(side.landmark.p_px[0][0].y, side.landmark.p_px[0][1].y);
}

TEST(LandmarkLearning, BadTemplatesGiveAReason) {
  const StereoCalibration c = idealRig();
  auto expectReason = [&](const std::vector<Eigen::Vector3d>& poly, const std::string& what) {
    const auto [L, R] = render(c, poly);
    const LandmarkLearningResult r = learnLandmark(L, R, ImageBorder::Bottom, c, std::nullopt);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.reason.find(what), std::string::npos) << r.reason;
  };
  std::vector<Eigen::Vector3d> circle;
  for (int i = 0; i < 64; ++i)
    circle.emplace_back(0.05 * std::cos(i * M_PI / 32), 0.05 * std::sin(i * M_PI / 32), 0.4);
  expectReason(circle, "corners");
  expectReason({{-0.05, 0.03, 0.4}, {0.05, 0.03, 0.4}, {0.0, -0.05, 0.4}}, "corners");  // triangle
  expectReason(rect(0.0, 0.0, 0.06, 0.06, 45, 0.4), "equally close");                   // diamond
  expectReason({{-0.06, -0.03, 0.4}, {0.06, -0.03, 0.4}, {0.02, 0.03, 0.4}, {-0.02, 0.03, 0.4}},
               "rectangle");                                    // trapezium
  expectReason(rect(0.0, 0.13, 0.08, 0.06, 0, 0.4), "border");  // cut off
  const LandmarkLearningResult empty = learnLandmark(cv::Mat1b::zeros(480, 640), cv::Mat1b::zeros(480, 640),
                                                     ImageBorder::Bottom, c, std::nullopt);
  EXPECT_FALSE(empty.ok);
  EXPECT_NE(empty.reason.find("left image"), std::string::npos) << empty.reason;
  const auto [L, R] = render(c, rect(0.06, 0.05, 0.08, 0.04, 5, 0.4));
  const LandmarkLearningResult swapped = learnLandmark(R, L, ImageBorder::Bottom, c, std::nullopt);
  EXPECT_FALSE(swapped.ok);
  EXPECT_NE(swapped.reason.find("disparity"), std::string::npos) << swapped.reason;
}

}  // namespace
}  // namespace gw
