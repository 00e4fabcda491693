// grasp-cli track: per-frame JSON with status and left/right grasps; bad input exits with 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <utility>

#include "support/program_run.hpp"
#include "support/test_support.hpp"

namespace {

int runTrackCli(const std::string& args) { return gw::test::runProgram(GW_CLI_PATH, "track " + args).code; }

TEST(TrackCli, StereoJsonHasOneObjectPerFrame) {
  const std::string scene = gw::test::sourceDir() + "/samples/scenes/wrench_moving.json";
  for (const char* method : {"moments", "homography-first", "homography-previous"}) {
    SCOPED_TRACE(method);
    const std::string out = gw::test::tempDir() + "/track.json";
    ASSERT_EQ(runTrackCli(scene + " --frames 4 --stereo --method " + method + " --json " + out), 0);
    std::ifstream in(out);
    const auto j = nlohmann::json::parse(in);
    ASSERT_TRUE(j.is_array());
    ASSERT_EQ(j.size(), 4u);
    EXPECT_EQ(j[0]["status"], "new grasp");
    for (const auto& f : j) {
      for (const char* k : {"frame", "status", "left", "right"}) EXPECT_TRUE(f.contains(k)) << k;
      ASSERT_TRUE(f["left"].is_object());
      for (const char* k : {"p1", "p2", "alpha", "beta", "gamma", "failed_criteria", "relative"})
        EXPECT_TRUE(f["left"].contains(k)) << k;
      if (!f["right"]
               .is_object()) {  // a translation can fail (e.g. too few curvature peaks): reported, not faked
        EXPECT_EQ(f["right_status"], "lost");
        EXPECT_FALSE(f["right_message"].get<std::string>().empty());
      }
      if (std::string(method) == "moments") EXPECT_TRUE(f["right"].is_object());
    }
    EXPECT_EQ(j[3]["frame"], 3);
  }
}

/// Frames whose right-image (external) tracking is "tracked", i.e. the left grasp
/// translated to the right object passes the evaluation tolerance (thesis 5.4).
struct RightRate {
  int tracked = 0, frames = 0;
  double max_row_diff_px = 0;  ///< |v_left - v_right| of the grasp points (near-rectified head)
};

RightRate rightRate(const std::string& scene, const char* method, int frames) {
  const std::string out = gw::test::tempDir() + "/track_rate.json";
  RightRate rate;
  EXPECT_EQ(runTrackCli(scene + " --frames " + std::to_string(frames) + " --stereo --method " + method +
                        " --json " + out),
            0);
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  for (const auto& f : j) {
    ++rate.frames;
    if (f["right_status"] != "tracked" || !f["right"].is_object() || !f["left"].is_object()) continue;
    ++rate.tracked;
    for (const char* p : {"p1", "p2"})
      rate.max_row_diff_px = std::max(
          rate.max_row_diff_px, std::abs(f["left"][p][1].get<double>() - f["right"][p][1].get<double>()));
  }
  return rate;
}

TEST(TrackCli, RightImageTranslationSucceedsOnMostFrames) {
  const std::string scene = gw::test::sourceDir() + "/samples/scenes/wrench_moving.json";
  // Measured over 30 frames: moments 30, homography-first 26, homography-previous 25;
  // grasp-point rows of the two images within 1.0 px (parallel stereo head).
  const std::pair<const char*, int> expected[] = {
      {"moments", 29}, {"homography-first", 24}, {"homography-previous", 24}};
  for (const auto& [method, at_least] : expected) {
    SCOPED_TRACE(method);
    const RightRate r = rightRate(scene, method, 30);
    std::cout << method << ": right image tracked on " << r.tracked << "/" << r.frames
              << " frames, max row difference " << r.max_row_diff_px << " px\n";
    ASSERT_EQ(r.frames, 30);
    EXPECT_GE(r.tracked, at_least);
    EXPECT_LT(r.max_row_diff_px, 2.0);
  }
}

TEST(TrackCli, BadInputExitsWithTwo) {
  const std::string scene = gw::test::sourceDir() + "/samples/scenes/wrench_moving.json";
  EXPECT_EQ(runTrackCli("/nonexistent/sequence"), 2);
  EXPECT_EQ(runTrackCli(scene + " --method spline"), 2);
  EXPECT_EQ(runTrackCli(scene + " --frames 0"), 2);
  EXPECT_EQ(runTrackCli(""), 2);
  EXPECT_EQ(runTrackCli(scene + " --param no_such_param=1"), 2);
}

}  // namespace
