// Robot > DDS in the workbench, offscreen, with the robot in grasp-robot (another
// process, loopback only, a DDS domain of its own, dds_domains.hpp): the status bar says connected,
// the loop moves the robot; killing grasp-robot makes the state stale, the controller
// stops with the reason in the status bar and the log, and the last command on the
// wire is the zero velocity. Secured (DDS Security, an enclave of a keystore made by
// grasp-cli): the workbench drives a secured grasp-robot and says so; expired credentials
// are refused before anything connects. Waits are bounded (frame counts), never timed assertions.
#include <gtest/gtest.h>

#include "robot_choice.hpp"
#include "workbench_fixture.hpp"

#ifdef GW_HAVE_DDS
#include "middleware/child_process.hpp"
#include "middleware/dds_entity.hpp"
#include "middleware/dds_test_env.hpp"
#include "middleware/port_codecs.hpp"
#include "middleware/secure_keystore.hpp"
#endif

using namespace gw;
using namespace gw::app;
using gw::test::Workbench;

#ifdef GW_HAVE_DDS
namespace {

/// Every velocity written on rt/robot1/cmd_vel since the last call, oldest first.
std::vector<VelocityScrew> takeCommands(dds::Reader& r) {
  std::vector<VelocityScrew> v;
  r.take([&](const void* s, const dds_sample_info_t&) {
    v.push_back(dds::fromMsg(*static_cast<const dds::TwistStampedMsg*>(s)));
  });
  return v;
}

double moved_m(const RobotLinkInfo& a, const RobotLinkInfo& b) {
  return std::hypot(std::hypot(a.pose_xyz_yaw[0] - b.pose_xyz_yaw[0], a.pose_xyz_yaw[1] - b.pose_xyz_yaw[1]),
                    a.pose_xyz_yaw[2] - b.pose_xyz_yaw[2]);
}

}  // namespace
#endif

TEST(RobotDds, WorkbenchDrivesGraspRobotAndStopsWhenItDies) {
#ifndef GW_HAVE_DDS
  GTEST_SKIP() << "built without Cyclone DDS: Robot > DDS is disabled (RobotChoice.MenuOffersDdsOnly...)";
#else
  gw::test::useLoopbackDomain(gw::test::domain::kWorkbenchRobot);
  const std::string dir = gw::test::tempDir();
  gw::test::ChildProcess robot({GW_ROBOT_PATH, gw::test::sourceDir() + "/samples/scenes/default.json"},
                               dir + "/robot.txt");
  ASSERT_TRUE(robot.started());
  auto spy_participant = std::make_shared<dds::Participant>(gw::test::domain::kWorkbenchRobot);
  dds::Reader commands(*spy_participant, &geometry_msgs_msg_dds__TwistStamped__desc, "rt/robot1/cmd_vel",
                       dds::QosProfile::Commands);

  Workbench b;
  RobotChoice c;
  c.dds = true;
  c.stale_s = 1.5;  // generous: a loaded test machine must not starve grasp-robot into "stale"
  ASSERT_TRUE(b.session.setRobotChoice(c));
  b.open(gw::test::sceneDefault());
  EXPECT_TRUE(b.session.sourceDescription().contains(QString::fromStdString(
      "robot /robot1 over DDS (domain " + std::to_string(gw::test::domain::kWorkbenchRobot))))
      << b.session.sourceDescription().toStdString();
  auto state = [&] { return b.session.robotStatus().state; };
  for (int i = 0;
       i < 200 && !(state() == RobotLinkInfo::State::Connected && b.session.robotStatus().has_pose); ++i)
    b.steps(1);  // before the robot answers, a step waits at most 0.25 s for its images
  ASSERT_EQ(state(), RobotLinkInfo::State::Connected) << robot.output();
  ASSERT_TRUE(b.session.robotStatus().has_pose);
  const QString connected = b.window.workbenchStatusBar()->robotText();
  EXPECT_TRUE(connected.startsWith("Robot: DDS /robot1 — connected (state ")) << connected.toStdString();

  // The loop runs: the robot (in the other process) moves under the workbench's commands.
  const RobotLinkInfo start = b.session.robotStatus();
  bool commanded = false;
  for (int i = 0; i < 600 && moved_m(start, b.session.robotStatus()) < 1e-3; ++i) {
    b.steps(1);
    for (const VelocityScrew& v : takeCommands(commands)) commanded = commanded || !v.isZero();
  }
  ASSERT_GE(moved_m(start, b.session.robotStatus()), 1e-3) << robot.output();
  EXPECT_TRUE(commanded);
  EXPECT_EQ(state(), RobotLinkInfo::State::Connected)
      << b.window.workbenchStatusBar()->robotText().toStdString();
  EXPECT_TRUE(b.errors.isEmpty()) << b.errors.join("\n").toStdString();

  robot.signal(SIGKILL);
  robot.wait(10);
  for (int i = 0; i < 40 && !b.session.robotStatus().stopped(); ++i) b.steps(1);  // each waits <= 1.5 s
  const RobotLinkInfo stopped = b.session.robotStatus();
  ASSERT_EQ(stopped.state, RobotLinkInfo::State::Stale);
  EXPECT_TRUE(stopped.reason.contains("robot state stale: no new pose on rt/robot1/pose"))
      << stopped.reason.toStdString();
  for (double v : stopped.last_command) EXPECT_EQ(v, 0.0);
  const QString text = b.window.workbenchStatusBar()->robotText();
  EXPECT_TRUE(text.contains("stale: no state for") && text.contains("— robot stopped · UNAUTHENTICATED"))
      << text.toStdString();
  ASSERT_FALSE(b.errors.isEmpty());
  EXPECT_TRUE(b.errors.back().contains("stopped (zero velocity sent)") &&
              b.errors.back().contains("no new pose on rt/robot1/pose"))
      << b.errors.back().toStdString();
  EXPECT_FALSE(b.session.playback()->playing());
  // The last command on the wire is the zero velocity (delivery waited for, bounded) ...
  std::vector<VelocityScrew> sent = takeCommands(commands);
  for (int i = 0; i < 50 && (sent.empty() || !sent.back().isZero()); ++i) {
    commands.waitForData(0.1);
    for (const VelocityScrew& v : takeCommands(commands)) sent.push_back(v);
  }
  ASSERT_FALSE(sent.empty());
  EXPECT_TRUE(sent.back().isZero());
  // ... and stepping on sends nothing but zero.
  b.steps(2);
  commands.waitForData(0.3);
  for (const VelocityScrew& v : takeCommands(commands)) EXPECT_TRUE(v.isZero());
  EXPECT_EQ(b.session.robotStatus().state, RobotLinkInfo::State::Stale);
#endif
}

