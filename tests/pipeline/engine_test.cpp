#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "perception/perception.hpp"
#include "pipeline/engine.hpp"
#include "sources/image_sources.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

/// A finite in-memory stereo source.
class VectorSource : public FrameSource {
 public:
  explicit VectorSource(std::vector<std::pair<cv::Mat, cv::Mat>> frames) : frames_(std::move(frames)) {}
  std::string description() const override { return "vector"; }
  bool isStereo() const override { return !frames_.empty() && !frames_[0].second.empty(); }
  int frameCount() const override { return static_cast<int>(frames_.size()); }
  std::optional<StereoFrame> next() override {
    if (i_ >= frames_.size()) return std::nullopt;
    StereoFrame f;
    f.index = static_cast<int>(i_);
    f.time_s = 0.04 * static_cast<double>(i_);
    f.left = frames_[i_].first;
    f.right = frames_[i_].second;
    ++i_;
    return f;
  }
  void rewind() override { i_ = 0; }

 private:
  std::vector<std::pair<cv::Mat, cv::Mat>> frames_;
  std::size_t i_ = 0;
};

cv::Mat rectImage(double cx) {
  return test::drawPolygon({320, 240}, test::rotatedRect({cx, 120}, 120, 40, 10));
}

TEST(Engine, RegistersAllStageParameters) {
  Engine e;
  for (const char* g : {"perception", "grasp", "tracking", "target", "control", "simulation"}) {
    bool found = false;
    for (const auto& s : e.parameters().specs()) found |= s.group == g;
    EXPECT_TRUE(found) << g;
  }
  EXPECT_TRUE(e.parameters().has("lambda_per_s"));
}

TEST(Engine, RunsPerceptionOnBothImagesAndSearchOnTheLeft) {
  Engine e;
  EXPECT_EQ(e.step(), nullptr);  // no source
  e.setSource(std::make_unique<VectorSource>(std::vector<std::pair<cv::Mat, cv::Mat>>{
      {rectImage(150), rectImage(130)}, {rectImage(152), rectImage(132)}}));
  auto r = e.step();
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->frame_index, 0);
  EXPECT_EQ(r->left_perception.status, PerceptionStatus::Ok);
  EXPECT_EQ(r->right_perception.status, PerceptionStatus::Ok);
  EXPECT_TRUE(r->search_ran);
  EXPECT_FALSE(r->right_gray.empty());
  EXPECT_GE(r->timings.total_ms, r->timings.perception_left_ms);
  auto r2 = e.reprocess();
  ASSERT_NE(r2, nullptr);
  EXPECT_TRUE(r2->reprocessed);
  EXPECT_EQ(r2->frame_index, 0);
  EXPECT_EQ(r2->left_perception.objects.size(), r->left_perception.objects.size());
  ASSERT_NE(e.step(), nullptr);
  EXPECT_FALSE(e.finished());
  EXPECT_EQ(e.step(), nullptr);
  EXPECT_TRUE(e.finished());
  e.reset();
  EXPECT_FALSE(e.finished());
  auto r3 = e.step();
  ASSERT_NE(r3, nullptr);
  EXPECT_EQ(r3->frame_index, 0);
}

TEST(Engine, ReprocessUsesChangedParameters) {
  Engine e;
  e.setSource(
      std::make_unique<VectorSource>(std::vector<std::pair<cv::Mat, cv::Mat>>{{rectImage(150), cv::Mat()}}));
  auto r = e.step();
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->left_perception.status, PerceptionStatus::Ok);
  e.parameters().set("min_object_area_px2", 100000.0);
  auto r2 = e.reprocess();
  EXPECT_EQ(r2->left_perception.status, PerceptionStatus::NoObject);
  EXPECT_FALSE(r2->messages.empty());
}

TEST(Engine, PerceivesAColourImageFileInColourAsTheCliDoes) {
  // A red-orange square whose gray equals the floor's: invisible in gray, plain in colour.
  cv::Mat3b img(240, 320, cv::Vec3b(128, 128, 128));
  cv::RNG rng(3);
  cv::Mat3b noise(img.size());
  rng.fill(noise, cv::RNG::UNIFORM, 0, 3);
  img += noise;
  img(cv::Rect(110, 70, 100, 100)).setTo(cv::Vec3b(83, 100, 200));  // BGR, luma ~128
  const std::string path = test::tempDir() + "/colour_square.png";
  ASSERT_TRUE(cv::imwrite(path, img));
  SingleImageSource probe(path);
  const std::optional<StereoFrame> f = probe.next();
  ASSERT_TRUE(f && f->usable());
  ASSERT_EQ(f->left_colour.type(), CV_8UC3);
  ASSERT_EQ(perceive(f->left, PerceptionParams{}).status, PerceptionStatus::NoObject)
      << "premise: the gray image shows no object";
  Engine e;
  e.setSource(std::make_unique<SingleImageSource>(path));
  const auto r = e.step();
  ASSERT_NE(r, nullptr);
  ASSERT_EQ(r->left_perception.status, PerceptionStatus::Ok) << r->left_perception.message;
  const ObjectDescription* o = r->left_perception.selectedObject();
  ASSERT_NE(o, nullptr);
  EXPECT_NEAR(o->moments.area_px2, 100 * 100, 500);
  EXPECT_NEAR(o->moments.centroid_px.x, 159.5, 2);
  EXPECT_EQ(r->left_perception.selectedObject()->moments.area_px2,
            perceive(f->left_colour, PerceptionParams{}).selectedObject()->moments.area_px2)
      << "the engine's perception is the colour image's";
  ASSERT_EQ(r->left_colour.type(), CV_8UC3) << "the result keeps the colour image for the viewer";
  EXPECT_EQ(cv::norm(r->left_colour, f->left_colour, cv::NORM_INF), 0);
}

}  // namespace
}  // namespace gw
