// The controller holding a secured robot is killed (SIGKILL: no goodbye, its writer stays
// matched until its DDS lease ends): the robot stops with zero velocity and says why, its
// status no longer names a controller, and a second controller then takes the robot.
// Also grasp-cli track on the secured stereo head. The test process watches the robot as
// the viewer enclave (a secured participant: it may read pose and status). Each test in
// its own DDS domain (dds_domains.hpp); waits are bounded, never timed assertions.
#include <gtest/gtest.h>

#include <csignal>
#include <functional>
#include <optional>

#include "child_process.hpp"
#include "dds_test_env.hpp"
#include "middleware/dds_security.hpp"
#include "middleware/port_codecs.hpp"
#include "secure_keystore.hpp"

namespace secure_owner_test {

using namespace gw::dds;
using gw::test::ChildProcess;
using gw::test::concat;
using gw::test::enclaveArgs;

const std::string kScene = gw::test::sourceDir() + "/samples/scenes/default.json";

struct Status {
  std::string state, reason, controller;
};

/// The viewer's view of the robot: its status and poses, read over the secured link.
struct Watcher {
  explicit Watcher(int domain)
      : p(domain, LinkSecurity::prepare({gw::test::secureKeystore(), "/gw/viewer", SecurityMode::Enforce})) {}
  Participant p;
  Reader status{p, &grasp_workbench_msgs_msg_dds__RobotStatus__desc, "rt/robot1/status",
                QosProfile::Commands};
  Reader pose{p, &geometry_msgs_msg_dds__PoseStamped__desc, "rt/robot1/pose", QosProfile::Commands};
  Status last;

  /// Reads statuses until one satisfies `pred` (at most timeout_s); it, or nullopt.
  std::optional<Status> waitForStatus(const std::function<bool(const Status&)>& pred, double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      status.waitForData(0.05);
      std::optional<Status> found;
      status.take([&](const void* s, const dds_sample_info_t&) {
        const auto& m = *static_cast<const RobotStatusMsg*>(s);
        last = {m.state ? m.state : "", m.reason ? m.reason : "", m.controller ? m.controller : ""};
        if (!found && pred(last)) found = last;
      });
      if (found) return found;
    }
    return std::nullopt;
  }
  /// The positions of the poses received during `duration_s` (older ones dropped first).
  std::vector<Eigen::Vector3d> positionsDuring(double duration_s) {
    pose.take([](const void*, const dds_sample_info_t&) {});
    std::this_thread::sleep_for(std::chrono::duration<double>(duration_s));
    std::vector<Eigen::Vector3d> v;
    pose.take([&](const void* s, const dds_sample_info_t&) {
      v.push_back(fromMsg(*static_cast<const PoseStampedMsg*>(s)).translation());
    });
    return v;
  }
};

/// How the robot finds its owner gone: the watchdog (no command for --watchdog s), or, with
/// a watchdog longer than the owner's DDS lease (Cyclone's default 10 s), liveliness: the
/// killed owner's writer is no longer matched.
struct LostOwner {
  const char* name;
  const char* watchdog_s;
  const char* state;     ///< the status's state once stopped
  const char* log_line;  ///< what the robot's log says
  int domain;
};

void PrintTo(const LostOwner& c, std::ostream* os) { *os << c.name; }

class SecureOwner : public ::testing::TestWithParam<LostOwner> {};