TEST(RobotDds, WorkbenchDrivesASecuredGraspRobotWithItsEnclave) {
#ifndef GW_HAVE_DDS
  GTEST_SKIP() << "built without Cyclone DDS";
#else
  gw::test::useLoopbackDomain(gw::test::domain::kWorkbenchSecured);
  const std::string dir = gw::test::tempDir();
  gw::test::ChildProcess robot(
      gw::test::concat({GW_ROBOT_PATH, gw::test::sourceDir() + "/samples/scenes/default.json"},
                       gw::test::enclaveArgs("/gw/robot")),
      dir + "/robot218.txt");
  ASSERT_TRUE(robot.started());
  Workbench b;
  RobotChoice c;
  c.dds = true;
  c.stale_s = 1.5;
  c.keystore = QString::fromStdString(gw::test::secureKeystore());
  c.enclave = "/gw/controller";
  ASSERT_TRUE(b.session.setRobotChoice(c)) << b.errors.join("\n").toStdString();
  b.open(gw::test::sceneDefault());
  EXPECT_TRUE(b.session.sourceDescription().contains("DDS Security: enclave /gw/controller"))
      << b.session.sourceDescription().toStdString();
  for (int i = 0; i < 300 && !(b.session.robotStatus().state == RobotLinkInfo::State::Connected &&
                               b.session.robotStatus().has_pose);
       ++i)
    b.steps(1);
  ASSERT_EQ(b.session.robotStatus().state, RobotLinkInfo::State::Connected) << robot.output();
  const QString text = b.window.workbenchStatusBar()->robotText();
  EXPECT_TRUE(text.endsWith(" · secured as CN=/gw/controller")) << text.toStdString();
  const RobotLinkInfo start = b.session.robotStatus();
  for (int i = 0; i < 600 && moved_m(start, b.session.robotStatus()) < 1e-3; ++i) b.steps(1);
  EXPECT_GE(moved_m(start, b.session.robotStatus()), 1e-3) << robot.output();
  EXPECT_TRUE(gw::test::waitForOutput(robot, "(commanded by CN=/gw/controller)", 10)) << robot.output();
  robot.signal(SIGTERM);
  robot.wait(10);
#endif
}

TEST(RobotDds, ExpiredCredentialsAreRefusedNamingTheCertificate) {
#ifndef GW_HAVE_DDS
  GTEST_SKIP() << "built without Cyclone DDS";
#else
  Workbench b;
  RobotChoice c;
  c.dds = true;
  c.keystore = QString::fromStdString(gw::test::secureKeystore());
  c.enclave = "/gw/expired";
  EXPECT_FALSE(b.session.setRobotChoice(c));  // enforce: refused, the in-process robot stays
  EXPECT_FALSE(b.session.robotChoice().dds);
  ASSERT_FALSE(b.errors.isEmpty());
  EXPECT_TRUE(b.errors.back().contains("cert.pem") && b.errors.back().contains("expired"))
      << b.errors.back().toStdString();
  c.permissive = true;  // permissive: connects unauthenticated and says why
  ASSERT_TRUE(b.session.setRobotChoice(c)) << b.errors.join("\n").toStdString();
  EXPECT_TRUE(b.session.robotChoice().dds);
#endif
}
