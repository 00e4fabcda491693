// The primary visual perception filter (thesis 4.2): perceive(), statuses,
// parameters, the Filter component, and a run over the shared data.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "perception/perception.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

cv::Mat1b scene() {
  cv::Mat1b img(480, 640, uchar(200));  // bright background, dark objects
  cv::circle(img, {150, 120}, 25, cv::Scalar(40), cv::FILLED);
  cv::circle(img, {330, 250}, 60, cv::Scalar(40), cv::FILLED);
  cv::circle(img, {330, 250}, 20, cv::Scalar(200), cv::FILLED);  // a hole
  cv::rectangle(img, cv::Rect(500, 380, 70, 50), cv::Scalar(40), cv::FILLED);
  return img;
}

TEST(Perceive, SceneWithThreeObjectsSelectsTheLargest) {
  const PerceptionResult r = perceive(scene());
  EXPECT_EQ(r.status, PerceptionStatus::Ok) << r.message;
  EXPECT_FALSE(r.not_bimodal);
  EXPECT_TRUE(r.binarization.bimodal);
  EXPECT_EQ(r.binarization.polarity, ObjectPolarity::DarkObject);
  EXPECT_GT(r.binarization.threshold, 40);
  EXPECT_LT(r.binarization.threshold, 200);
  ASSERT_EQ(r.objects.size(), 3u);
  const ObjectDescription* o = r.selectedObject();
  ASSERT_NE(o, nullptr);
  EXPECT_EQ(o->contours.size(), 2u);
  EXPECT_NEAR(o->moments.centroid_px.x, 330, 0.5);
  const double area = CV_PI * (60.0 * 60 - 20.0 * 20);
  EXPECT_NEAR(o->moments.area_px2, area, 0.01 * area);
  EXPECT_EQ(r.image_size, cv::Size(640, 480));
  EXPECT_NEAR(r.reference_px.x, 319.5, 1e-9);
  EXPECT_NEAR(r.reference_px.y, 239.5, 1e-9);
  for (const auto& obj : r.objects) EXPECT_GT(obj.bounding_box.area(), 0);
}

TEST(Perceive, SelectionCriteriaAndReferencePoint) {
  PerceptionParams p;
  p.selection = ObjectSelection::Smallest;
  EXPECT_NEAR(perceive(scene(), p).selectedObject()->moments.centroid_px.x, 150, 0.5);
  p.selection = ObjectSelection::Closest;
  p.reference_px = {540, 400};
  const PerceptionResult r = perceive(scene(), p);
  EXPECT_NEAR(r.selectedObject()->moments.centroid_px.x, 534.5, 0.5);
  EXPECT_EQ(r.reference_px, cv::Point2d(540, 400));
  p.selection = ObjectSelection::Farthest;
  EXPECT_NEAR(perceive(scene(), p).selectedObject()->moments.centroid_px.x, 150, 0.5);
}

TEST(Perceive, EmptyImageStatus) {
  const PerceptionResult r = perceive(cv::Mat());
  EXPECT_EQ(r.status, PerceptionStatus::EmptyImage);
  EXPECT_EQ(r.selected, -1);
  EXPECT_EQ(r.selectedObject(), nullptr);
  EXPECT_EQ(toString(r.status), "empty_image");
}

TEST(Perceive, ImageWithoutObjectGivesNoObject) {
  const PerceptionResult black = perceive(cv::Mat1b(240, 320, uchar(0)));
  EXPECT_EQ(black.status, PerceptionStatus::NoObject);
  EXPECT_TRUE(black.not_bimodal);
  EXPECT_EQ(black.selectedObject(), nullptr);
  EXPECT_FALSE(black.message.empty());
  EXPECT_EQ(toString(black.status), "no_object");
  // Only specks below the minimum area.
  cv::Mat1b specks(240, 320, uchar(0));
  specks(cv::Rect(10, 10, 3, 3)).setTo(255);
  specks(cv::Rect(100, 100, 5, 5)).setTo(255);
  EXPECT_EQ(perceive(specks).status, PerceptionStatus::NoObject);
}

