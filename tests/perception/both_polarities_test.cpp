// The border model's both_polarities (perception/second_colour.hpp mergeOtherPolarity): an
// object with a part brighter and a part darker than the floor is segmented whole, a bright
// object's soft shadow is not merged. Known answers on synthetic masks, then floor scenes.
#include <gtest/gtest.h>

#include <array>
#include <opencv2/imgproc.hpp>

#include "perception/background_model.hpp"
#include "perception/perception.hpp"
#include "perception/second_colour.hpp"
#include "support/floor_scene.hpp"

namespace gw {
namespace {

/// 200 x 100 masks: the kept object is the left block; the other polarity holds `other`
/// (255 inside), its distance `level` there (sigmas), 0 elsewhere; threshold t = 2.
struct MergeCase {
  cv::Mat1b mask = cv::Mat1b::zeros(100, 200), other = cv::Mat1b::zeros(100, 200);
  cv::Mat1f other_distance = cv::Mat1f::zeros(100, 200);
  MergeCase() { mask(cv::Rect(20, 20, 60, 60)).setTo(255); }
  void addOther(const cv::Rect& r, float level, float ramp = 0) {
    other(r).setTo(255);
    for (int v = r.y; v < r.br().y; ++v)
      for (int u = r.x; u < r.br().x; ++u)
        other_distance(v, u) = level + ramp * static_cast<float>(u - r.x) / static_cast<float>(r.width);
  }
  /// `drop_lstar` < 0: the other polarity is the brighter one; else its pixels' drop below the floor.
  OtherPolarityMerge run(float drop_lstar = -1) {
    cv::Mat1f drop;
    if (drop_lstar >= 0) drop = cv::Mat1f(mask.size(), drop_lstar);
    return mergeOtherPolarity(mask, other, other_distance, 2.0, drop, 5, 50);
  }
};

TEST(BorderModelBothPolarities, AFlatRegionBesideIsMerged) {
  MergeCase c;
  c.addOther(cv::Rect(80, 20, 40, 60), 5.0f);  // touching, flat at 2.5 t
  const OtherPolarityMerge m = c.run();
  EXPECT_EQ(m.regions, 1);
  EXPECT_EQ(m.area_px, 40 * 60);
  EXPECT_NEAR(m.distances.median, 5.0, 1e-6);
  EXPECT_EQ(cv::countNonZero(c.mask), 100 * 60);
  EXPECT_EQ(cv::countNonZero(m.merged), 40 * 60);
}

TEST(BorderModelBothPolarities, FarRampedOrTinyRegionsAreNotMerged) {
  MergeCase far;
  far.addOther(cv::Rect(90, 20, 40, 60), 20.0f);  // 10 px away: beyond the 5 px gap
  EXPECT_EQ(far.run().regions, 0);
  MergeCase ramp;
  ramp.addOther(cv::Rect(80, 20, 40, 60), 0.5f, 7.0f);  // 0.25 t rising to 3.75 t: a shadow's ramp
  EXPECT_EQ(ramp.run().regions, 0);
  MergeCase tiny;
  tiny.addOther(cv::Rect(80, 20, 5, 5), 20.0f);  // 25 px < min_area_px 50
  EXPECT_EQ(tiny.run().regions, 0);
  EXPECT_EQ(cv::countNonZero(tiny.mask), 60 * 60);
}

TEST(BorderModelBothPolarities, ADarkerRegionNeedsTheFarRuleOrAPartsDrop) {
  // Beside a bright object a flat darker region may be its shadow: merged from 6 t, or when its
  // median lies at least kDarkPartMinDropLstar below the floor.
  for (const float level : {4.0f, 8.0f, 11.0f, 13.0f, 20.0f})
    for (const float drop : {10.0f, 24.0f, 26.0f, 60.0f}) {
      SCOPED_TRACE(testing::Message() << "level " << level / 2 << " t, drop " << drop << " L*");
      MergeCase c;
      c.addOther(cv::Rect(80, 20, 40, 60), level);
      EXPECT_EQ(c.run(drop).regions, level >= 12.0f || drop >= kDarkPartMinDropLstar ? 1 : 0);
    }
}

/// A 300 x 120 bar on the test floor (gray 170): left half gray `left`, right half `right`, and
/// optionally a soft shadow (-45, blur 6 px) offset below it.
cv::Mat3b barScene(int left, int right, bool shadow) {
  const cv::Size size(480, 320);
  cv::Mat1f f = test::floorImage(size, 13);
  const cv::Rect bar(90, 100, 300, 120);
  if (shadow) {
    cv::Mat1f s = cv::Mat1f::zeros(size);
    s(bar + cv::Point(8, 16)).setTo(-45);
    cv::GaussianBlur(s, s, cv::Size(), 6);
    f += s;
  }
  f(cv::Rect(90, 100, 150, 120)).setTo(left);
  f(cv::Rect(240, 100, 150, 120)).setTo(right);
  cv::Mat1b g;
  f.convertTo(g, CV_8U);
  cv::Mat3b image;
  cv::cvtColor(g, image, cv::COLOR_GRAY2BGR);
  return image;
}

constexpr double kBarArea = 300.0 * 120.0;

double selectedArea(const PerceptionResult& r) {
  return r.selectedObject() ? r.selectedObject()->moments.area_px2 : 0.0;
}

class BlackAndWhiteBar : public testing::TestWithParam<int> {};

TEST_P(BlackAndWhiteBar, IsSegmentedWholeByTheBorderModelAndByAuto) {
  const cv::Mat3b image = barScene(GetParam(), 245, false);
  PerceptionParams one;
  one.segmentation.method = SegmentationMethod::BorderModel;
  one.segmentation.border_model.both_polarities = false;
  ASSERT_LT(selectedArea(perceive(image, one)), 0.6 * kBarArea) << "premise: one polarity is half the bar";
  PerceptionParams both = one;
  both.segmentation.border_model.both_polarities = true;
  const PerceptionResult b = perceive(image, both);
  EXPECT_NEAR(selectedArea(b), kBarArea, 0.04 * kBarArea) << b.message;
  EXPECT_NE(b.message.find("other polarity"), std::string::npos) << b.message;
  const PerceptionResult a = perceive(image, PerceptionParams{});
  EXPECT_NEAR(selectedArea(a), kBarArea, 0.04 * kBarArea) << a.message;
}

// Dark halves from black to the gray 100 (70 below the floor).
INSTANTIATE_TEST_SUITE_P(DarkHalves, BlackAndWhiteBar, testing::Values(20, 60, 100));

TEST(BorderModelBothPolarities, ASoftShadowOfAWhiteObjectIsNotMerged) {
  const cv::Mat3b image = barScene(235, 235, true);
  PerceptionParams p;
  p.segmentation.method = SegmentationMethod::BorderModel;
  const PerceptionResult r = perceive(image, p);
  EXPECT_EQ(r.segmentation.border_model.other_polarity_regions, 0) << r.message;
  EXPECT_NEAR(selectedArea(r), kBarArea, 0.04 * kBarArea) << r.message;
}

TEST(BorderModel, BothPolaritiesEqualTwoForcedRuns) {
  const cv::Mat3b image = barScene(20, 245, true);
  const std::array<BorderModelResult, 2> both =
      segmentByBorderModelBothPolarities(image, BorderModelParams{});
  const ObjectPolarity pols[2] = {ObjectPolarity::BrightObject, ObjectPolarity::DarkObject};
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE(i);
    const BorderModelResult one = segmentByBorderModel(image, BorderModelParams{}, pols[i]);
    const BorderModelResult& b = both[static_cast<std::size_t>(i)];
    EXPECT_EQ(b.polarity, pols[i]);
    EXPECT_EQ(cv::norm(b.mask, one.mask, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(b.distance, one.distance, cv::NORM_INF), 0.0);
    EXPECT_EQ(b.threshold_sigma, one.threshold_sigma);
    EXPECT_EQ(b.message, one.message);
  }
}

TEST(BorderModel, GrabCutDoesNotDependOnTheThreadsRandomState) {
  // GrabCut's k-means reads cv::theRNG(): whatever ran before on the thread, the same mask.
  const cv::Mat3b image = barScene(60, 200, true);
  BorderModelParams p;
  p.grabcut = true;
  cv::theRNG().state = 1;
  const BorderModelResult a = segmentByBorderModel(image, p);
  ASSERT_TRUE(a.grabcut_applied) << a.message;
  cv::theRNG().state = 987654321;
  const BorderModelResult b = segmentByBorderModel(image, p);
  EXPECT_EQ(cv::norm(a.mask, b.mask, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::theRNG().state, 987654321u) << "the caller's state is given back";
}

TEST(SegmentationAutoDarkTones, ADarkObjectsLighterDarkPartIsItsRest) {
  // Halves gray 20 and 105 on the floor's 170: the threshold takes the black half; the other
  // half is darker than the floor too (~25 L* below it), so it is read on the shadows' side.
  const cv::Mat3b image = barScene(20, 105, false);
  PerceptionParams thesis;
  thesis.segmentation.method = SegmentationMethod::Threshold;
  ASSERT_LT(selectedArea(perceive(image, thesis)), 0.6 * kBarArea) << "premise: the threshold takes one half";
  const PerceptionResult a = perceive(image, PerceptionParams{});
  EXPECT_NE(a.segmentation.reason.find("darker than the floor"), std::string::npos) << a.segmentation.reason;
  EXPECT_NEAR(selectedArea(a), kBarArea, 0.04 * kBarArea) << a.message;
}

TEST(SegmentationAutoDarkTones, ADarkObjectsSoftShadowIsNotItsRest) {
  // A black bar and its soft shadow (-45 gray, ~14 L* at its core): auto keeps the bar alone.
  const cv::Mat3b image = barScene(20, 20, true);
  const PerceptionResult a = perceive(image, PerceptionParams{});
  EXPECT_EQ(a.segmentation.reason.find("many-coloured"), std::string::npos) << a.segmentation.reason;
  EXPECT_NEAR(selectedArea(a), kBarArea, 0.04 * kBarArea) << a.message;
}

}  // namespace
}  // namespace gw
