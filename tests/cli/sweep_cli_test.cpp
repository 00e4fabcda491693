// grasp-cli sweep end to end: a seeded experiment prints the same table twice and
// writes its CSV and PNG; bad ranges and lists are refused with a clear message, exit 2.
#include <gtest/gtest.h>

#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "support/program_run.hpp"
#include "support/test_support.hpp"

namespace {

/// Exit status; `out` gets stdout followed by stderr.
int sweepCli(const std::string& args, std::string* out) {
  const gw::test::ProgramRun r = gw::test::runProgram(GW_CLI_PATH, args);
  *out = r.out + r.err;
  return r.code;
}

using gw::test::slurp;

const std::string kScene = gw::test::sourceDir() + "/samples/scenes/default.json";

TEST(SweepCli, SeededClosedLoopSweepGivesTheSameTableTwice) {
  const std::string dir = gw::test::tempDir();
  const std::string args =
      "sweep " + kScene + " --runs 2 --noise 0,3 --lambda 1.5 --frames 30 --seed 5 --jobs 2";
  std::string a, b;
  ASSERT_EQ(sweepCli(args + " --csv " + dir + "/a.csv --png " + dir + "/a.png", &a), 0) << a;
  ASSERT_EQ(sweepCli(args + " --csv " + dir + "/b.csv", &b), 0) << b;
  EXPECT_EQ(a, b);
  EXPECT_NE(a.find("noise_gray lambda_per_s runs converged_%"), std::string::npos) << a;
  EXPECT_EQ(slurp(dir + "/a.csv"), slurp(dir + "/b.csv"));
  int rows = 0;
  std::istringstream csv(slurp(dir + "/a.csv"));
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 1 + 4);  // header + 2 noise levels x 1 lambda x 2 runs
  const cv::Mat png = cv::imread(dir + "/a.png");
  EXPECT_EQ(png.cols, 1500);
  EXPECT_EQ(png.rows, 500);
}

TEST(SweepCli, SearchSweepReportsSuccessPerNoiseAndBlur) {
  std::string out;
  ASSERT_EQ(sweepCli("sweep " + kScene + " --search --runs 2 --noise 0,5 --blur 0,1 --seed 2", &out), 0)
      << out;
  EXPECT_NE(out.find("noise_gray blur_px runs success_%"), std::string::npos) << out;
  EXPECT_NE(out.find("\n0 0 2 100.0 "), std::string::npos) << out;  // the clean image: its grasp
}

struct BadArgs {
  const char* name;
  const char* args;
  const char* message;
};

class SweepCliBad : public ::testing::TestWithParam<BadArgs> {};

TEST_P(SweepCliBad, ExitsTwoWithAClearMessage) {
  const BadArgs& p = GetParam();
  SCOPED_TRACE(p.args);
  std::string out;
  EXPECT_EQ(sweepCli(std::string("sweep ") + kScene + " " + p.args, &out), 2) << out;
  EXPECT_NE(out.find(p.message), std::string::npos) << out;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SweepCliBad,
    ::testing::Values(
        BadArgs{"NegativeNoise", "--noise 0,-1", "--noise: -1 is outside 0..100"},
        BadArgs{"MalformedNoise", "--noise 0,,2", "--noise expects comma-separated numbers"},
        BadArgs{"ShortStartRange", "--start-range 0.1,0.1", "--start-range expects x_m,y_m,z_m,yaw_deg"},
        BadArgs{"HugeYawRange", "--start-range 0.01,0.01,0.01,270", "yaw 270 deg is outside 0..180"},
        BadArgs{"ZeroLambda", "--lambda 1,0", "--lambda: 0 is outside (0, 20]"},
        BadArgs{"ZeroRuns", "--runs 0", "--runs must be >= 1"},
        BadArgs{"BadDof", "--dof 5", "--dof must be 4 or 6"},
        BadArgs{"BadBlurForSearch", "--search --blur 0,20", "--blur: 20 px is outside 0..10"}),
    [](const ::testing::TestParamInfo<BadArgs>& i) { return std::string(i.param.name); });

TEST(SweepCli, MissingSceneIsNamed) {
  std::string out;
  EXPECT_EQ(sweepCli("sweep /nonexistent/scene.json --runs 1", &out), 2) << out;
  EXPECT_NE(out.find("/nonexistent/scene.json"), std::string::npos) << out;
}

}  // namespace