TEST(Perceive, NonBimodalImagesDoNotCrash) {
  cv::Mat1b noise(240, 320);
  cv::RNG rng(11);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  const PerceptionResult r = perceive(noise);
  EXPECT_TRUE(r.not_bimodal);
  EXPECT_NE(r.message.find("not bimodal"), std::string::npos) << r.message;
  cv::Mat1b ramp(100, 256);
  for (int v = 0; v < ramp.rows; ++v)
    for (int u = 0; u < ramp.cols; ++u) ramp(v, u) = static_cast<uchar>(u);
  EXPECT_TRUE(perceive(ramp).not_bimodal);
  // 1x1 and 1-row images.
  EXPECT_NO_THROW(perceive(cv::Mat1b(1, 1, uchar(7))));
  EXPECT_NO_THROW(perceive(cv::Mat1b(1, 50, uchar(7))));
}

TEST(Perceive, ColourInput) {
  cv::Mat3b col(300, 400, cv::Vec3b(30, 120, 30));  // green background
  cv::circle(col, {200, 150}, 70, cv::Scalar(250, 250, 250), cv::FILLED);
  const PerceptionResult r = perceive(col);
  ASSERT_EQ(r.status, PerceptionStatus::Ok) << r.message;
  EXPECT_NEAR(r.selectedObject()->moments.area_px2, CV_PI * 70 * 70, 0.01 * CV_PI * 70 * 70);
  EXPECT_EQ(r.binarization.polarity, ObjectPolarity::BrightObject);
}

TEST(PerceptionParams, SpecsAreUniqueGroupedAndRoundTrip) {
  const auto specs = PerceptionParams::specs();
  std::set<std::string> names;
  for (const auto& s : specs) {
    EXPECT_TRUE(names.insert(s.name).second) << s.name;
    EXPECT_EQ(s.group, "perception");
    EXPECT_FALSE(s.description.empty());
  }
  for (const char* n :
       {"threshold_method", "manual_threshold", "object_polarity", "smoothing_sigma_px", "sampling_m",
        "min_object_area_px2", "object_selection", "reference_u_px", "reference_v_px"})
    EXPECT_TRUE(names.count(n)) << n;
  ParameterSet ps(specs);
  const PerceptionParams d = PerceptionParams::fromParameters(ps);
  EXPECT_EQ(d.binarization.threshold_method, ThresholdMethod::Valley);
  EXPECT_EQ(d.binarization.polarity, ObjectPolarity::Auto);
  EXPECT_EQ(d.extraction.sampling_m, 3);
  EXPECT_EQ(d.selection, ObjectSelection::Largest);
  EXPECT_LT(d.reference_px.x, 0);
  ps.set("threshold_method", std::string("manual"));
  ps.set("manual_threshold", std::int64_t{99});
  ps.set("object_polarity", std::string("dark_object"));
  ps.set("smoothing_sigma_px", 2.5);
  ps.set("sampling_m", std::int64_t{4});
  ps.set("min_object_area_px2", 12.0);
  ps.set("object_selection", std::string("closest"));
  ps.set("reference_u_px", 10.0);
  ps.set("reference_v_px", 20.0);
  const PerceptionParams p = PerceptionParams::fromParameters(ps);
  EXPECT_EQ(p.binarization.threshold_method, ThresholdMethod::Manual);
  EXPECT_EQ(p.binarization.manual_threshold, 99);
  EXPECT_EQ(p.binarization.polarity, ObjectPolarity::DarkObject);
  EXPECT_DOUBLE_EQ(p.extraction.smoothing_sigma_px, 2.5);
  EXPECT_EQ(p.extraction.sampling_m, 4);
  EXPECT_DOUBLE_EQ(p.extraction.min_object_area_px2, 12.0);
  EXPECT_EQ(p.selection, ObjectSelection::Closest);
  EXPECT_EQ(p.reference_px, cv::Point2d(10, 20));
  ParameterSet back(specs);
  p.toParameters(back);
  const PerceptionParams p2 = PerceptionParams::fromParameters(back);
  EXPECT_EQ(p2.binarization.manual_threshold, 99);
  EXPECT_EQ(p2.selection, ObjectSelection::Closest);
  EXPECT_THROW(ps.set("sampling_m", std::int64_t{0}), ParameterError);
  EXPECT_THROW(ps.set("object_selection", std::string("biggest")), ParameterError);
}

