// DDS Security on the robot link (docs/security.md), two processes on loopback, each test
// in its own DDS domain; waits are bounded, never timed assertions. The robot runs with
// the robot enclave of the test keystore (secure_keystore.hpp).
#include <gtest/gtest.h>

#include "child_process.hpp"
#include "dds_test_env.hpp"
#include "middleware/port_codecs.hpp"
#include "secure_keystore.hpp"

namespace secure_link_test {

using gw::test::ChildProcess;
using gw::test::concat;
using gw::test::enclaveArgs;

const std::string kScene = gw::test::sourceDir() + "/samples/scenes/default.json";

std::vector<std::string> secureRobot() { return concat({GW_ROBOT_PATH, kScene}, enclaveArgs("/gw/robot")); }

// A plain participant (this test process, no security) on the robot's domain: it matches
// nothing (discovery is protected), its commands never reach the robot and it receives no
// image.
TEST(SecureLink, AnUnauthenticatedParticipantCanNeitherDiscoverNorMoveTheRobotNorSeeItsImages) {
  gw::test::useLoopbackDomain(212);
  const std::string dir = gw::test::tempDir();
  ChildProcess robot(secureRobot(), dir + "/robot212.txt");
  ASSERT_TRUE(gw::test::waitForOutput(robot, "idle: no command yet", 30)) << robot.output();
  EXPECT_NE(robot.output().find("DDS Security: enclave /gw/robot (CN=/gw/robot"), std::string::npos);
  using namespace gw::dds;
  Participant p(212);
  Writer cmd(p, &geometry_msgs_msg_dds__TwistStamped__desc, "rt/robot1/cmd_vel", QosProfile::Commands);
  Reader image(p, &sensor_msgs_msg_dds__Image__desc, "rt/robot1/left/image_raw", QosProfile::SensorData);
  int images = 0;
  for (int i = 0; i < 100; ++i) {  // 3 s: the robot publishes 90 frames meanwhile
    auto h = toMsg(gw::VelocityScrew::fourDof(0.01, 0, 0, 0), i, "end_effector");
    cmd.write(&h.msg);
    image.waitForData(0.03);
    images += image.take([](const void*, const dds_sample_info_t&) {});
  }
  EXPECT_EQ(cmd.matchedReaders(), 0u);
  EXPECT_EQ(image.matchedWriters(), 0u);
  EXPECT_EQ(images, 0);
  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(10), 0) << robot.output();
  EXPECT_EQ(robot.output().find("moving"), std::string::npos) << robot.output();
}

// The viewer enclave may read the robot's topics but its permissions do not allow
// publishing cmd_vel: Cyclone's access control refuses the topic (and so the writer).
TEST(SecureLink, AnAuthenticatedControllerWithoutPublishPermissionIsRefused) {
  gw::test::useLoopbackDomain(213);
  const std::string dir = gw::test::tempDir();
  ChildProcess robot(secureRobot(), dir + "/robot213.txt");
  ASSERT_TRUE(gw::test::waitForOutput(robot, "idle: no command yet", 30)) << robot.output();
  ChildProcess viewer(concat({GW_CLI_PATH, "servo", kScene, "--robot", "dds"}, enclaveArgs("/gw/viewer")),
                      dir + "/viewer213.txt");
  EXPECT_EQ(viewer.wait(60), 2) << viewer.output();
  EXPECT_NE(
      viewer.output().find("rt/robot1/cmd_vel': Not Allowed By Security (the enclave's signed permissions "
                           "do not allow it)"),
      std::string::npos)
      << viewer.output();
  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(10), 0);
  EXPECT_EQ(robot.output().find("moving"), std::string::npos) << robot.output();
}

TEST(SecureLink, AnExpiredCertificateIsRefusedWithAMessageNamingIt) {
  gw::test::useLoopbackDomain(214);
  const std::string dir = gw::test::tempDir();
  ChildProcess robot(concat({GW_ROBOT_PATH, kScene}, enclaveArgs("/gw/expired")), dir + "/expired214.txt");
  EXPECT_EQ(robot.wait(30), 2) << robot.output();
  EXPECT_NE(robot.output().find("gw/expired/cert.pem: certificate refused: expired on "), std::string::npos)
      << robot.output();
  ChildProcess servo(concat({GW_CLI_PATH, "servo", kScene, "--robot", "dds"}, enclaveArgs("/gw/expired")),
                     dir + "/expired214-servo.txt");
  EXPECT_EQ(servo.wait(30), 2) << servo.output();
  EXPECT_NE(servo.output().find("certificate refused: expired on "), std::string::npos) << servo.output();
  // permissive: runs, unauthenticated, and says why
  ChildProcess permissive(concat(concat({GW_ROBOT_PATH, kScene, "--frames", "2"}, enclaveArgs("/gw/expired")),
                                 {"--security", "permissive"}),
                          dir + "/expired214-permissive.txt");
  EXPECT_EQ(permissive.wait(30), 0) << permissive.output();
  EXPECT_NE(permissive.output().find("UNAUTHENTICATED link (permissive: "), std::string::npos)
      << permissive.output();
}

TEST(SecureLink, WithoutAKeystoreTheProgramsSayTheLinkIsUnauthenticated) {
  gw::test::useLoopbackDomain(215);
  ChildProcess robot({GW_ROBOT_PATH, kScene, "--frames", "2"}, gw::test::tempDir() + "/plain215.txt");
  EXPECT_EQ(robot.wait(30), 0) << robot.output();
  EXPECT_NE(robot.output().find("UNAUTHENTICATED link (no keystore given)"), std::string::npos)
      << robot.output();
}

TEST(SecureLink, AMissingEnclaveFileIsNamed) {
  gw::test::useLoopbackDomain(216);
  ChildProcess robot(concat({GW_ROBOT_PATH, kScene}, enclaveArgs("/gw/nobody")),
                     gw::test::tempDir() + "/nobody216.txt");
  EXPECT_EQ(robot.wait(30), 2) << robot.output();
  EXPECT_NE(robot.output().find("enclaves/gw/nobody: missing: no enclave /gw/nobody"), std::string::npos)
      << robot.output();
}

}  // namespace secure_link_test
