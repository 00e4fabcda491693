// grasp-cli render: writes left/, right/, poses.csv that the sequence source
// reads back identically to the simulated world; bad input exits with 2.
#include <gtest/gtest.h>

#include <filesystem>

#include "simulation/simulated_world.hpp"
#include "sources/open_source.hpp"
#include "support/program_run.hpp"
#include "support/test_support.hpp"

namespace {

int renderCli(const std::string& args) { return gw::test::runProgram(GW_CLI_PATH, args).code; }

TEST(RenderCli, RoundTripThroughTheSequenceSource) {
  const std::string scene = gw::test::sourceDir() + "/samples/scenes/wrench_moving.json";
  const std::string out = gw::test::tempDir() + "/seq";
  ASSERT_EQ(renderCli("render " + scene + " --frames 5 --out " + out), 0);
  for (const char* f : {"left/000000.png", "right/000004.png", "poses.csv", "calibration.json", "scene.json"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;

  auto seq = gw::openSource(out);
  ASSERT_TRUE(seq->isStereo());
  ASSERT_EQ(seq->frameCount(), 5);
  ASSERT_TRUE(seq->calibration());
  gw::SimulatedWorld world(gw::loadScene(scene));
  for (int k = 0; k < 5; ++k) {
    SCOPED_TRACE(k);
    auto a = seq->next();
    auto b = world.next();
    ASSERT_TRUE(a && b);
    EXPECT_TRUE(a->errors.empty());
    EXPECT_EQ(cv::norm(a->left, b->left, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(a->right, b->right, cv::NORM_INF), 0.0);
    ASSERT_TRUE(a->wMe_truth && b->wMe_truth);
    EXPECT_TRUE(a->wMe_truth->isApprox(*b->wMe_truth, 1e-12));
    EXPECT_NEAR(a->time_s, b->time_s, 1e-12);
  }
  // The scripted motion moved the head.
  EXPECT_GT(world.robot().pose().translation().norm(), 1e-4);
  // The scene written next to the images renders the same sequence.
  gw::SimulatedWorld again(gw::loadScene(out + "/scene.json"));
  EXPECT_LT(cv::norm(again.next()->left, seq->frame(0)->left, cv::NORM_INF), 2.0);
}

TEST(RenderCli, BadInputExitsWithTwo) {
  const std::string out = gw::test::tempDir() + "/x";
  EXPECT_EQ(renderCli("render /nonexistent/scene.json --out " + out), 2);
  EXPECT_EQ(renderCli("render builtin"), 2);                               // no --out
  EXPECT_EQ(renderCli("render builtin --out " + out + " --frames 0"), 2);  // bad count
  EXPECT_EQ(renderCli("render builtin --out " + out + " --bogus 1"), 2);
  EXPECT_EQ(renderCli("render builtin --out " + out + " --frames 2 --noise 0"), 0);
}

}  // namespace
