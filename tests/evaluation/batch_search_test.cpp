// Batch grasp search (evaluation/batch_search.hpp): results in the order of the
// files whatever the threads, on_result called once per file on the workers, a bad
// file reported by name without stopping the batch, and the same grasps as one search.
#include "evaluation/batch_search.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "grasp/grasp_search.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

TEST(BatchSearch, OrderedResultsOneCallbackPerFileAndBadFilesNamed) {
  const std::string dir = test::tempDir();
  std::vector<std::string> files;
  for (int i = 0; i < 6; ++i) {
    files.push_back(dir + "/bar" + std::to_string(i) + ".png");
    cv::imwrite(files.back(),
                test::drawPolygon({320, 240}, test::rotatedRect({160, 120}, 150, 50, 15.0 * i), 220, 30));
  }
  files.insert(files.begin() + 3, dir + "/broken.png");
  std::ofstream(files[3]) << "not a png";
  BatchSearchOptions o;
  o.jobs = 2;
  std::mutex m;
  std::multiset<std::size_t> seen;
  o.on_result = [&](std::size_t i, const BatchSearchResult& r) {
    EXPECT_EQ(r.file, files[i]);
    const std::lock_guard<std::mutex> lock(m);
    seen.insert(i);
  };
  const std::vector<BatchSearchResult> out = searchImages(files, o);
  ASSERT_EQ(out.size(), files.size());
  EXPECT_EQ(seen.size(), files.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    SCOPED_TRACE(files[i]);
    EXPECT_EQ(seen.count(i), 1u);
    EXPECT_EQ(out[i].file, files[i]);
    if (i == 3) {
      EXPECT_NE(out[i].error.find("broken.png"), std::string::npos) << out[i].error;
      continue;
    }
    ASSERT_TRUE(out[i].error.empty()) << out[i].error;
    ASSERT_EQ(out[i].search.status, GraspSearchStatus::Ok);
    // The same selection as a single search on the same image.
    const PerceptionResult per = perceive(cv::imread(files[i], cv::IMREAD_GRAYSCALE), o.settings.perception);
    const GraspSearchResult one = GraspSearch(o.settings.grasp).search(*per.selectedObject());
    ASSERT_NE(one.selectedGrasp(), nullptr);
    EXPECT_EQ(out[i].search.selectedGrasp()->p1_px, one.selectedGrasp()->p1_px);
    EXPECT_EQ(out[i].search.selectedGrasp()->p2_px, one.selectedGrasp()->p2_px);
  }
}

}  // namespace
}  // namespace gw
