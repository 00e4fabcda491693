// Auto segmentation's many-coloured check (perception/second_colour.hpp): the flat-distance
// rule with known answers (flat = a painted part, a ramp = a shadow), and synthetic colour
// scenes where the gray threshold takes one part of a two-coloured object (auto must leave it)
// or a one-coloured object whole (auto must keep it).
#include "perception/second_colour.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "perception/background_model.hpp"
#include "perception/perception.hpp"
#include "support/floor_scene.hpp"

namespace gw {
namespace {

TEST(DistanceSpread, QuartilesOfKnownValues) {
  std::vector<float> d = {5, 1, 4, 2, 3};
  const DistanceSpread s = distanceSpread(d);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.spread, (4.0 - 2.0) / 3.0);
  std::vector<float> none;
  EXPECT_DOUBLE_EQ(distanceSpread(none).median, 0.0);
  EXPECT_FALSE(isSecondColour(distanceSpread(none), 1.0));
  std::vector<float> flat(100, 5.0f);
  EXPECT_FALSE(isSecondColour(distanceSpread(flat), 0.0)) << "no threshold";
}

struct SpreadCase {
  const char* name;
  double from_t, to_t;  ///< distances spread evenly over [from, to] x t
  bool second_colour;
};

void PrintTo(const SpreadCase& c, std::ostream* os) { *os << c.name; }

class SecondColourSweep : public ::testing::TestWithParam<SpreadCase> {};

TEST_P(SecondColourSweep, FlatDistancesAreAColourRampsAreAShadow) {
  const SpreadCase c = GetParam();
  SCOPED_TRACE(c.name);
  const double t = 4.0;
  std::vector<float> d;
  for (int i = 0; i <= 1000; ++i)
    d.push_back(static_cast<float>(t * (c.from_t + (c.to_t - c.from_t) * i / 1000.0)));
  EXPECT_EQ(isSecondColour(distanceSpread(d), t), c.second_colour);
}

INSTANTIATE_TEST_SUITE_P(Known, SecondColourSweep,
                         ::testing::Values(SpreadCase{"flat 2 t", 1.95, 2.05, true},
                                           SpreadCase{"flat 1.6 t", 1.55, 1.65, true},
                                           SpreadCase{"flat 10 t", 9.5, 10.5, true},
                                           SpreadCase{"flat 1.2 t: barely off", 1.15, 1.25, false},
                                           SpreadCase{"ramp 0-4 t: a shadow", 0.0, 4.0, false},
                                           SpreadCase{"ramp 1-7 t: mean 4 t, spread 0.75", 1.0, 7.0, false},
                                           SpreadCase{"ramp 2-6 t: mean 4 t, spread 0.5", 2.0, 6.0, true},
                                           SpreadCase{"ramp 2.5-3.5 t", 2.5, 3.5, true},
                                           SpreadCase{"ramp 0-14 t: beyond any shadow", 0.0, 14.0, true}),
                         [](const auto& info) { return "case" + std::to_string(info.index); });

struct ColourScene {
  cv::Mat3b image;
  cv::Rect object;  ///< the object's box (all of it is the object)
};

/// A 300 x 120 px bar on a gray floor (170, blotches and noise): left half dark red `(40, 40,
/// 150)` BGR, right half `right` (BGR).
ColourScene colourBarScene(const cv::Scalar& right) {
  const cv::Size size(480, 320);
  cv::Mat1b g;
  test::floorImage(size, 9).convertTo(g, CV_8U);
  ColourScene sc;
  cv::cvtColor(g, sc.image, cv::COLOR_GRAY2BGR);
  sc.object = cv::Rect(90, 100, 300, 120);
  sc.image(cv::Rect(90, 100, 150, 120)).setTo(cv::Scalar(40, 40, 150));
  sc.image(cv::Rect(240, 100, 150, 120)).setTo(right);
  return sc;
}

/// The border model's distances on `region` pixels outside `exclude`, in units of its threshold.
DistanceSpread restSpread(const cv::Mat& image, const cv::Rect& region, const cv::Rect& exclude,
                          double* t_sigma) {
  const BorderModelResult bm = segmentByBorderModel(image, BorderModelParams{}, ObjectPolarity::Auto);
  std::vector<float> d;
  for (int v = region.y; v < region.br().y; ++v)
    for (int u = region.x; u < region.br().x; ++u)
      if (!exclude.contains(cv::Point(u, v)) && bm.mask(v, u)) d.push_back(bm.distance(v, u));
  *t_sigma = bm.threshold_sigma;
  return distanceSpread(d);
}

void expectWholeBarFromAuto(const ColourScene& sc) {
  PerceptionParams thesis;
  thesis.segmentation.method = SegmentationMethod::Threshold;
  const PerceptionResult t = perceive(sc.image, thesis);
  ASSERT_NE(t.selectedObject(), nullptr);
  ASSERT_LT(t.selectedObject()->moments.area_px2, 0.6 * sc.object.area())
      << "premise: the threshold takes one half";
  const PerceptionResult r = perceive(sc.image, PerceptionParams{});
  EXPECT_NE(r.segmentation.used, SegmentationMethod::Threshold) << r.message;
  EXPECT_NE(r.segmentation.reason.find("many-coloured"), std::string::npos) << r.segmentation.reason;
  ASSERT_NE(r.selectedObject(), nullptr) << r.message;
  EXPECT_NEAR(r.selectedObject()->moments.area_px2, sc.object.area(), 0.05 * sc.object.area()) << r.message;
  EXPECT_NEAR(r.selectedObject()->moments.centroid_px.x, 239.5, 3) << r.message;
}

TEST(SegmentationAuto, ManyColouredObjectIsNotCutToOneColourByTheThreshold) {
  // The gray threshold keeps the dark half only (the yellow half is brighter than the floor);
  // the border model's colour distance holds both, so auto takes it and says why.
  expectWholeBarFromAuto(colourBarScene(cv::Scalar(170, 225, 240)));
}

TEST(SegmentationAuto, FaintSecondColourIsStillPartOfTheObject) {
  // The right half is a pale lilac, the floor's gray and only ~2 thresholds off it in colour,
  // but flat: a painted part, not a shadow.
  const ColourScene sc = colourBarScene(cv::Scalar(176, 170, 172));
  double t = 0;
  const DistanceSpread s = restSpread(sc.image, sc.object, cv::Rect(90, 100, 150, 120), &t);
  ASSERT_GE(s.median, 1.5 * t) << "premise: the lilac half passes the border model";
  ASSERT_LT(s.mean, 3 * t) << "premise: not far off the floor on average";
  expectWholeBarFromAuto(sc);
}

TEST(SegmentationAuto, ShadowBesideATwoColouredObjectIsNotItsRest) {
  // A dark-green and pale-yellow bar casts a soft shadow below it: the threshold takes the green
  // half, auto the whole bar without the shadow.
  const cv::Size size(480, 320);
  cv::Mat1f f = test::floorImage(size, 11);
  const cv::Rect bar(90, 100, 300, 80);
  cv::Mat1f shadow = cv::Mat1f::zeros(size);
  shadow(bar + cv::Point(6, 14)).setTo(-45);
  cv::GaussianBlur(shadow, shadow, cv::Size(), 6);
  f += shadow;
  cv::Mat1b g;
  f.convertTo(g, CV_8U);
  ColourScene sc;
  cv::cvtColor(g, sc.image, cv::COLOR_GRAY2BGR);
  sc.object = bar;
  sc.image(cv::Rect(90, 100, 150, 80)).setTo(cv::Scalar(40, 110, 30));
  sc.image(cv::Rect(240, 100, 150, 80)).setTo(cv::Scalar(170, 215, 222));
  expectWholeBarFromAuto(sc);
}

TEST(SegmentationAuto, ShadedSideOfALightObjectIsNotTheObject) {
  // A light box seen in perspective: its top face a pale cream a little brighter than the floor,
  // its side a 12 px gray band darker than it. The gray threshold takes the dark side alone; the border model
  // holds the top face beside it (flat), so auto leaves the threshold for the whole box.
  const cv::Size size(480, 320);
  cv::Mat1f f = test::floorImage(size, 5);
  const cv::Rect top(120, 100, 240, 100), side(120, 200, 240, 12);
  f(side).setTo(120);
  cv::Mat1b g;
  f.convertTo(g, CV_8U);
  cv::Mat3b image;
  cv::cvtColor(g, image, cv::COLOR_GRAY2BGR);
  image(top).setTo(cv::Scalar(180, 196, 206));  // a pale cream, gray ~196
  PerceptionParams thesis;
  thesis.segmentation.method = SegmentationMethod::Threshold;
  const PerceptionResult t = perceive(image, thesis);
  ASSERT_NE(t.selectedObject(), nullptr);
  ASSERT_LT(t.selectedObject()->moments.area_px2, 0.3 * (top | side).area())
      << "premise: the threshold takes the side";
  const PerceptionResult r = perceive(image, PerceptionParams{});
  EXPECT_NE(r.segmentation.reason.find("many-coloured"), std::string::npos) << r.segmentation.reason;
  ASSERT_NE(r.selectedObject(), nullptr) << r.message;
  EXPECT_GT(r.selectedObject()->moments.area_px2, 0.85 * (top | side).area()) << r.message;
  EXPECT_LT(r.selectedObject()->moments.area_px2, 1.05 * (top | side).area()) << r.message;
}

TEST(SegmentationAuto, OneColouredObjectKeepsTheThreshold) {
  const ColourScene sc = colourBarScene(cv::Scalar(40, 40, 150));
  const PerceptionResult r = perceive(sc.image, PerceptionParams{});
  EXPECT_EQ(r.segmentation.used, SegmentationMethod::Threshold) << r.message;
  ASSERT_NE(r.selectedObject(), nullptr) << r.message;
  EXPECT_NEAR(r.selectedObject()->moments.area_px2, sc.object.area(), 0.05 * sc.object.area()) << r.message;
}

}  // namespace
}  // namespace gw
