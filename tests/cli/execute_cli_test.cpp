// grasp-cli execute: runs the real binary (GW_CLI_PATH) on images drawn by the
// test; checks the JSON keys, the verdicts of known cases, determinism of the
// robust success for a seed, and exit 2 with a message on bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "support/program_run.hpp"
#include "support/test_support.hpp"

namespace {

using gw::test::slurp;

gw::test::ProgramRun executeCli(const std::vector<std::string>& args) {
  std::vector<std::string> a{"execute"};
  a.insert(a.end(), args.begin(), args.end());
  return gw::test::runProgram(GW_CLI_PATH, a);
}

class ExecuteCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = gw::test::tempDir();
    rect_ = dir_ + "/rect.png";
    cv::imwrite(rect_,
                gw::test::drawPolygon({320, 240}, gw::test::rotatedRect({160, 120}, 150, 60, 25), 220, 30));
  }
  nlohmann::json run(const std::vector<std::string>& args) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"--json", dir_ + "/out.json"});
    const auto r = executeCli(a);
    EXPECT_EQ(r.code, 0) << r.err;
    return nlohmann::json::parse(slurp(dir_ + "/out.json"));
  }
  std::string dir_, rect_;
};

TEST_F(ExecuteCli, TheSelectedCandidateOfARectangleHolds) {
  const auto j = run({rect_});
  for (const char* k : {"outcome", "rotation_deg", "translation_px", "contacts", "epsilon", "grasp", "mu",
                        "first_touch", "final_opening_px", "message"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["outcome"], "holds") << j["message"];
  EXPECT_FALSE(j.contains("blocked_by"));
  EXPECT_FALSE(j.contains("success_probability"));
  EXPECT_GT(j["epsilon"].get<double>(), 0);
  ASSERT_GE(j["contacts"].size(), 2u);
  for (const auto& c : j["contacts"]) {
    EXPECT_EQ(c["point"].size(), 2u);
    EXPECT_EQ(c["normal"].size(), 2u);
  }
  EXPECT_NEAR(j["mu"].get<double>(), std::tan(10 * CV_PI / 180), 1e-6);  // tan(beta_deg)
  EXPECT_EQ(j["grasp"]["source"], "search");
}

TEST_F(ExecuteCli, AGivenGraspAcrossTheLongSideWithAnOpeningTooSmallIsBlocked) {
  // Along the rectangle's 150 px side (drawn 25 deg counter-clockwise: -25 deg) with a 100 px opening.
  const auto j = run({rect_, "--grasp-center", "160,120", "--grasp-angle", "-25", "--opening", "100"});
  EXPECT_EQ(j["outcome"], "blocked");
  ASSERT_TRUE(j.contains("blocked_by"));
  EXPECT_NE(j["blocked_by"].get<std::string>().find("on the object at its pre-grasp position"),
            std::string::npos);
  EXPECT_EQ(j["grasp"]["source"], "given");
}

TEST_F(ExecuteCli, AGivenGraspAcrossTheShortSideHoldsWithTheDefaultOpening) {
  const auto j = run({rect_, "--grasp-center", "160,120", "--grasp-angle", "65", "--friction", "0.3"});
  EXPECT_EQ(j["outcome"], "holds") << j["message"];
  EXPECT_NEAR(j["mu"].get<double>(), 0.3, 1e-12);
  EXPECT_NEAR(j["final_opening_px"].get<double>(), 60, 3);
}

TEST_F(ExecuteCli, RobustSuccessIsReproducibleForASeed) {
  const auto a = run({rect_, "--samples", "30", "--seed", "5"});
  const auto b = run({rect_, "--samples", "30", "--seed", "5"});
  ASSERT_TRUE(a.contains("success_probability"));
  EXPECT_EQ(a["success_probability"], b["success_probability"]);
  EXPECT_EQ(a["robust"]["by_outcome"], b["robust"]["by_outcome"]);
  EXPECT_EQ(a["robust"]["samples"], 30);
  const double p = a["success_probability"].get<double>();
  EXPECT_GE(p, 0.0);
  EXPECT_LE(p, 1.0);
}

TEST_F(ExecuteCli, TheTextSummaryGivesTheVerdict) {
  const auto r = executeCli({rect_});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("verdict: holds"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("jaw 1 touches"), std::string::npos) << r.out;
}

TEST_F(ExecuteCli, AMmGripperNeedsTheScaleAndAPxOneChangesTheStroke) {
  const std::string mm = gw::test::sourceDir() + "/samples/grippers/robotiq_2f85.json";
  auto r = executeCli({rect_, "--gripper", mm});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("robotiq_2f85.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--px-per-mm"), std::string::npos) << r.err;
  // 85 mm at 0.5 px/mm = 42.5 px of stroke: the 60 px side does not fit any more.
  const auto j =
      run({rect_, "--gripper", mm, "--px-per-mm", "0.5", "--grasp-center", "160,120", "--grasp-angle", "65"});
  EXPECT_EQ(j["outcome"], "blocked") << j["message"];
  EXPECT_NEAR(j["gripper"]["max_opening_px"].get<double>(), 42.5, 1e-9);
}

struct BadArgs {
  std::vector<std::string> args;
  const char* message;
};
class ExecuteCliErrors : public ::testing::TestWithParam<BadArgs> {};

TEST_P(ExecuteCliErrors, ExitTwoWithAMessage) {
  const std::string dir = gw::test::tempDir(), img = dir + "/rect.png";
  cv::imwrite(img,
              gw::test::drawPolygon({320, 240}, gw::test::rotatedRect({160, 120}, 150, 60, 25), 220, 30));
  std::vector<std::string> args;
  for (const auto& a : GetParam().args) args.push_back(a == "IMG" ? img : a);
  const auto r = executeCli(args);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
}
INSTANTIATE_TEST_SUITE_P(
    BadInput, ExecuteCliErrors,
    ::testing::Values(BadArgs{{"/nonexistent/x.png"}, "/nonexistent/x.png"}, BadArgs{{}, "missing IMAGE"},
                      BadArgs{{"IMG", "--grasp", "999"}, "--grasp 999"},
                      BadArgs{{"IMG", "--grasp-center", "160,120"}, "--grasp-angle"},
                      BadArgs{{"IMG", "--grasp-center", "160", "--grasp-angle", "3"}, "--grasp-center"},
                      BadArgs{{"IMG", "--grasp", "0", "--grasp-center", "1,2", "--grasp-angle", "3"},
                              "exclude each other"},
                      BadArgs{{"IMG", "--friction", "-3"}, "friction_mu"},
                      BadArgs{{"IMG", "--gripper", "/nonexistent/g.json"}, "/nonexistent/g.json"},
                      BadArgs{{"IMG", "--opening", "-4"}, "--opening"}));

}  // namespace
