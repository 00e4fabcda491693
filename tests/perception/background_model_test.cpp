// Border-model segmentation (perception/background_model.hpp) and the auto
// choice of the segmentation method (perception/segmentation.hpp), on
// synthetic scenes with known masks: a textured floor with seeded noise,
// low-frequency blotches and a soft shadow, and a lab scene.
#include "perception/background_model.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "perception/background_mask.hpp"
#include "perception/perception.hpp"
#include "support/floor_scene.hpp"

namespace gw {
namespace {

double iou(const cv::Mat1b& a, const cv::Mat1b& b) {
  return static_cast<double>(cv::countNonZero(a & b)) / std::max(1, cv::countNonZero(a | b));
}

using test::floorImage;

struct Scene {
  cv::Mat3b image;
  cv::Mat1b truth;
};

/// A disc of gray `object_gray` at the centre; with `shadow`, a blurred dark
/// crescent (-40 gray) beside it.
Scene floorScene(int object_gray, bool shadow, int seed) {
  const cv::Size size(320, 240);
  cv::Mat1f f = floorImage(size, seed);
  if (shadow) {
    cv::Mat1f s = cv::Mat1f::zeros(size);
    cv::circle(s, cv::Point(150, 126), 42, cv::Scalar(-40), cv::FILLED);
    cv::GaussianBlur(s, s, cv::Size(), 5);
    f += s;
  }
  Scene sc;
  sc.truth = cv::Mat1b::zeros(size);
  cv::circle(sc.truth, cv::Point(160, 120), 40, cv::Scalar(255), cv::FILLED);
  cv::Mat1f obj(size, static_cast<float>(object_gray));
  cv::RNG rng(static_cast<std::uint64_t>(seed + 7));
  cv::Mat1f n(size);
  rng.fill(n, cv::RNG::NORMAL, 0, 1);
  obj += n;
  obj.copyTo(f, sc.truth);
  cv::Mat1b g;
  f.convertTo(g, CV_8U);
  cv::cvtColor(g, sc.image, cv::COLOR_GRAY2BGR);
  return sc;
}

struct FloorCase {
  const char* name;
  int object_gray;
  bool shadow;
  ObjectPolarity expected;
};

class BorderModelSweep : public ::testing::TestWithParam<FloorCase> {};

TEST_P(BorderModelSweep, FindsTheObjectWithItsPolarity) {
  const FloorCase c = GetParam();
  for (int seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE(std::string(c.name) + " seed " + std::to_string(seed));
    const Scene sc = floorScene(c.object_gray, c.shadow, seed);
    const BorderModelResult r = segmentByBorderModel(sc.image, BorderModelParams{});
    EXPECT_EQ(r.polarity, c.expected) << r.message;
    EXPECT_GT(iou(r.mask, sc.truth), 0.9) << r.message;
    EXPECT_GE(r.threshold_sigma, BorderModelParams{}.min_threshold_sigma);
    EXPECT_EQ(r.distance.size(), sc.image.size());
  }
}

INSTANTIATE_TEST_SUITE_P(Floors, BorderModelSweep,
                         ::testing::Values(FloorCase{"bright", 215, false, ObjectPolarity::BrightObject},
                                           FloorCase{"bright_with_shadow", 215, true,
                                                     ObjectPolarity::BrightObject},
                                           FloorCase{"dark", 110, false, ObjectPolarity::DarkObject}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(BorderModel, GrabCutRefinementKeepsTheObject) {
  const Scene sc = floorScene(215, false, 5);
  BorderModelParams p;
  p.grabcut = true;
  const BorderModelResult r = segmentByBorderModel(sc.image, p);
  EXPECT_TRUE(r.grabcut_applied);
  EXPECT_GT(iou(r.mask, sc.truth), 0.9);
}

TEST(BorderModel, LeavesTheInputImageUntouchedAndRepeats) {
  // The smoothing once ran in place on the caller's colour image: every call
  // blurred it further, and a second perceive() of the same image differed.
  const Scene sc = floorScene(215, true, 3);
  const cv::Mat3b original = sc.image.clone();
  PerceptionParams p;
  p.segmentation.method = SegmentationMethod::BorderModel;
  const PerceptionResult first = perceive(sc.image, p);
  EXPECT_EQ(cv::norm(sc.image, original, cv::NORM_INF), 0.0);
  const PerceptionResult second = perceive(sc.image, p);
  ASSERT_EQ(first.objects.size(), second.objects.size());
  EXPECT_EQ(cv::countNonZero(first.binarization.mask != second.binarization.mask), 0);
}

TEST(BorderModel, BorderObjectFractionCountsTheStrip) {
  cv::Mat1b m = cv::Mat1b::zeros(100, 100);
  m(cv::Rect(0, 0, 100, 5)).setTo(255);  // the whole top strip of width 5
  EXPECT_NEAR(borderObjectFraction(m, 5), 500.0 / (100 * 100 - 90 * 90), 1e-12);
  EXPECT_EQ(borderObjectFraction(cv::Mat1b::zeros(100, 100), 5), 0.0);
}

TEST(SegmentationAuto, TexturedFloorFindsTheObjectAndSaysWhy) {
  const Scene sc = floorScene(215, true, 2);
  const PerceptionResult r = perceive(sc.image, PerceptionParams{});
  ASSERT_EQ(r.status, PerceptionStatus::Ok) << r.message;
  EXPECT_NE(r.segmentation.reason.find("auto:"), std::string::npos);
  EXPECT_NE(r.message.find(r.segmentation.reason), std::string::npos);
  const ObjectDescription* o = r.selectedObject();
  ASSERT_NE(o, nullptr);
  EXPECT_NEAR(o->moments.centroid_px.x, 160, 2);
  EXPECT_NEAR(o->moments.centroid_px.y, 120, 2);
}

TEST(SegmentationAuto, LabSceneKeepsTheThreshold) {
  cv::Mat1b img(240, 320, uchar(200));
  img(cv::Rect(100, 80, 120, 60)).setTo(40);
  const PerceptionResult r = perceive(img, PerceptionParams{});
  ASSERT_EQ(r.status, PerceptionStatus::Ok);
  EXPECT_EQ(r.segmentation.used, SegmentationMethod::Threshold);
  EXPECT_NE(r.segmentation.reason.find("threshold kept"), std::string::npos) << r.segmentation.reason;
}

TEST(SegmentationAuto, IgnoresBorderObjectsWhenAnObjectIsInside) {
  Scene sc = floorScene(215, false, 3);
  // Larger than the disc, touching the left border only (7% of the border strip).
  cv::rectangle(sc.image, cv::Rect(0, 80, 100, 80), cv::Scalar(235, 235, 235), cv::FILLED);
  PerceptionParams p;
  p.segmentation.method = SegmentationMethod::BorderModel;
  const PerceptionResult r = perceive(sc.image, p);
  ASSERT_NE(r.selectedObject(), nullptr);
  EXPECT_FALSE(r.selectedObject()->external().touches_border);
  p.segmentation.border_objects = BorderObjects::Keep;
  EXPECT_TRUE(perceive(sc.image, p).selectedObject()->external().touches_border);
}

TEST(SegmentationAuto, ReportsCompetingObjects) {
  Scene sc = floorScene(215, false, 4);
  cv::circle(sc.image, cv::Point(50, 60), 36, cv::Scalar(225, 225, 225), cv::FILLED);
  PerceptionParams p;
  p.segmentation.method = SegmentationMethod::BorderModel;
  const PerceptionResult r = perceive(sc.image, p);
  EXPECT_EQ(r.competing_objects, 1) << r.message;
  EXPECT_NE(r.message.find("compete"), std::string::npos);
}

}  // namespace
}  // namespace gw

namespace gw {
namespace {

TEST(SegmentationAuto, ThresholdWithoutObjectFallsBackToTheBorderModel) {
  // A small bright disc on a floor whose dark speckle dominates the histogram's minority class.
  cv::Mat1b img(240, 320, uchar(180));
  cv::RNG rng(3);
  for (int i = 0; i < 3000; ++i) img(rng.uniform(0, 240), rng.uniform(0, 320)) = 60;
  cv::circle(img, cv::Point(160, 120), 25, cv::Scalar(230), cv::FILLED);
  const PerceptionResult r = perceive(img, PerceptionParams{});
  EXPECT_EQ(r.segmentation.used, SegmentationMethod::BorderModel) << r.message;
  EXPECT_NE(r.segmentation.reason.find("-> border_model"), std::string::npos) << r.segmentation.reason;
  ASSERT_NE(r.selectedObject(), nullptr) << r.message;
  EXPECT_NEAR(r.selectedObject()->moments.centroid_px.x, 160, 2);
}

}  // namespace
}  // namespace gw

namespace gw {
namespace {

/// The speckled floor of the test above, in colour: the threshold is not coherent.
cv::Mat3b speckledColourFloor() {
  cv::Mat1b img(240, 320, uchar(180));
  cv::RNG rng(3);
  for (int i = 0; i < 3000; ++i) img(rng.uniform(0, 240), rng.uniform(0, 320)) = 60;
  cv::circle(img, cv::Point(160, 120), 25, cv::Scalar(230), cv::FILLED);
  cv::Mat3b bgr;
  cv::cvtColor(img, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

TEST(SegmentationAuto, ColourFallbackIsRefinedByGrabCutWithinItsBudget) {
  const cv::Mat3b img = speckledColourFloor();
  PerceptionParams p;
  const PerceptionResult r = perceive(img, p);
  EXPECT_EQ(r.segmentation.used, SegmentationMethod::BorderModelGrabCut) << r.message;
  EXPECT_NE(r.segmentation.reason.find("-> border_model_grabcut"), std::string::npos)
      << r.segmentation.reason;
  EXPECT_TRUE(r.segmentation.border_model.grabcut_applied) << r.message;
  ASSERT_NE(r.selectedObject(), nullptr) << r.message;
  EXPECT_NEAR(r.selectedObject()->moments.area_px2, CV_PI * 25 * 25, 0.05 * CV_PI * 25 * 25);
  // A region larger than the budget (the disc's box + margin is about 70 x 70 px): not refined, and said so.
  p.segmentation.auto_grabcut_max_px2 = 1000;
  const PerceptionResult s = perceive(img, p);
  EXPECT_FALSE(s.segmentation.border_model.grabcut_applied);
  EXPECT_NE(s.message.find("GrabCut skipped: its region"), std::string::npos) << s.message;
  ASSERT_NE(s.selectedObject(), nullptr) << s.message;
  // 0: never, the plain border model.
  p.segmentation.auto_grabcut_max_px2 = 0;
  EXPECT_EQ(perceive(img, p).segmentation.used, SegmentationMethod::BorderModel);
}

}  // namespace
}  // namespace gw

namespace gw {
namespace {

TEST(SegmentationAuto, UnevenlyLitFloorIsNotSplitByTheThreshold) {
  // A floor lit from the right (gray 110 -> 210 across the image, noise sigma 6) and a
  // bright disc (235) left of the centre: no two modes, and the threshold cuts the floor.
  cv::Mat1f f(240, 320);
  for (int x = 0; x < f.cols; ++x) f.col(x).setTo(110.0f + 100.0f * x / (f.cols - 1));
  cv::Mat1f n(f.size());
  cv::RNG rng(11);
  rng.fill(n, cv::RNG::NORMAL, 0, 6);
  f += n;
  cv::circle(f, cv::Point(120, 120), 30, cv::Scalar(235), cv::FILLED);
  cv::Mat1b img;
  f.convertTo(img, CV_8U);
  PerceptionParams thesis;
  thesis.segmentation.method = SegmentationMethod::Threshold;
  const PerceptionResult t = perceive(img, thesis);
  ASSERT_NE(t.selectedObject(), nullptr) << t.message;
  ASSERT_TRUE(t.not_bimodal) << t.message;
  ASSERT_TRUE(t.selectedObject()->external().touches_border) << "premise: the threshold splits the floor";
  const PerceptionResult r = perceive(img, PerceptionParams{});
  EXPECT_NE(r.segmentation.used, SegmentationMethod::Threshold) << r.message;
  EXPECT_NE(r.segmentation.reason.find("touches the image border"), std::string::npos)
      << r.segmentation.reason;
  ASSERT_NE(r.selectedObject(), nullptr) << r.message;
  EXPECT_FALSE(r.selectedObject()->external().touches_border);
  EXPECT_NEAR(r.selectedObject()->moments.centroid_px.x, 120, 2) << r.message;
  EXPECT_NEAR(r.selectedObject()->moments.centroid_px.y, 120, 2) << r.message;
  EXPECT_NEAR(r.selectedObject()->moments.area_px2, CV_PI * 30 * 30, 0.08 * CV_PI * 30 * 30) << r.message;
}

}  // namespace
}  // namespace gw

namespace gw {
namespace {

TEST(BorderMask, HalfContrastPutsABlurredStepEdgeBackInPlace) {
  // A disc of radius 30 px and contrast C = 40, blurred with sigma 2 px, thresholded
  // low (C / 10): the mask spreads ~2.5 px beyond the disc; half contrast brings it back.
  cv::Mat1f d = cv::Mat1f::zeros(160, 160);
  cv::circle(d, cv::Point(80, 80), 30, cv::Scalar(40), cv::FILLED);
  cv::GaussianBlur(d, d, cv::Size(), 2);
  cv::Mat1b mask = d > 4.0f;
  const double spread_px2 = cv::countNonZero(mask);
  ASSERT_GT(spread_px2, 1.1 * CV_PI * 30 * 30);
  EXPECT_GT(placeEdgesAtHalfContrast(mask, d, 6), 0);
  EXPECT_NEAR(cv::countNonZero(mask), CV_PI * 30 * 30, 0.02 * CV_PI * 30 * 30);
  // reach 0: unchanged; deep pixels are kept whatever their contrast (a dim core stays).
  cv::Mat1b same = d > 4.0f;
  EXPECT_EQ(placeEdgesAtHalfContrast(same, d, 0), 0);
  cv::Mat1f dim = d.clone();
  cv::circle(dim, cv::Point(80, 80), 8, cv::Scalar(5), cv::FILLED);
  cv::Mat1b m2 = d > 4.0f;
  placeEdgesAtHalfContrast(m2, dim, 6);
  EXPECT_EQ(m2(80, 80), 255);
}

TEST(BorderModel, TwoChannelImageUsesItsFirstChannel) {
  // Gray + alpha (2 channels): segmented on the gray channel, no exception.
  cv::Mat1b gray(120, 160, uchar(90));
  cv::circle(gray, cv::Point(80, 60), 25, cv::Scalar(220), cv::FILLED);
  cv::Mat ga;
  cv::merge(std::vector<cv::Mat>{gray, cv::Mat1b(gray.size(), uchar(255))}, ga);
  ASSERT_EQ(ga.channels(), 2);
  const BorderModelResult r = segmentByBorderModel(ga, BorderModelParams{}, ObjectPolarity::Auto);
  EXPECT_EQ(r.polarity, ObjectPolarity::BrightObject);
  const cv::Mat1b truth = gray > 150;
  EXPECT_GT(iou(r.mask, truth), 0.95);
}

}  // namespace
}  // namespace gw
