// grasp-cli execute-study: runs the real binary (GW_CLI_PATH) on a few shapes drawn by the
// test; checks the CSV (one row per simulated candidate), the Markdown table and exit 2 on
// bad input.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "support/program_run.hpp"
#include "support/test_support.hpp"

namespace {

TEST(ExecuteStudyCli, TabulatesEveryCandidateOfAFewShapes) {
  const std::string dir = gw::test::tempDir();
  cv::imwrite(dir + "/a_rect.png",
              gw::test::drawPolygon({320, 240}, gw::test::rotatedRect({160, 120}, 150, 60, 25), 220, 30));
  cv::imwrite(dir + "/b_square.png",
              gw::test::drawPolygon({320, 240}, gw::test::rotatedRect({160, 120}, 90, 90, 10), 220, 30));
  const auto r = gw::test::runProgram(
      GW_CLI_PATH, std::vector<std::string>{"execute-study", dir, "--jobs", "1", "--csv", dir + "/s.csv"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("2 shapes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| passes all |"), std::string::npos) << r.out;
  const std::string csv = gw::test::slurp(dir + "/s.csv");
  EXPECT_EQ(csv.rfind("file,candidate,fails_alpha,fails_beta,fails_gamma,fails_opening,outcome,quality\n", 0),
            0u);
  EXPECT_NE(csv.find("a_rect.png"), std::string::npos);
  EXPECT_NE(csv.find("b_square.png"), std::string::npos);
  EXPECT_NE(csv.find(",holds,"), std::string::npos);
}

TEST(ExecuteStudyCli, AMissingFolderIsExit2WithItsName) {
  const auto r = gw::test::runProgram(GW_CLI_PATH, std::vector<std::string>{"execute-study", "/no/such/dir"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/no/such/dir"), std::string::npos) << r.err;
}

}  // namespace