TEST(PrimaryPerceptionFilter, ReadsTheImageAndWritesTheResult) {
  PrimaryPerceptionFilter f;
  EXPECT_EQ(f.kind(), ComponentKind::Filter);
  ASSERT_EQ(f.outputs().size(), 1u);
  EXPECT_EQ(f.outputs()[0].name, "perception");
  EXPECT_EQ(f.inputs()[0].name, "image");
  DataStore store;
  store.put<cv::Mat>("cam/image", cv::Mat(scene()));
  Ports ports(store, {{"image", "cam/image"}}, {{"perception", "out/perception"}});
  f.process(ports);
  auto r = store.require<PerceptionResult>("out/perception");
  EXPECT_EQ(r->status, PerceptionStatus::Ok);
  EXPECT_EQ(r->objects.size(), 3u);
  // Parameters through the parameter interface, and the optional reference input.
  f.parameters().set("object_selection", std::string("closest"));
  store.put<cv::Point2d>("track/centroid", cv::Point2d(150, 120));
  Ports ports2(store, {{"image", "cam/image"}, {"reference_px", "track/centroid"}},
               {{"perception", "out/perception"}});
  f.process(ports2);
  r = store.require<PerceptionResult>("out/perception");
  EXPECT_NEAR(r->selectedObject()->moments.centroid_px.x, 150, 0.5);
  EXPECT_EQ(r->reference_px, cv::Point2d(150, 120));
  // The image is not copied: the mask is a fresh buffer, the input untouched.
  const auto img = store.require<cv::Mat>("cam/image");
  EXPECT_EQ(img->at<uchar>(0, 0), 200);
}

TEST(PrimaryPerceptionFilter, MissingImageIsAWiringError) {
  PrimaryPerceptionFilter f;
  DataStore store;
  Ports ports(store, {{"image", "cam/image"}}, {{"perception", "out"}});
  EXPECT_THROW(f.process(ports), WiringError);
}

void checkRealImage(const std::string& path) {
  SCOPED_TRACE(path);
  const cv::Mat img = cv::imread(path, cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(img.empty());
  PerceptionResult r;
  ASSERT_NO_THROW(r = perceive(img));
  EXPECT_EQ(r.status, PerceptionStatus::Ok) << r.message;
  ASSERT_NE(r.selectedObject(), nullptr);
  const ObjectDescription& o = *r.selectedObject();
  EXPECT_GT(o.moments.area_px2, 0);
  EXPECT_GE(o.external().size(), 8u);
  EXPECT_GT(signedAreaScreen(o.external().points), 0);
  for (std::size_t k = 1; k < o.contours.size(); ++k) EXPECT_FALSE(o.contours[k].external);
}

TEST(SharedData, ShapeSampleSilhouettes) {
  GW_REQUIRE_SHARED_DATA();
  const std::string dir = test::sharedDataDir() + "/shape_sample";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << dir << " is absent";
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".png") continue;
    checkRealImage(e.path().string());
    ++n;
  }
  EXPECT_GE(n, 10);
}

TEST(SharedData, RealImages) {
  GW_REQUIRE_SHARED_DATA();
  const std::string dir = test::sharedDataDir() + "/images";
  int n = 0;
  for (const char* name : {"horse.png", "pca_test1.jpg", "coins.png", "smarties.png", "blox.jpg",
                           "detect_blob.png", "pic1.png"}) {
    const std::string path = dir + "/" + name;
    if (!std::filesystem::exists(path)) continue;
    checkRealImage(path);
    ++n;
  }
  if (n == 0) GTEST_SKIP() << "no image found in " << dir;
}

}  // namespace
}  // namespace gw

