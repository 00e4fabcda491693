// The controller's staleness clock (core/middleware/remote_robot.hpp), in one process:
// a pose written on rt/robot1/pose, commands through the remote actuator, and poll()
// given clock values. The robot's state ages from the later of its last pose and the
// first command sent after it, so the controller's own time to answer (a grasp search
// on a loaded machine, with a lockstep robot waiting for it) is not counted as the
// robot's delay, while a robot that does not answer a command is still stale.
#include <gtest/gtest.h>

#include "architecture/data_store.hpp"
#include "dds_test_env.hpp"
#include "middleware/port_codecs.hpp"
#include "middleware/remote_robot.hpp"

namespace {

using namespace gw::dds;

/// One test's robot and pose writer on a DDS domain of its own (CTest runs the tests of
/// this file in parallel processes: on a shared domain one test's pose reached another).
struct Rig {
  static std::shared_ptr<Participant> participant(int domain) {
    gw::test::useLoopbackDomain(domain);  // the loopback configuration first
    return std::make_shared<Participant>(domain);
  }
  explicit Rig(int domain) : p(participant(domain)) {}
  std::shared_ptr<Participant> p;
  RemoteRobot robot{p, "/robot1", 0.5};
  Writer pose{*p, &geometry_msgs_msg_dds__PoseStamped__desc, "rt/robot1/pose", QosProfile::Commands};
  std::unique_ptr<gw::Actuator> actuator = robot.makeActuator([] { return 1.0; }, 0.0);
  gw::DataStore store;
  gw::Ports ports{store, {{"velocity", "v"}}, {}};

  /// Writes a pose and waits (bounded) until poll() at `now_s` has taken it.
  bool posePolledAt(double now_s) {
    const double before = robot.lastPoseWallS();
    auto h = toMsg(Eigen::Isometry3d::Identity(), 1.0, "world");
    for (int i = 0; i < 500 && pose.matchedReaders() == 0; ++i)  // discovery, then one pose
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    pose.write(&h.msg);
    for (int i = 0; i < 500 && robot.lastPoseWallS() == before; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      robot.poll(now_s);
    }
    return robot.lastPoseWallS() == now_s;
  }
  void command() {
    store.put<gw::VelocityScrew>("v", gw::VelocityScrew::fourDof(0.01, 0, 0, 0));
    actuator->process(ports);
  }
};

TEST(Staleness, ThePoseAgesFromItsArrivalWhenNothingWasCommanded) {
  Rig r(gw::test::domain::kStalenessFresh);
  const double t0_s = wallTimeS();
  ASSERT_TRUE(r.posePolledAt(t0_s));
  EXPECT_FALSE(r.robot.poll(t0_s + 0.4));
  const auto why = r.robot.poll(t0_s + 0.6);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("no new pose on rt/robot1/pose"), std::string::npos) << *why;
}

TEST(Staleness, TheControllersTimeToAnswerIsNotTheRobotsDelay) {
  Rig r(gw::test::domain::kStalenessStale);
  const double t0_s = wallTimeS() - 2.0;  // the pose was taken 2 s ago (a slow grasp search)
  ASSERT_TRUE(r.posePolledAt(t0_s));
  r.command();  // the answer, now
  const double answered_s = wallTimeS();
  EXPECT_FALSE(r.robot.poll(answered_s + 0.4)) << "the robot has had 0.4 s to answer";
  r.command();  // later commands do not restart the clock
  EXPECT_TRUE(r.robot.poll(answered_s + 0.6)) << "no pose 0.6 s after it was commanded";
}

TEST(Staleness, ANewPoseRestartsTheClockFromItsArrival) {
  Rig r(gw::test::domain::kStalenessRecovers);
  const double t0_s = wallTimeS();
  ASSERT_TRUE(r.posePolledAt(t0_s));
  r.command();
  ASSERT_TRUE(r.posePolledAt(t0_s + 5.0));  // answered by a new pose, taken at t0 + 5 s
  EXPECT_FALSE(r.robot.poll(t0_s + 5.4));
  EXPECT_TRUE(r.robot.poll(t0_s + 5.6)) << "the command before the pose no longer counts";
}

// Before the first pose the clock starts at construction, but the controller's first
// answer restarts it too: a slow first frame (grasp search under load) is not the robot's
// delay. Failed before (CTest on a loaded machine: "no pose yet ... for 1.377 s").
TEST(Staleness, BeforeTheFirstPoseTheFirstCommandStartsTheClock) {
  Rig r(gw::test::domain::kStalenessNever);
  std::this_thread::sleep_for(std::chrono::milliseconds(700));  // the first frame's work
  r.command();
  const double answered_s = wallTimeS();
  EXPECT_FALSE(r.robot.poll(answered_s + 0.4)) << "the robot has had 0.4 s to answer";
  const auto why = r.robot.poll(answered_s + 0.6);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("no pose yet on rt/robot1/pose"), std::string::npos) << *why;
}

}  // namespace
