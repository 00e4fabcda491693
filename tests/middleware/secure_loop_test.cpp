// The closed loop over a secured link (DDS Security, docs/security.md) and one controller
// at a time (core/middleware/command_lease.hpp). Two or three processes on loopback, each
// test in its own DDS domain; waits are bounded (ChildProcess::wait).
#include <gtest/gtest.h>

#include <regex>

#include "child_process.hpp"
#include "dds_test_env.hpp"
#include "secure_keystore.hpp"

namespace secure_loop_test {

using gw::test::ChildProcess;
using gw::test::concat;
using gw::test::enclaveArgs;

const std::string kScene = gw::test::sourceDir() + "/samples/scenes/default.json";

struct Summary {
  long frames = -1;
  double pixel_error_px = NAN;
};

Summary parse(const std::string& out) {
  Summary s;
  std::smatch m;
  if (std::regex_search(out, m, std::regex("CONVERGED after (\\d+) frames"))) s.frames = std::stol(m[1]);
  if (std::regex_search(out, m, std::regex("final pixel error: ([-0-9.e]+) px")))
    s.pixel_error_px = std::stod(m[1]);
  return s;
}

// As TwoProcesses.ClosedLoopWithGraspRobotEqualsTheInProcessLoop, secured: the lockstep
// loop is deterministic, so encryption must not change a single frame.
TEST(SecureLoop, ASecuredClosedLoopEqualsTheInProcessLoop) {
  gw::test::useLoopbackDomain(gw::test::domain::kSecureLoop);
  const std::string dir = gw::test::tempDir();
  ChildProcess local({GW_CLI_PATH, "servo", kScene}, dir + "/local217.txt");
  ASSERT_EQ(local.wait(120), 0) << local.output();
  const Summary a = parse(local.output());
  ASSERT_GT(a.frames, 0) << local.output();
  ChildProcess robot(
      concat({GW_ROBOT_PATH, kScene, "--lockstep", "--wait-peer", "30"}, enclaveArgs("/gw/robot")),
      dir + "/robot217.txt");
  ChildProcess remote(concat({GW_CLI_PATH, "servo", kScene, "--robot", "dds"}, enclaveArgs("/gw/controller")),
                      dir + "/remote217.txt");
  ASSERT_EQ(remote.wait(180), 0) << remote.output() << "\n--- robot:\n" << robot.output();
  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(10), 0) << robot.output();
  const Summary b = parse(remote.output());
  EXPECT_EQ(b.frames, a.frames) << remote.output();
  EXPECT_NEAR(b.pixel_error_px, a.pixel_error_px, 1e-6);
  EXPECT_NE(remote.output().find("DDS Security: enclave /gw/controller"), std::string::npos)
      << remote.output();
  EXPECT_NE(robot.output().find("(commanded by CN=/gw/controller)"), std::string::npos) << robot.output();
}

// The first controller holds the robot; the second is refused and told who holds it, the
// robot drops its commands; when the first one ends, the robot stops and is free again.
TEST(SecureLoop, TwoControllersOnlyTheOwnerMovesTheRobot) {
  gw::test::useLoopbackDomain(gw::test::domain::kSecureTwoControllers);
  const std::string dir = gw::test::tempDir();
  ChildProcess robot(concat({GW_ROBOT_PATH, kScene}, enclaveArgs("/gw/robot")), dir + "/robot218.txt");
  ChildProcess first(concat({GW_CLI_PATH, "servo", kScene, "--robot", "dds", "--frames", "150"},
                            enclaveArgs("/gw/controller")),
                     dir + "/first218.txt");
  ASSERT_TRUE(gw::test::waitForOutput(robot, "(commanded by CN=/gw/controller)", 60))
      << robot.output() << "\n--- first:\n"
      << first.output();
  ChildProcess second(
      concat({GW_CLI_PATH, "servo", kScene, "--robot", "dds"}, enclaveArgs("/gw/controller2")),
      dir + "/second218.txt");
  EXPECT_EQ(second.wait(60), 1) << second.output();
  EXPECT_NE(
      second.output().find("refused: robot /robot1 is commanded by CN=/gw/controller (one controller at a "
                           "time)"),
      std::string::npos)
      << second.output();
  EXPECT_EQ(first.wait(120), 0) << first.output();
  EXPECT_EQ(first.output().find("refused"), std::string::npos) << first.output();
  // The owner gone: the robot stops (watchdog, or its writer lost) and frees the lease.
  EXPECT_TRUE(gw::test::waitForOutput(robot, "stopped", 30)) << robot.output();
  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(10), 0);
  const std::string log = robot.output();
  EXPECT_NE(log.find("robot: refused commands from CN=/gw/controller2: commanded by CN=/gw/controller"),
            std::string::npos)
      << log;
  EXPECT_EQ(log.find("(commanded by CN=/gw/controller2)"), std::string::npos) << log;
}

}  // namespace secure_loop_test