namespace gw {
namespace {

TEST(Perceive, IntoMatchesPerceiveAndKeepsHeldResultsIntact) {
  PerceptionResult r;
  perceiveInto(scene(), {}, r);
  const PerceptionResult held = r;  // copy shares the mask
  cv::Mat1b other(480, 640, uchar(0));
  cv::circle(other, {100, 100}, 30, cv::Scalar(255), cv::FILLED);
  perceiveInto(other, {}, r);
  EXPECT_EQ(r.objects.size(), 1u);
  EXPECT_EQ(held.objects.size(), 3u);
  EXPECT_EQ(held.binarization.mask(250, 330 + 40), 255);  // first scene's mask untouched
  const PerceptionResult fresh = perceive(other);
  EXPECT_EQ(fresh.objects.size(), r.objects.size());
  EXPECT_DOUBLE_EQ(fresh.selectedObject()->moments.area_px2, r.selectedObject()->moments.area_px2);
  perceiveInto(cv::Mat(), {}, r);
  EXPECT_EQ(r.status, PerceptionStatus::EmptyImage);
  EXPECT_TRUE(r.objects.empty());
}

TEST(PrimaryPerceptionFilter, ReusesItsResultOnlyWhenNobodyHoldsIt) {
  PrimaryPerceptionFilter f;
  DataStore store;
  store.put<cv::Mat>("img", cv::Mat(scene()));
  Ports ports(store, {{"image", "img"}}, {{"perception", "out"}});
  f.process(ports);
  auto first = store.require<PerceptionResult>("out");  // a consumer holds frame 1
  cv::Mat1b other(480, 640, uchar(0));
  cv::circle(other, {100, 100}, 30, cv::Scalar(255), cv::FILLED);
  store.put<cv::Mat>("img", cv::Mat(other));
  f.process(ports);
  auto second = store.require<PerceptionResult>("out");
  EXPECT_NE(first.get(), second.get());
  EXPECT_EQ(first->objects.size(), 3u);
  EXPECT_EQ(second->objects.size(), 1u);
  const PerceptionResult* second_ptr = second.get();
  first.reset();
  second.reset();
  f.process(ports);  // nobody holds frame 2 any more: reused in place
  EXPECT_EQ(store.require<PerceptionResult>("out").get(), second_ptr);
  EXPECT_EQ(store.require<PerceptionResult>("out")->objects.size(), 1u);
}

}  // namespace
}  // namespace gw

namespace gw {
namespace {

TEST(Perceive, PooledBuffersNeverAliasLiveResults) {
  cv::Mat1b other(480, 640, uchar(0));
  cv::circle(other, {100, 100}, 30, cv::Scalar(255), cv::FILLED);
  std::vector<PerceptionResult> live;
  for (int i = 0; i < 10; ++i) live.push_back(perceive(i % 2 ? other : scene()));  // more than the pool holds
  for (int i = 0; i < 10; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(live[static_cast<std::size_t>(i)].objects.size(), i % 2 ? 1u : 3u);
    EXPECT_EQ(live[static_cast<std::size_t>(i)].binarization.mask(100, 100), i % 2 ? 255 : 0);
    for (int j = 0; j < i; ++j)
      EXPECT_NE(live[static_cast<std::size_t>(i)].binarization.mask.data,
                live[static_cast<std::size_t>(j)].binarization.mask.data);
  }
  // Colour input: the gray buffers are distinct too.
  cv::Mat3b col;
  cv::cvtColor(scene(), col, cv::COLOR_GRAY2BGR);
  const PerceptionResult c1 = perceive(col), c2 = perceive(col);
  EXPECT_NE(c1.binarization.gray.data, c2.binarization.gray.data);
  EXPECT_EQ(c1.objects.size(), 3u);
}

}  // namespace
}  // namespace gw
