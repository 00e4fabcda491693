// The floor model's segmentation (perception/floor_segmentation.hpp) and the auto choice of
// the segmentation method (perception/segmentation.hpp), on synthetic scenes with known masks:
// a textured floor with seeded noise, low-frequency blotches and a soft shadow, and lab scenes.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <thread>
#include <vector>

#include "perception/floor_segmentation.hpp"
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
  sc.image = test::tintedPhoto(f, cv::Scalar(0, 0, 3));  // a warm tint
  return sc;
}

struct FloorCase {
  const char* name;
  int object_gray;
  bool shadow;
};

class FloorModelSweep : public ::testing::TestWithParam<FloorCase> {};

TEST_P(FloorModelSweep, FindsTheObjectNotItsShadow) {
  const FloorCase c = GetParam();
  for (int seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE(std::string(c.name) + " seed " + std::to_string(seed));
    const Scene sc = floorScene(c.object_gray, c.shadow, seed);
    const FloorSegmentationResult r = segmentByFloorModel(sc.image, FloorSegmentationParams{});
    EXPECT_GT(iou(r.mask, sc.truth), 0.9) << r.message;
    EXPECT_EQ(r.model.distance.size(), sc.image.size());
  }
}

// Bright and dark objects: the dark one (gray 60 on 170, L* ratio ~0.4) is darker than the
// darkest shadow (shadow_min_ratio 0.6).
INSTANTIATE_TEST_SUITE_P(Floors, FloorModelSweep,
                         ::testing::Values(FloorCase{"bright", 215, false},
                                           FloorCase{"bright_with_shadow", 215, true},
                                           FloorCase{"dark", 60, false}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(FloorModel, ADarkGrayObjectWithinTheShadowRatioIsTakenForAShadow) {
  // The model's stated limit: gray 120 on 170 (L* ratio ~0.75) of the floor's chromaticity is
  // what a shadow looks like; with no shadow allowed (ratio 1) it is object.
  const Scene sc = floorScene(120, false, 2);
  FloorSegmentationParams p;
  EXPECT_LT(iou(segmentByFloorModel(sc.image, p).mask, sc.truth), 0.2);
  p.model.shadow_min_ratio = 1.0;
  EXPECT_GT(iou(segmentByFloorModel(sc.image, p).mask, sc.truth), 0.9);
}

TEST(FloorModel, LeavesTheInputImageUntouchedAndRepeats) {
  const Scene sc = floorScene(215, true, 3);
  const cv::Mat3b original = sc.image.clone();
  PerceptionParams p;
  p.segmentation.method = SegmentationMethod::FloorModel;
  const PerceptionResult first = perceive(sc.image, p);
  EXPECT_EQ(cv::norm(sc.image, original, cv::NORM_INF), 0.0);
  const PerceptionResult second = perceive(sc.image, p);
  ASSERT_EQ(first.objects.size(), second.objects.size());
  EXPECT_EQ(cv::countNonZero(first.binarization.mask != second.binarization.mask), 0);
}

TEST(FloorModel, ThreadsFittingAtOnceGiveTheSameModelAsOne) {
  // CTest runs each test in a fresh process, so these are the process's first colour
  // conversions: under the sanitizers a race in filling the colour tables shows as a leak.
  const Scene sc = floorScene(215, true, 5);
  PerceptionParams p;
  p.segmentation.method = SegmentationMethod::FloorModel;
  std::vector<PerceptionResult> results(4);
  std::vector<std::thread> threads;
  for (PerceptionResult& r : results) threads.emplace_back([&] { r = perceive(sc.image, p); });
  for (std::thread& t : threads) t.join();
  for (const PerceptionResult& r : results)
    EXPECT_EQ(cv::countNonZero(r.binarization.mask != results[0].binarization.mask), 0);
  EXPECT_GT(iou(results[0].binarization.mask, sc.truth), 0.9);
}

TEST(SegmentationAuto, ColourImageTakesTheFloorModelAndSaysWhy) {
  const Scene sc = floorScene(215, true, 2);
  const PerceptionResult r = perceive(sc.image, PerceptionParams{});
  ASSERT_EQ(r.status, PerceptionStatus::Ok) << r.message;
  EXPECT_EQ(r.segmentation.used, SegmentationMethod::FloorModel);
  EXPECT_NE(r.message.find("auto: colour image -> floor_model"), std::string::npos) << r.message;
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

TEST(SegmentationAuto, BorderObjectsAreIgnoredWhenAnObjectIsInside) {
  Scene sc = floorScene(215, false, 3);
  // Larger than the disc, touching the left border only.
  cv::rectangle(sc.image, cv::Rect(0, 80, 100, 80), cv::Scalar(235, 235, 235), cv::FILLED);
  PerceptionParams p;
  const PerceptionResult r = perceive(sc.image, p);
  ASSERT_NE(r.selectedObject(), nullptr);
  EXPECT_FALSE(r.selectedObject()->external().touches_border);
  p.segmentation.border_objects = BorderObjects::Keep;
  EXPECT_TRUE(perceive(sc.image, p).selectedObject()->external().touches_border);
}

TEST(SegmentationAuto, ReportsCompetingObjects) {
  Scene sc = floorScene(215, false, 4);
  cv::circle(sc.image, cv::Point(50, 60), 36, cv::Scalar(225, 225, 225), cv::FILLED);
  const PerceptionResult r = perceive(sc.image, PerceptionParams{});
  EXPECT_EQ(r.competing_objects, 1) << r.message;
  EXPECT_NE(r.message.find("compete"), std::string::npos);
}

TEST(SegmentationAuto, IncoherentGrayThresholdFallsBackToTheFloorModel) {
  // A small bright disc on a floor whose dark speckle dominates the histogram's minority class.
  cv::Mat1b img(240, 320, uchar(180));
  cv::RNG rng(3);
  for (int i = 0; i < 3000; ++i) img(rng.uniform(0, 240), rng.uniform(0, 320)) = 60;
  cv::circle(img, cv::Point(160, 120), 25, cv::Scalar(230), cv::FILLED);
  const PerceptionResult r = perceive(img, PerceptionParams{});
  EXPECT_EQ(r.segmentation.used, SegmentationMethod::FloorModel) << r.message;
  EXPECT_NE(r.segmentation.reason.find("-> floor_model"), std::string::npos) << r.segmentation.reason;
  ASSERT_NE(r.selectedObject(), nullptr) << r.message;
  EXPECT_NEAR(r.selectedObject()->moments.centroid_px.x, 160, 2);
}

// The chroma at a window's scale (floor_model.hpp, step 2).

/// A floor whose pixels alternate, as a checkerboard, between a warm and a cool one-level tint
/// of gray 180 (BGR 179 180 181 / 181 180 179), and a 60 x 60 square of the cool one: pixel by
/// pixel the square is one of the floor's own colours; over a 3 x 3 window the floor's mean is
/// neutral and the square's is cool.
cv::Mat3b tintedFloorScene(cv::Mat1b& truth) {
  cv::Mat3b image(200, 200);
  truth = cv::Mat1b::zeros(image.size());
  for (int v = 0; v < image.rows; ++v)
    for (int u = 0; u < image.cols; ++u) {
      const bool inside = u >= 70 && u < 130 && v >= 70 && v < 130;
      const cv::Vec3b warm(179, 180, 181), cool(181, 180, 179);
      truth(v, u) = inside ? 255 : 0;
      image(v, u) = inside || (u + v) % 2 == 0 ? cool : warm;
    }
  return image;
}

FloorModel modelWithRadius(const cv::Mat& image, int radius_px) {
  FloorModelParams p;
  p.chroma_radius_px = radius_px;
  return fitFloorModel(image, p, FloorCutParams{}.object_threshold_sigma);
}

TEST(FloorChroma, AWindowSeesATintThatEachPixelHides) {
  cv::Mat1b truth;
  const cv::Mat3b image = tintedFloorScene(truth);
  const double t = FloorCutParams{}.object_threshold_sigma;
  const FloorModel per_pixel = modelWithRadius(image, 0);
  EXPECT_NEAR(cv::mean(per_pixel.distance, truth)[0], cv::mean(per_pixel.distance, ~truth)[0], 0.1);
  EXPECT_LT(cv::mean(per_pixel.distance, truth)[0], t);
  for (int r : {1, 2, 3}) {
    const FloorModel windowed = modelWithRadius(image, r);
    EXPECT_GT(cv::mean(windowed.distance, truth)[0], t) << "r = " << r;
    EXPECT_LT(cv::mean(windowed.distance, ~truth)[0], 0.5 * t) << "r = " << r;
    EXPECT_NEAR(windowed.chroma_sigma[1], 0.5 / (2 * r + 1), 1e-6) << "the quantisation floor, r = " << r;
  }
}

TEST(FloorChroma, GrayImagesAreUnaffected) {
  cv::Mat1b truth;
  cv::Mat1b gray;
  cv::cvtColor(tintedFloorScene(truth), gray, cv::COLOR_BGR2GRAY);
  gray.setTo(150, truth);
  const FloorModel off = modelWithRadius(gray, 0), on = modelWithRadius(gray, 3);
  EXPECT_EQ(cv::norm(off.distance, on.distance, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(off.shadow, on.shadow, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace gw
