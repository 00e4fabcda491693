// The floor model + shadow model + graph cut (perception/floor_segmentation.hpp) on a synthetic
// scene with known answers: a light floor with an illumination gradient and seeded grain, a
// soft shadow (the floor at 85 % of its light), a white bar 5 px wide, and a two-coloured
// object (a white half and a black half). Each comes out as the model says.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "perception/floor_segmentation.hpp"
#include "perception/perception.hpp"
#include "support/floor_scene.hpp"

namespace gw {
namespace {

struct Scene {
  cv::Mat3b image;
  cv::Mat1b bar, two_colour, shadow;  ///< the true regions
};

double iouOf(const cv::Mat1b& a, const cv::Mat1b& b) {
  return static_cast<double>(cv::countNonZero(a & b)) / std::max(1, cv::countNonZero(a | b));
}

/// 400 x 400: floor gray 180 at the left to 196 at the right (+-2 gray of grain, seed 7); the
/// shadow a soft blob at 85 %; the bar from (60, 300) to (340, 300), 5 px wide; the object a
/// disc of radius 40 at (200, 130), its left half white (245), its right half black (30).
Scene makeScene() {
  Scene s;
  const cv::Size size(400, 400);
  cv::Mat1f gray(size);
  for (int v = 0; v < size.height; ++v)
    for (int u = 0; u < size.width; ++u) gray(v, u) = 180.0f + 16.0f * static_cast<float>(u) / size.width;
  std::mt19937_64 rng(7);
  std::normal_distribution<float> grain(0.0f, 2.0f);
  for (float& g : gray) g += grain(rng);
  cv::Mat1f light(size, 1.0f);
  s.shadow = cv::Mat1b::zeros(size);
  cv::ellipse(s.shadow, cv::Point(110, 230), cv::Size(45, 25), 0, 0, 360, cv::Scalar(255), cv::FILLED);
  light.setTo(0.85f, s.shadow);
  cv::GaussianBlur(light, light, cv::Size(), 3.0);
  gray = gray.mul(light);
  s.bar = cv::Mat1b::zeros(size);
  cv::rectangle(s.bar, cv::Rect(60, 298, 280, 5), cv::Scalar(255), cv::FILLED);
  gray.setTo(245.0f, s.bar);
  s.two_colour = cv::Mat1b::zeros(size);
  cv::circle(s.two_colour, cv::Point(200, 130), 40, cv::Scalar(255), cv::FILLED);
  cv::Mat1b left = s.two_colour.clone();
  left(cv::Rect(200, 0, 200, 400)).setTo(0);
  gray.setTo(245.0f, left);
  gray.setTo(30.0f, s.two_colour & ~left);
  s.image = test::tintedPhoto(gray, cv::Scalar(0, 0, 3));  // a warm tint
  return s;
}

TEST(FloorSegmentation, FindsTheThinBarAndTheTwoColouredObjectNotTheShadow) {
  const Scene s = makeScene();
  const FloorSegmentationResult r = segmentByFloorModel(s.image, FloorSegmentationParams{});
  ASSERT_FALSE(r.mask.empty());
  EXPECT_GE(iouOf(r.mask & s.bar, s.bar), 0.85) << r.message;
  EXPECT_GE(iouOf(r.mask & s.two_colour, s.two_colour), 0.9) << r.message;
  EXPECT_LT(cv::countNonZero(r.mask & s.shadow), cv::countNonZero(s.shadow) / 50) << r.message;
  EXPECT_GE(iouOf(r.mask, s.bar | s.two_colour), 0.9) << r.message;
  // The shadow layer holds the shadow's core.
  cv::Mat1b core;
  cv::erode(s.shadow, core, cv::Mat(), cv::Point(-1, -1), 6);
  EXPECT_GE(cv::countNonZero(r.model.shadow & core), cv::countNonZero(core) * 9 / 10);
}

TEST(FloorSegmentation, TheFloorModelFollowsTheIlluminationGradient) {
  const Scene s = makeScene();
  const FloorModel m = fitFloorModel(s.image, FloorModelParams{}, 4.0);
  ASSERT_FALSE(m.floor_lab.empty());
  // Gray 180 -> 196 across the image: L* rises from about 73 to 79.
  EXPECT_LT(m.floor_lab(10, 10)[0] + 4.0f, m.floor_lab(10, 389)[0]);
  EXPECT_LT(m.sigma[0], 1.5);
}

TEST(FloorSegmentation, ASmoothnessThatRemovesAFaintBarKeepsASharpOne) {
  // The edge term is contrast-sensitive: along the sharp bar's outline a label change costs
  // almost nothing, along a faint bar's (6 gray above the floor) it costs the full smoothness.
  Scene s = makeScene();
  cv::Mat1b faint = cv::Mat1b::zeros(s.image.size());
  cv::rectangle(faint, cv::Rect(60, 360, 280, 5), cv::Scalar(255), cv::FILLED);
  cv::add(s.image, cv::Scalar(6, 6, 6), s.image, faint);
  FloorSegmentationParams p;
  p.cut.smoothness = 300;
  const cv::Mat1b mask = segmentByFloorModel(s.image, p).mask;
  EXPECT_GT(iouOf(mask & s.bar, s.bar), 0.85);
  EXPECT_LT(iouOf(mask & faint, faint), 0.2);
}

TEST(FloorSegmentation, AutoTakesTheFloorModelOnColourAndTheThresholdOnGray) {
  const Scene s = makeScene();
  const PerceptionResult colour = perceive(s.image, PerceptionParams{});
  EXPECT_EQ(colour.segmentation.used, SegmentationMethod::FloorModel) << colour.segmentation.reason;
  cv::Mat1b lab = cv::Mat1b::zeros(200, 200);
  cv::circle(lab, cv::Point(100, 100), 40, cv::Scalar(220), cv::FILLED);
  cv::Mat3b lab_bgr;  // a gray picture stored as BGR is gray: the thesis's path
  cv::cvtColor(lab, lab_bgr, cv::COLOR_GRAY2BGR);
  EXPECT_EQ(perceive(lab, PerceptionParams{}).segmentation.used, SegmentationMethod::Threshold);
  EXPECT_EQ(perceive(lab_bgr, PerceptionParams{}).segmentation.used, SegmentationMethod::Threshold);
}

TEST(FloorSegmentation, AnObjectCutByTheBorderIsNotSelectedWhenAWholeOneExists) {
  Scene s = makeScene();
  // A large white block cut by the left border, larger than every whole object.
  cv::rectangle(s.image, cv::Rect(0, 20, 50, 150), cv::Scalar(250, 250, 250), cv::FILLED);
  const PerceptionResult r = perceive(s.image, PerceptionParams{});
  ASSERT_NE(r.selectedObject(), nullptr) << r.message;
  EXPECT_FALSE(r.selectedObject()->external().touches_border) << r.message;
  bool cut_found = false;
  for (const ObjectDescription& o : r.objects) cut_found = cut_found || o.external().touches_border;
  EXPECT_TRUE(cut_found);
}

}  // namespace
}  // namespace gw
