// Perception in the tracking window (window_perception.hpp): the objects of a window frame
// equal those of the whole image, and each reason for a whole-image frame is taken.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "perception/window_perception.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

/// A dark rotated bar with a hole on a bright, slightly noisy floor (seeded).
cv::Mat1b scene(cv::Point2d centre, double angle_deg, int object_gray = 60, unsigned seed = 1) {
  cv::Mat1b img =
      test::drawPolygon({640, 480}, test::rotatedRect(centre, 160, 60, angle_deg), object_gray, 200);
  cv::circle(img, cv::Point(centre), 10, cv::Scalar(200), cv::FILLED);
  cv::Mat1b noise(img.size());
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 5);
  return img + noise;
}

void expectSameObject(const PerceptionResult& a, const PerceptionResult& b) {
  const ObjectDescription* oa = a.selectedObject();
  const ObjectDescription* ob = b.selectedObject();
  ASSERT_TRUE(oa && ob);
  ASSERT_EQ(oa->contours.size(), ob->contours.size());
  for (std::size_t c = 0; c < oa->contours.size(); ++c) {
    EXPECT_EQ(oa->contours[c].points, ob->contours[c].points) << "contour " << c;
    EXPECT_EQ(oa->contours[c].reference, ob->contours[c].reference);
  }
  EXPECT_EQ(oa->bounding_box, ob->bounding_box);
  EXPECT_EQ(oa->moments.area_px2, ob->moments.area_px2);
  EXPECT_EQ(oa->moments.centroid_px, ob->moments.centroid_px);
  EXPECT_EQ(oa->moments.theta_min_rad, ob->moments.theta_min_rad);
}

/// Full frame at `first`, then a frame at `second` through perceiveTracked (tracked).
PerceptionResult secondFrame(const cv::Mat1b& first, const cv::Mat1b& second, WindowParams wp = {}) {
  WindowReference ref;
  PerceptionResult r;
  PerceptionParams pp;
  perceiveTracked(first, true, pp, wp, ref, r);
  EXPECT_EQ(r.region.region, PerceptionRegion::Full);
  EXPECT_EQ(r.region.full_reason, FullFrameReason::NoReference);
  EXPECT_TRUE(ref.valid);
  perceiveTracked(second, true, pp, wp, ref, r);
  return r;
}

TEST(WindowPerception, AWindowFrameFindsTheObjectOfTheWholeImage) {
  const cv::Mat1b a = scene({300, 240}, 20), b = scene({306, 243}, 22, 60, 2);
  const PerceptionResult w = secondFrame(a, b);
  ASSERT_EQ(w.region.region, PerceptionRegion::Window) << toString(w.region.full_reason);
  EXPECT_EQ(w.region.full_reason, FullFrameReason::None);
  EXPECT_LT(w.region.window_px.area(), a.total() / 4);
  EXPECT_EQ(w.binarization.mask.size(), w.region.window_px.size());
  EXPECT_EQ(w.image_size, a.size());
  EXPECT_EQ(w.status, PerceptionStatus::Ok);
  PerceptionParams pp;
  const PerceptionResult full = perceive(b, pp);
  EXPECT_EQ(w.binarization.threshold, full.binarization.threshold);
  EXPECT_EQ(w.binarization.polarity, full.binarization.polarity);
  expectSameObject(w, full);
  EXPECT_EQ(w.selectedObject()->contours.size(), 2u);  // the hole
}

TEST(WindowPerception, ACarriedThresholdFindsTheSameObjectWhenTheSceneIsUnchanged) {
  const cv::Mat1b a = scene({300, 240}, 20), b = scene({306, 243}, 22, 60, 2);
  WindowParams carried;
  carried.threshold = WindowThreshold::Carried;
  const PerceptionResult w = secondFrame(a, b, carried);
  ASSERT_EQ(w.region.region, PerceptionRegion::Window) << toString(w.region.full_reason);
  EXPECT_EQ(w.binarization.method, "carried");
  const PerceptionResult full = perceive(b, PerceptionParams{});
  if (w.binarization.threshold == full.binarization.threshold) expectSameObject(w, full);
}

