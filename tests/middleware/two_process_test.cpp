// Two processes on loopback, each test in its own DDS domain: grasp-cli servo with
// the robot in grasp-robot. Waits are bounded (ChildProcess::wait), never timed
// assertions.
#include <gtest/gtest.h>

#include <regex>

#include "child_process.hpp"
#include "dds_test_env.hpp"

namespace {

using gw::test::ChildProcess;

const std::string kScene = gw::test::sourceDir() + "/samples/scenes/default.json";

struct Summary {
  long frames = -1;
  double pixel_error_px = NAN;
  double x = NAN, y = NAN, z = NAN, yaw_deg = NAN;
};

Summary parse(const std::string& out) {
  Summary s;
  std::smatch m;
  if (std::regex_search(out, m, std::regex("CONVERGED after (\\d+) frames"))) s.frames = std::stol(m[1]);
  if (std::regex_search(out, m, std::regex("final pixel error: ([-0-9.e]+) px")))
    s.pixel_error_px = std::stod(m[1]);
  if (std::regex_search(
          out, m,
          std::regex("robot pose \\([a-z ]+\\): ([-0-9.]+) ([-0-9.]+) ([-0-9.]+) m, yaw ([-0-9.]+)"))) {
    s.x = std::stod(m[1]);
    s.y = std::stod(m[2]);
    s.z = std::stod(m[3]);
    s.yaw_deg = std::stod(m[4]);
  }
  return s;
}

// Tolerance: the lockstep loop is deterministic (same images, same doubles on the wire),
// so it must take the same number of frames and end within 1e-6 px and 1e-6 m.
TEST(TwoProcesses, ClosedLoopWithGraspRobotEqualsTheInProcessLoop) {
  gw::test::useLoopbackDomain(gw::test::domain::kTwoProcessLoop);
  const std::string dir = gw::test::tempDir();
  ChildProcess local({GW_CLI_PATH, "servo", kScene}, dir + "/local.txt");
  ASSERT_EQ(local.wait(120), 0) << local.output();
  const Summary a = parse(local.output());
  ASSERT_GT(a.frames, 0) << local.output();

  ChildProcess robot({GW_ROBOT_PATH, kScene, "--lockstep", "--wait-peer", "30"}, dir + "/robot.txt");
  // Default staleness (0.5 s): on a loaded machine the controller's time to answer a frame
  // does not count (staleness_test.cpp), and a lost best-effort image is sent again.
  ChildProcess remote({GW_CLI_PATH, "servo", kScene, "--robot", "dds"}, dir + "/remote.txt");
  ASSERT_EQ(remote.wait(120), 0) << remote.output() << "\n--- robot:\n" << robot.output();
  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(10), 0) << robot.output();
  const Summary b = parse(remote.output());
  SCOPED_TRACE(remote.output());
  EXPECT_EQ(b.frames, a.frames);
  EXPECT_NEAR(b.pixel_error_px, a.pixel_error_px, 1e-6);
  EXPECT_NEAR(b.x, a.x, 1e-6);
  EXPECT_NEAR(b.y, a.y, 1e-6);
  EXPECT_NEAR(b.z, a.z, 1e-6);
  EXPECT_NEAR(b.yaw_deg, a.yaw_deg, 1e-4);
  EXPECT_NE(robot.output().find("rt/robot1/cmd_vel"), std::string::npos);
}

TEST(TwoProcesses, KillingGraspRobotStopsTheControllerWithAReason) {
  gw::test::useLoopbackDomain(gw::test::domain::kTwoProcessWatchdog);
  const std::string dir = gw::test::tempDir();
  ChildProcess robot({GW_ROBOT_PATH, kScene}, dir + "/robot.txt");  // real time: ~20 s to converge
  ChildProcess remote({GW_CLI_PATH, "servo", kScene, "--robot", "dds", "--stale", "0.5"},
                      dir + "/remote.txt");
  // Kill the robot once the loop runs (its status says it moves), at most 20 s from now.
  for (int i = 0; i < 1000 && robot.output().find("moving") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_NE(robot.output().find("moving"), std::string::npos) << robot.output() << "\n" << remote.output();
  std::this_thread::sleep_for(std::chrono::seconds(1));  // let it move for a while
  robot.signal(SIGKILL);
  robot.wait(10);
  const int rc = remote.wait(30);
  const std::string out = remote.output();
  EXPECT_EQ(rc, 1) << out;
  EXPECT_NE(out.find("result: STOPPED"), std::string::npos) << out;
  EXPECT_NE(out.find("robot state stale: no new pose on rt/robot1/pose"), std::string::npos) << out;
  EXPECT_EQ(out.find("CONVERGED"), std::string::npos) << out;
}

}  // namespace
