// A stalled controller: this test commands grasp-robot (another process, its own
// domain) at the frame rate, then stops sending. The robot must stop by its
// watchdog, say so on <ns>/status, and have moved after the last command no more
// than the commanded speed times (watchdog + 3 frame periods) -- distances in the
// robot's own simulation time, so the check does not depend on this machine's load.
#include <gtest/gtest.h>

#include "child_process.hpp"
#include "dds_test_env.hpp"
#include "middleware/port_codecs.hpp"
#include "middleware/remote_robot.hpp"

namespace {

using namespace gw::dds;

TEST(TwoProcesses, AStalledControllerStopsTheRobotWithinTheWatchdogTime) {
  gw::test::useLoopbackDomain(gw::test::domain::kWatchdog);
  const std::string dir = gw::test::tempDir();
  const double watchdog_s = 0.3, speed_mps = 0.02, period_s = 0.04;  // default.json: 25 Hz
  gw::test::ChildProcess robot({GW_ROBOT_PATH, gw::test::sourceDir() + "/samples/scenes/default.json",
                                "--no-camera", "--watchdog", std::to_string(watchdog_s)},
                               dir + "/robot.txt");
  auto p = std::make_shared<Participant>(gw::test::domain::kWatchdog);
  RemoteRobot link(p, "/robot1", 10.0);
  Writer cmd(*p, &geometry_msgs_msg_dds__TwistStamped__desc, "rt/robot1/cmd_vel", QosProfile::Commands);
  for (int i = 0; i < 500 && (!link.pose() || cmd.matchedReaders() == 0); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    link.poll(wallTimeS());
  }
  ASSERT_TRUE(link.pose()) << robot.output();
  for (int i = 0; i < 15; ++i) {  // move along x for 0.6 s
    auto h = toMsg(gw::VelocityScrew::fourDof(speed_mps, 0, 0, 0), wallTimeS(), "end_effector");
    cmd.write(&h.msg);
    std::this_thread::sleep_for(std::chrono::milliseconds(40));
  }
  link.poll(wallTimeS());
  const Eigen::Vector3d at_last_command = link.pose()->translation();
  ASSERT_EQ(link.robotState(), "moving") << robot.output();
  // Stalled: nothing more is sent. Wait (bounded) for the robot to say it stopped.
  for (int i = 0; i < 250 && link.robotState() == "moving"; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    link.poll(wallTimeS());
  }
  EXPECT_EQ(link.robotState(), "watchdog stopped") << robot.output();
  EXPECT_NE(link.robotReason().find("watchdog: no command for"), std::string::npos) << link.robotReason();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  link.poll(wallTimeS());
  const Eigen::Vector3d at_rest = link.pose()->translation();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  link.poll(wallTimeS());
  EXPECT_EQ(link.pose()->translation(), at_rest) << "the robot still moves";
  const double after_m = (at_rest - at_last_command).norm();
  EXPECT_LE(after_m, speed_mps * (watchdog_s + 3 * period_s)) << robot.output();
  EXPECT_GT(after_m, 0.0) << "the last command was held until the watchdog";
  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(10), 0);
}

}  // namespace
