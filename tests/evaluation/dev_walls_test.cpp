// The walls step on the real views it was made for (../shared/data/jacquard_dev; skipped when
// absent): the ladder's walls have the floor's grey, so without the step the floor model's mask
// holds the top face only (IoU below 0.65); with it, every view's IoU is at least 0.88.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/image_file.hpp"
#include "evaluation/jacquard_dataset.hpp"
#include "perception/perception.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

double devWallsIou(const cv::Mat1b& a, const cv::Mat1b& b) {
  return static_cast<double>(cv::countNonZero(a & b)) / std::max(1, cv::countNonZero(a | b));
}

TEST(DevWalls, TheLaddersMaskHoldsItsWallsOnEveryView) {
  GW_REQUIRE_SHARED_DATA();
  const std::string dir = test::sharedDataDir() + "/jacquard_dev";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no jacquard_dev folder";
  int views = 0;
  for (const DatasetView& v : listJacquardViews(dir)) {
    if (v.mask_path.empty() || v.name.find("1a9fa4c2") == std::string::npos) continue;
    SCOPED_TRACE(v.name);
    ++views;
    const cv::Mat image = readImageFile(v.rgb_path);
    const cv::Mat1b truth = readImageFile(v.mask_path, ImageReadMode::Gray8) > 127;
    const PerceptionResult with = perceive(image, PerceptionParams{});
    ASSERT_TRUE(with.walls.applied) << with.walls.message;
    EXPECT_GE(devWallsIou(with.binarization.mask, truth), 0.88) << with.walls.message;
    PerceptionParams off;
    off.walls.mode = ObjectWallsMode::Off;
    EXPECT_LT(devWallsIou(perceive(image, off).binarization.mask, truth), 0.65);  // the top face only
  }
  EXPECT_EQ(views, 5);
}

}  // namespace
}  // namespace gw
