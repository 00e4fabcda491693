// Grasp search over the MPEG-7 CE-Shape-1 silhouettes of ../shared/data/mpeg7
// (evaluation only): no failure on any shape, and the share of silhouettes with
// a stable grasp (at least 87 %; 88.9 % measured). Large images are downscaled
// (longer side <= 256 px) to keep the suite fast; the search itself runs on the
// full perception output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <opencv2/imgproc.hpp>

#include "grasp/grasp_search.hpp"
#include "perception/perception.hpp"
#include "support/gif_reader.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

TEST(Mpeg7, EverySilhouetteIsProcessedAndMostHaveAStableGrasp) {
  GW_REQUIRE_SHARED_DATA();
  const std::filesystem::path dir = std::filesystem::path(test::sharedDataDir()) / "mpeg7";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no mpeg7 folder";
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".gif") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GT(files.size(), 0u);
  int read = 0, with_object = 0, stable = 0;
  std::map<std::string, int> statuses;
  for (const auto& f : files) {
    SCOPED_TRACE(f.filename().string());
    cv::Mat1b img = test::readGifGray(f.string());
    ASSERT_FALSE(img.empty()) << "GIF not decoded";
    ++read;
    const int side = std::max(img.cols, img.rows);
    if (side > 256) {
      cv::Mat1b small;
      const double s = 256.0 / side;
      cv::resize(img, small, cv::Size(), s, s, cv::INTER_AREA);
      img = small;
    }
    const PerceptionResult per = perceive(img);
    const ObjectDescription* obj = per.selectedObject();
    if (!obj) {
      ++statuses["no_object"];
      continue;
    }
    ++with_object;
    GraspSearchResult r;
    ASSERT_NO_THROW(r = searchGrasps(*obj));
    ++statuses[name(r.status)];
    for (const auto& g : r.grasps) {
      ASSERT_TRUE(std::isfinite(g.eval.quality));
      ASSERT_TRUE(std::isfinite(g.p1_px.x) && std::isfinite(g.p2_px.y));
    }
    if (r.selected >= 0) {
      ASSERT_EQ(r.status, GraspSearchStatus::Ok);
      ASSERT_TRUE(r.selectedGrasp()->eval.stable());
      ++stable;
    }
  }
  std::cout << "[ mpeg7    ] " << read << " silhouettes, " << with_object << " with an object, " << stable
            << " with a stable grasp (";
  for (const auto& [k, v] : statuses) std::cout << k << " " << v << "; ";
  std::cout << ")\n";
  RecordProperty("silhouettes", read);
  RecordProperty("stable_grasps", stable);
  EXPECT_EQ(with_object, read);
  // Measured on the 700 silhouettes of ../shared/data/mpeg7: 622 (88.9 %) have a stable
  // grasp (no_stable_grasp 63, no_compatible_pair 15); asserted with a 2-point margin.
  EXPECT_GE(100.0 * stable / read, 87.0) << stable << " of " << read;
}

}  // namespace
}  // namespace gw
