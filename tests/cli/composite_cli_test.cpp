// grasp-cli composite: a Jacquard-format dataset of silhouettes painted onto a floor, which
// grasp-cli eval reads back; seeded; bad input is one line naming the folder. The silhouettes
// and the floor view are drawn by the test (no shared data).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "support/floor_scene.hpp"
#include "support/program_run.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;

gw::test::ProgramRun compositeCli(const std::string& args) { return gw::test::runProgram(GW_CLI_PATH, args); }

/// Three silhouettes (a bar, a disc, an L) and one 640 x 480 floor view with a disc object.
std::string inputs() {
  const std::string dir = gw::test::tempDir();
  fs::create_directories(dir + "/shapes");
  fs::create_directories(dir + "/floors");
  cv::imwrite(dir + "/shapes/bar.png",
              gw::test::drawPolygon({300, 120}, gw::test::rotatedRect({150, 60}, 260, 60, 0)));
  cv::Mat1b disc = cv::Mat1b::zeros(200, 200);
  cv::circle(disc, {100, 100}, 80, cv::Scalar(255), cv::FILLED);
  cv::imwrite(dir + "/shapes/disc.png", disc);
  cv::imwrite(
      dir + "/shapes/ell.png",
      gw::test::drawPolygon({200, 200}, {{20, 20}, {80, 20}, {80, 120}, {180, 120}, {180, 180}, {20, 180}}));
  cv::Mat1b g;
  gw::test::floorImage({640, 480}, 3).convertTo(g, CV_8U);
  cv::Mat3b rgb;
  cv::cvtColor(g, rgb, cv::COLOR_GRAY2BGR);
  cv::Mat1b mask = cv::Mat1b::zeros(480, 640);
  cv::circle(mask, {320, 240}, 40, cv::Scalar(255), cv::FILLED);
  rgb.setTo(cv::Scalar(60, 60, 60), mask);
  cv::imwrite(dir + "/floors/0_f_RGB.png", rgb);
  cv::imwrite(dir + "/floors/0_f_mask.png", mask);
  std::ofstream(dir + "/floors/0_f_grasps.txt") << "320;240;0;80;20\n";
  return dir;
}

TEST(CompositeCli, WritesViewsThatEvalReadsAndTheMaskScoresItself) {
  const std::string dir = inputs(), out = dir + "/set";
  const auto r = compositeCli("composite --silhouettes " + dir + "/shapes --floors " + dir +
                              "/floors --out " + out + " --views 4 --seed 7");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote 4 composite views (1 floors)"), std::string::npos) << r.out;
  int rgb = 0;
  for (const auto& e : fs::directory_iterator(out)) rgb += e.path().string().ends_with("_RGB.png");
  EXPECT_EQ(rgb, 4);
  // View 0 is silhouette 0 (bar), view 1 silhouette 97 mod 3 = 1 (disc).
  EXPECT_TRUE(fs::exists(out + "/0_bar_mask.png"));
  EXPECT_TRUE(fs::exists(out + "/1_disc_grasps.txt"));
  // The ground truth is what the true mask gives: eval on the masks matches every view.
  const auto e = compositeCli("eval " + out + " --format jacquard --input mask --quiet --json -");
  ASSERT_EQ(e.code, 0) << e.err;
  const nlohmann::json j = nlohmann::json::parse(e.out);
  EXPECT_EQ(j["summary"]["views"], 4);
  EXPECT_EQ(j["summary"]["success_top1"], 4) << e.out;
  EXPECT_DOUBLE_EQ(j["summary"]["mean_segmentation_iou"].get<double>(), 1.0);
}

TEST(CompositeCli, SameSeedSameViews) {
  const std::string dir = inputs();
  for (const char* o : {"/a", "/b"})
    ASSERT_EQ(compositeCli("composite --silhouettes " + dir + "/shapes --floors " + dir + "/floors --out " +
                           dir + o + " --views 2 --seed 3 --quiet")
                  .code,
              0);
  for (const char* f : {"/0_bar_RGB.png", "/1_disc_mask.png", "/1_disc_grasps.txt"})
    EXPECT_EQ(gw::test::slurp(dir + "/a" + f), gw::test::slurp(dir + "/b" + f)) << f;
  ASSERT_EQ(compositeCli("composite --silhouettes " + dir + "/shapes --floors " + dir + "/floors --out " +
                         dir + "/c --views 2 --seed 4 --quiet")
                .code,
            0);
  EXPECT_NE(gw::test::slurp(dir + "/a/0_bar_RGB.png"), gw::test::slurp(dir + "/c/0_bar_RGB.png"));
}

TEST(CompositeCli, BadInputIsOneLineNamingTheFolder) {
  const std::string dir = inputs();
  const auto r = compositeCli("composite --silhouettes " + dir + "/nowhere --floors " + dir +
                              "/floors --out " + dir + "/x");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(dir + "/nowhere: not a folder of silhouette images"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const auto u = compositeCli("composite --silhouettes " + dir + "/shapes --out " + dir + "/x");
  EXPECT_EQ(u.code, 2) << u.err;
  EXPECT_NE(u.err.find("--floors"), std::string::npos) << u.err;
  EXPECT_FALSE(fs::exists(dir + "/x"));
}

}  // namespace
