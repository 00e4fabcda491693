// Points files ("x y" per line, as ../shared/data/tehchin_curves).
#include <gtest/gtest.h>

#include <fstream>

#include "common/error.hpp"
#include "polygon/points_file.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = test::tempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(PointsFile, ReadsPairsSkippingBlankAndCommentLines) {
  const auto pts = loadPointsFile(writeFile("ok.txt", "# curve\n1 2\n\n3.5 4\r\n  5 -6\n"));
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_EQ(pts[1], cv::Point2d(3.5, 4));
  EXPECT_EQ(pts[2], cv::Point2d(5, -6));
}

TEST(PointsFile, MalformedLineNamesFileAndLine) {
  const std::string path = writeFile("bad.txt", "1 2\n3 4\n5 abc\n6 7\n");
  try {
    loadPointsFile(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("5 abc"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadPointsFile(writeFile("three.txt", "1 2 3\n")), InputError);
}

TEST(PointsFile, MissingFileAndTooFewPointsAreErrors) {
  EXPECT_THROW(loadPointsFile(test::tempDir() + "/none.txt"), InputError);
  EXPECT_THROW(loadPointsFile(writeFile("two.txt", "1 2\n3 4\n")), InputError);
}

TEST(PointsFile, ReadsTheTehChinCurves) {
  GW_REQUIRE_SHARED_DATA();
  const std::string path = test::sharedDataDir() + "/tehchin_curves/chromosome.dat";
  if (!std::ifstream(path)) GTEST_SKIP() << "no tehchin_curves";
  EXPECT_GT(loadPointsFile(path).size(), 30u);
}

}  // namespace
}  // namespace gw
