// Segmentation on shapes and colours nobody tuned on: MPEG-7 silhouettes painted onto the
// floors of Jacquard views (the object removed), as boxes in perspective with a faint shadow
// (evaluation/composite_scene.hpp). Measures auto segmentation's mask IoU against the known mask.
// Reads ../shared/data (skips without it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "common/image_file.hpp"
#include "evaluation/composite_scene.hpp"
#include "evaluation/grasp_evaluation.hpp"
#include "perception/object_mask.hpp"
#include "perception/perception.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

namespace fs = std::filesystem;

/// Floors of the round cap's five views (the ladder's wide shadow leaves traces).
std::vector<cv::Mat3b> capFloors(const std::string& data) {
  std::vector<cv::Mat3b> floors;
  const fs::path dir = fs::path(data) / "jacquard_dev" / "ffe702c059d0fe5e6617a7fd9720002b";
  if (!fs::is_directory(dir)) return floors;
  std::vector<std::string> rgb;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().string().ends_with("_RGB.png")) rgb.push_back(e.path().string());
  std::sort(rgb.begin(), rgb.end());
  for (const std::string& p : rgb) {
    const cv::Mat image = readImageFile(p);
    const cv::Mat mask = readImageFile(p.substr(0, p.size() - 8) + "_mask.png", ImageReadMode::Gray8);
    if (image.type() == CV_8UC3 && !mask.empty()) floors.push_back(floorWithoutObject(image, mask));
  }
  return floors;
}

std::vector<std::string> silhouettes(const std::string& data) {
  std::vector<std::string> gifs;
  const fs::path dir = fs::path(data) / "mpeg7";
  if (!fs::is_directory(dir)) return gifs;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".gif") gifs.push_back(e.path().string());
  std::sort(gifs.begin(), gifs.end());
  return gifs;
}

TEST(CompositeSegmentation, SilhouettesOnJacquardFloorsAreSegmentedWhole) {
  GW_REQUIRE_SHARED_DATA();
  const std::vector<cv::Mat3b> floors = capFloors(test::sharedDataDir());
  const std::vector<std::string> gifs = silhouettes(test::sharedDataDir());
  if (floors.empty() || gifs.size() < 100) GTEST_SKIP() << "jacquard_dev's cap views or mpeg7 are absent";
  constexpr int kViews = 64;  // 4 paints x 16 shapes, spread over the 35 classes
  std::vector<double> ious;
  std::ostringstream table;
  for (int i = 0; i < kViews; ++i) {
    const std::string& gif = gifs[(static_cast<std::size_t>(i) * 97 + 13) % gifs.size()];
    const cv::Mat1b shape = readImageFile(gif, ImageReadMode::Gray8) > 127;
    ASSERT_FALSE(shape.empty()) << gif;
    const auto paint = static_cast<CompositePaint>(i % 4);
    const Composite c =
        makeComposite(shape, floors[static_cast<std::size_t>(i) % floors.size()], paint, 1000 + i);
    const PerceptionResult r = perceive(c.image, PerceptionParams{});
    const ObjectDescription* o = r.selectedObject();
    const double iou = o ? maskIoU(objectMask(*o, c.image.size()), c.truth) : 0.0;
    ious.push_back(iou);
    table << fs::path(gif).stem().string() << " paint " << i % 4 << ": IoU " << iou << " ("
          << r.segmentation.reason.substr(0, 60) << ")\n";
  }
  double mean = 0;
  for (const double v : ious) mean += v / kViews;
  const auto poor = std::count_if(ious.begin(), ious.end(), [](double v) { return v < 0.8; });
  // Measured when written: mean 0.977, none below 0.8; before the flat-colour and beside rules of
  // auto's many-coloured check the same 64 views gave 0.947 and 3 below 0.8.
  std::printf("composite segmentation: %d views, mean IoU %.3f, %ld below 0.8\n", kViews, mean,
              static_cast<long>(poor));
  EXPECT_GE(mean, 0.95) << table.str();
  EXPECT_LE(poor, 2) << table.str();
}

}  // namespace
}  // namespace gw
