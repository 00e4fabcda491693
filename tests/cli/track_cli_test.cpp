// grasp-cli track: per-frame JSON with status and left/right grasps; bad input exits with 2.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace {

int runTrackCli(const std::string& args) {
  const std::string cmd = std::string(GW_CLI_PATH) + " track " + args + " > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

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

TEST(TrackCli, BadInputExitsWithTwo) {
  const std::string scene = gw::test::sourceDir() + "/samples/scenes/wrench_moving.json";
  EXPECT_EQ(runTrackCli("/nonexistent/sequence"), 2);
  EXPECT_EQ(runTrackCli(scene + " --method spline"), 2);
  EXPECT_EQ(runTrackCli(scene + " --frames 0"), 2);
  EXPECT_EQ(runTrackCli(""), 2);
  EXPECT_EQ(runTrackCli(scene + " --param no_such_param=1"), 2);
}

}  // namespace
