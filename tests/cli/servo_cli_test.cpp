// grasp-cli landmark + servo end to end: learn the landmark from the rendered
// template of samples/scenes/landmark.json, then servo the default scene with it.
#include <gtest/gtest.h>

#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "simulation/simulated_world.hpp"
#include "support/program_run.hpp"
#include "support/test_support.hpp"
#include "target/landmark.hpp"

namespace {

/// Exit status; `out` (optional) gets stdout followed by stderr.
int servoCli(const std::string& args, std::string* out = nullptr) {
  const gw::test::ProgramRun r = gw::test::runProgram(GW_CLI_PATH, args);
  if (out) *out = r.out + r.err;
  return r.code;
}

TEST(ServoCli, LearnsTheLandmarkThenConvergesWithIt) {
  const std::string dir = gw::test::tempDir();
  gw::SimulatedWorld world(gw::loadScene(gw::test::sourceDir() + "/samples/scenes/landmark.json"));
  const auto f = world.next();
  ASSERT_TRUE(f && f->stereo());
  cv::imwrite(dir + "/l.png", f->left);
  cv::imwrite(dir + "/r.png", f->right);
  std::string out;
  ASSERT_EQ(
      servoCli("landmark " + dir + "/l.png " + dir + "/r.png --border bottom --out " + dir + "/calib.json",
               &out),
      0)
      << out;
  const auto lm = gw::loadLandmark(dir + "/calib.json");
  ASSERT_TRUE(lm.has_value());
  EXPECT_EQ(lm->border, gw::ImageBorder::Bottom);

  const std::string scene = gw::test::sourceDir() + "/samples/scenes/default.json";
  ASSERT_EQ(servoCli("servo " + scene + " --calib " + dir + "/calib.json --lambda 1 --frames 600 --csv " +
                         dir + "/servo.csv",
                     &out),
            0)
      << out;
  EXPECT_NE(out.find("CONVERGED"), std::string::npos) << out;
  EXPECT_NE(out.find("final pose error"), std::string::npos) << out;
  std::ifstream csv(dir + "/servo.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("time_s,x1l,y1l", 0), 0u);
  EXPECT_NE(header.find("vx_mps"), std::string::npos);
  EXPECT_NE(header.find("tracking_left"), std::string::npos);
  int rows = 0;
  while (std::getline(csv, row)) ++rows;
  EXPECT_GT(rows, 10);
}

TEST(ServoCli, SixDofReportsTheRank) {
  std::string out;
  const std::string scene = gw::test::sourceDir() + "/samples/scenes/default.json";
  ASSERT_EQ(servoCli("servo " + scene + " --dof 6 --lambda 1 --frames 400", &out), 0) << out;
  EXPECT_NE(out.find("rank 5"), std::string::npos) << out;
}

TEST(ServoCli, ExecuteClosesTheGripperAtConvergenceAndReportsTheOutcome) {
  const std::string scene = gw::test::sourceDir() + "/samples/scenes/default.json";
  const std::string dir = gw::test::tempDir();
  std::string out;
  ASSERT_EQ(servoCli("servo " + scene +
                         " --lambda 1 --frames 600 --param convergence_threshold_px=1.5 "
                         "--execute --csv " +
                         dir + "/servo.csv",
                     &out),
            0)
      << out;
  EXPECT_NE(out.find("CONVERGED"), std::string::npos) << out;
  EXPECT_NE(out.find("execution: holds (epsilon"), std::string::npos) << out;
  // The last CSV row is the frame that shows the closed grasp.
  std::ifstream csv(dir + "/servo.csv");
  std::string line, last;
  while (std::getline(csv, line)) last = line;
  EXPECT_NE(last.find(",holds,"), std::string::npos) << last;
}

TEST(ServoCli, BadInputExitsWith2) {
  EXPECT_EQ(servoCli("servo"), 2);
  EXPECT_EQ(servoCli("servo /nonexistent.json"), 2);
  const std::string scene = gw::test::sourceDir() + "/samples/scenes/default.json";
  EXPECT_EQ(servoCli("servo " + scene + " --dof 5"), 2);
  EXPECT_EQ(servoCli("servo " + scene + " --param no_such=1"), 2);
  const std::string dir = gw::test::tempDir();
  cv::imwrite(dir + "/black.png", cv::Mat1b::zeros(480, 640));
  std::string out;
  EXPECT_EQ(servoCli("landmark " + dir + "/black.png " + dir + "/black.png --border bottom", &out), 2);
  EXPECT_NE(out.find("cannot learn the landmark"), std::string::npos) << out;
  EXPECT_EQ(servoCli("landmark " + dir + "/black.png " + dir + "/black.png --border diagonal"), 2);
}

}  // namespace