TEST_P(SecureOwner, AKilledOwnerStopsTheRobotWithZeroVelocityAndTheNextControllerTakesIt) {
  const LostOwner& c = GetParam();
  const int domain = c.domain;
  gw::test::useLoopbackDomain(domain);
  const std::string dir = gw::test::tempDir();
  ChildProcess robot(concat({GW_ROBOT_PATH, kScene, "--watchdog", c.watchdog_s}, enclaveArgs("/gw/robot")),
                     dir + "/robot.txt");
  Watcher watch(domain);
  // A small gain: still moving when it is killed, however slow the machine.
  ChildProcess first(concat({GW_CLI_PATH, "servo", kScene, "--robot", "dds", "--lambda", "0.05"},
                            enclaveArgs("/gw/controller")),
                     dir + "/first.txt");
  // The status names the holder while it commands, and the robot moves.
  const auto held =
      watch.waitForStatus([](const Status& s) { return s.controller == "CN=/gw/controller"; }, 60);
  ASSERT_TRUE(held) << "last status: " << watch.last.state << " / " << watch.last.controller << "\n"
                    << robot.output() << "\n--- first:\n"
                    << first.output();
  bool moved = false;  // the first frames may command zero (no target yet)
  for (int i = 0; i < 40 && !moved; ++i) {
    const auto p = watch.positionsDuring(0.3);
    moved = p.size() >= 2 && (p.back() - p.front()).norm() > 0;
  }
  EXPECT_TRUE(moved) << "the owner's commands move the robot\n" << robot.output();

  const std::size_t before_kill = robot.output().size();
  first.signal(SIGKILL);
  EXPECT_EQ(first.wait(10), -1);  // died by the signal
  const auto stopped =
      watch.waitForStatus([&](const Status& s) { return s.controller.empty() && s.state == c.state; }, 40);
  ASSERT_TRUE(stopped) << "last status: " << watch.last.state << " / " << watch.last.reason << "\n"
                       << robot.output();
  EXPECT_NE(stopped->reason.find(": stopped"), std::string::npos) << stopped->reason;
  const std::string after_kill = robot.output().substr(before_kill);
  EXPECT_NE(after_kill.find(c.log_line), std::string::npos) << after_kill;
  // Zero velocity: the robot keeps publishing, and its pose no longer changes.
  const auto still = watch.positionsDuring(0.5);
  ASSERT_GE(still.size(), 3u) << robot.output();
  for (const Eigen::Vector3d& p : still) EXPECT_EQ(p, still.front());

  // Free again: a second controller takes the robot and moves it.
  ChildProcess second(concat({GW_CLI_PATH, "servo", kScene, "--robot", "dds", "--frames", "40"},
                             enclaveArgs("/gw/controller2")),
                      dir + "/second.txt");
  const auto taken =
      watch.waitForStatus([](const Status& s) { return s.controller == "CN=/gw/controller2"; }, 60);
  EXPECT_TRUE(taken) << robot.output() << "\n--- second:\n" << second.output();
  EXPECT_EQ(second.wait(120), 0) << second.output();
  EXPECT_EQ(second.output().find("refused"), std::string::npos) << second.output();
  EXPECT_NE(robot.output().substr(before_kill).find("(commanded by CN=/gw/controller2)"), std::string::npos)
      << robot.output();
  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(10), 0) << robot.output();
}

INSTANTIATE_TEST_SUITE_P(
    LostBy, SecureOwner,
    ::testing::Values(LostOwner{"Watchdog", "0.5", "watchdog stopped", "robot: watchdog: no command for ",
                                gw::test::domain::kSecureOwnerLost},
                      LostOwner{"Liveliness", "60", "controller lost",
                                "robot: controller CN=/gw/controller lost (its writer is gone): stopped",
                                gw::test::domain::kSecureOwnerLiveliness}),
    [](const ::testing::TestParamInfo<LostOwner>& i) { return std::string(i.param.name); });

// grasp-cli track --source dds: with the viewer enclave follows the secured stereo head;
// without credentials every frame is lost (no stereo pair arrives).
TEST(SecureTrack, FollowsTheSecuredStereoHeadWithTheViewerEnclave) {
  gw::test::useLoopbackDomain(gw::test::domain::kSecureTrack);
  const std::string dir = gw::test::tempDir();
  ChildProcess robot(concat({GW_ROBOT_PATH, kScene}, enclaveArgs("/gw/robot")), dir + "/robot.txt");
  ChildProcess track(
      concat({GW_CLI_PATH, "track", "--source", "dds:/robot1/left/image_raw,/robot1/right/image_raw",
              "--stereo", "--frames", "5"},
             enclaveArgs("/gw/viewer")),
      dir + "/track.txt");
  ASSERT_EQ(track.wait(90), 0) << track.output() << "\n--- robot:\n" << robot.output();
  const std::string out = track.output();
  EXPECT_NE(out.find("5 frames: new grasp 1; tracked 4;"), std::string::npos) << out;
  EXPECT_NE(out.find("track: DDS images rt/robot1/left/image_raw + rt/robot1/right/image_raw (domain " +
                     std::to_string(gw::test::domain::kSecureTrack) +
                     "; DDS Security: enclave /gw/viewer (CN=/gw/viewer"),
            std::string::npos)
      << out;
  // Without credentials the same command sees no image of the secured head.
  ChildProcess plain({GW_CLI_PATH, "track", "--source", "dds:/robot1/left/image_raw,/robot1/right/image_raw",
                      "--stereo", "--frames", "5"},
                     dir + "/plain.txt");
  EXPECT_EQ(plain.wait(90), 0) << plain.output();
  EXPECT_NE(plain.output().find("5 frames: lost 5;"), std::string::npos) << plain.output();
  EXPECT_NE(plain.output().find("no stereo pair on rt/robot1/left/image_raw + rt/robot1/right/image_raw"),
            std::string::npos)
      << plain.output();
  EXPECT_NE(plain.output().find("UNAUTHENTICATED link (no keystore given)"), std::string::npos)
      << plain.output();
  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(10), 0) << robot.output();
}

}  // namespace secure_owner_test