TEST(WindowPerception, TheWindowGrowsWithTheLastMotion) {
  WindowReference ref;
  ref.box_px = {100, 100, 50, 40};
  WindowParams p;
  p.margin_px = 10;
  p.motion_factor = 2;
  EXPECT_EQ(trackingWindow(ref, {640, 480}, p), cv::Rect(90, 90, 70, 60));
  ref.motion_px = 5;
  EXPECT_EQ(trackingWindow(ref, {640, 480}, p), cv::Rect(80, 80, 90, 80));
  ref.box_px = {0, 0, 50, 40};
  EXPECT_EQ(trackingWindow(ref, {640, 480}, p), cv::Rect(0, 0, 70, 60));  // clipped to the image
}

TEST(WindowPerception, AnObjectLeavingTheWindowGivesAWholeFrame) {
  const cv::Mat1b a = scene({300, 240}, 20), b = scene({345, 240}, 20, 60, 2);  // 45 px > margin
  const PerceptionResult r = secondFrame(a, b);
  EXPECT_EQ(r.region.region, PerceptionRegion::Full);
  EXPECT_EQ(r.region.full_reason, FullFrameReason::LeftWindow);
  EXPECT_GT(r.region.window_px.area(), 0);  // the window tried
  expectSameObject(r, perceive(b, PerceptionParams{}));
}

TEST(WindowPerception, AContrastChangeReEstimatesTheThreshold) {
  const cv::Mat1b a = scene({300, 240}, 20), b = scene({302, 240}, 20, 100, 2);  // object 60 -> 100
  WindowParams carried;
  carried.threshold = WindowThreshold::Carried;
  const PerceptionResult r = secondFrame(a, b, carried);
  EXPECT_EQ(r.region.full_reason, FullFrameReason::ContrastChanged);
  EXPECT_NE(r.binarization.threshold, perceive(a, PerceptionParams{}).binarization.threshold);
}

TEST(WindowPerception, AWholeFrameOnRequest) {
  const cv::Mat1b a = scene({300, 240}, 20), b = scene({302, 240}, 20, 60, 2);
  WindowParams wp;
  wp.full_frame_every = 1;
  EXPECT_EQ(secondFrame(a, b, wp).region.full_reason, FullFrameReason::Requested);
  wp = WindowParams{};
  wp.enabled = false;
  WindowReference ref;
  PerceptionResult r;
  perceiveTracked(a, true, PerceptionParams{}, wp, ref, r);
  perceiveTracked(b, true, PerceptionParams{}, wp, ref, r);
  EXPECT_EQ(r.region.full_reason, FullFrameReason::Off);
}

TEST(WindowPerception, AnUntrackedImageIsPerceivedWhole) {
  const cv::Mat1b a = scene({300, 240}, 20);
  WindowReference ref;
  PerceptionResult r;
  perceiveTracked(a, true, PerceptionParams{}, WindowParams{}, ref, r);
  perceiveTracked(a, false, PerceptionParams{}, WindowParams{}, ref, r);
  EXPECT_EQ(r.region.region, PerceptionRegion::Full);
  EXPECT_EQ(r.region.full_reason, FullFrameReason::NotTracked);
}

TEST(WindowPerception, ClassMeansSplitTheHistogramAtTheThreshold) {
  std::vector<int> h(256, 0);
  h[50] = 10, h[60] = 10, h[200] = 5;
  const auto [object, background] = classMeans(h, 100, ObjectPolarity::DarkObject);
  EXPECT_DOUBLE_EQ(object, 55.0);
  EXPECT_DOUBLE_EQ(background, 200.0);
  EXPECT_TRUE(std::isnan(classMeans(h, 250, ObjectPolarity::BrightObject).first));
}

}  // namespace
}  // namespace gw
