// Port codecs (known round trips and refused messages), ROS 2 names, the command
// guard (refusals and watchdog with given clock values), and the proxies carrying
// each port type from one task's data store to another's through DDS.
#include <gtest/gtest.h>

#include <cmath>

#include "dds_test_env.hpp"
#include "middleware/command_guard.hpp"
#include "middleware/port_proxies.hpp"
#include "middleware/ros_names.hpp"

namespace {

using namespace gw::dds;

TEST(RosNames, TopicsAndDomain) {
  EXPECT_EQ(rosTopic("/robot1/cmd_vel"), "rt/robot1/cmd_vel");
  EXPECT_EQ(rosTopic("left/image_raw"), "rt/left/image_raw");
  for (const char* bad : {"", "/", "/a//b", "/a/", "/a b", "/a-b"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(rosTopic(bad), DdsError);
  }
  setenv("ROS_DOMAIN_ID", "42", 1);
  EXPECT_EQ(rosDomainId(), 42);
  for (const char* bad : {"x", "233", "-1", "4x"}) {
    SCOPED_TRACE(bad);
    setenv("ROS_DOMAIN_ID", bad, 1);
    EXPECT_THROW(rosDomainId(), DdsError);
  }
  unsetenv("ROS_DOMAIN_ID");
  EXPECT_EQ(rosDomainId(), 0);
}

TEST(RosNames, TimeSplitsIntoSecondsAndNanoseconds) {
  auto t = toTime(-0.25);
  EXPECT_EQ(t.sec, -1);
  EXPECT_EQ(t.nanosec, 750000000u);
  t = toTime(3.000000002);
  EXPECT_EQ(t.sec, 3);
  EXPECT_EQ(t.nanosec, 2u);
  EXPECT_DOUBLE_EQ(toSeconds(toTime(1234.5)), 1234.5);
}

TEST(PortCodecs, PoseRoundTripKeepsTheIsometry) {
  const Eigen::Isometry3d wMe = gw::poseXyzYaw(0.1, -0.2, 0.3, 0.7);
  auto h = toMsg(wMe, 2.0, "world");
  EXPECT_STREQ(h.msg.header.frame_id, "world");
  const Eigen::Isometry3d back = fromMsg(h.msg);
  EXPECT_TRUE(back.isApprox(wMe, 1e-12));
}

TEST(PortCodecs, ImagesRoundTripAndBadOnesAreRefused) {
  cv::Mat3b bgr(4, 5, cv::Vec3b(1, 2, 3));
  auto h = toMsg(cv::Mat(bgr), 0, "cam");
  EXPECT_STREQ(h.msg.encoding, "bgr8");
  EXPECT_EQ(h.msg.step, 15u);
  cv::Mat back = fromMsg(h.msg);
  EXPECT_EQ(cv::norm(back, bgr, cv::NORM_INF), 0);
  std::string rgb = "rgb8";
  h.msg.encoding = rgb.data();
  back = fromMsg(h.msg);
  EXPECT_EQ(back.at<cv::Vec3b>(0, 0), cv::Vec3b(3, 2, 1));  // RGB -> BGR
  std::string yuv = "yuv422";
  h.msg.encoding = yuv.data();
  EXPECT_THROW(fromMsg(h.msg), DdsError);
  h.msg.encoding = rgb.data();
  h.msg.data._length = 10;  // fewer than step * height bytes
  EXPECT_THROW(fromMsg(h.msg), DdsError);
  EXPECT_THROW(toMsg(cv::Mat(2, 2, CV_32F), 0, "cam"), DdsError);
}

TEST(PortCodecs, TargetStatusRoundTripsAndUnknownIsRefused) {
  gw::TargetResult t;
  t.status = gw::TargetStatus::Infeasible;
  t.message = "too wide";
  t.target_px[1][0] = {3, 4};
  t.target_P_m[1][0] = {0.1, 0.2, 0.3};
  auto h = toMsg(t, 0, "");
  const gw::TargetResult back = fromMsg(h.msg);
  EXPECT_EQ(back.status, gw::TargetStatus::Infeasible);
  EXPECT_EQ(back.message, "too wide");
  EXPECT_EQ(back.target_px[1][0], cv::Point2d(3, 4));
  EXPECT_EQ(back.target_P_m[1][0], Eigen::Vector3d(0.1, 0.2, 0.3));
  std::string bad = "maybe";
  h.msg.status = bad.data();
  EXPECT_THROW(fromMsg(h.msg), DdsError);
}

TEST(CommandGuard, RefusesNanAndOverLimitAndStopsOnTheWatchdog) {
  gw::SimulatedRobot robot;
  gw::RobotLimits lim;  // 0.2 m/s, 1 rad/s
  CommandGuard guard(robot, lim, 0.5);
  gw::VelocityScrew ok = gw::VelocityScrew::fourDof(0.05, 0, 0, 0);
  guard.commandAt(ok, 10.0);
  EXPECT_EQ(guard.state(), GuardState::Commanded);
  EXPECT_FALSE(robot.velocity().isZero());
  EXPECT_FALSE(guard.checkWatchdog(10.5));  // exactly the timeout: not yet
  EXPECT_TRUE(guard.checkWatchdog(10.6));
  EXPECT_EQ(guard.state(), GuardState::WatchdogStopped);
  EXPECT_NE(guard.reason().find("no command for 0.600 s"), std::string::npos) << guard.reason();
  EXPECT_TRUE(robot.velocity().isZero());

  guard.commandAt(ok, 11.0);
  guard.commandAt(gw::VelocityScrew::fourDof(0.3, 0, 0, 0), 11.1);
  EXPECT_EQ(guard.state(), GuardState::Refused);
  EXPECT_NE(guard.reason().find("|v| = 0.3 m/s > limit 0.2 m/s"), std::string::npos) << guard.reason();
  EXPECT_TRUE(robot.velocity().isZero());
  guard.commandAt(ok, 11.2);
  guard.commandAt(gw::VelocityScrew::fourDof(0, 0, 0, 1.5), 11.3);
  EXPECT_NE(guard.reason().find("|w| = 1.5 rad/s"), std::string::npos) << guard.reason();
  guard.commandAt(ok, 11.4);
  guard.commandAt(gw::VelocityScrew::fourDof(NAN, 0, 0, 0), 11.5);
  EXPECT_NE(guard.reason().find("NaN"), std::string::npos);
  EXPECT_TRUE(robot.velocity().isZero());
  EXPECT_EQ(guard.refused(), 3);
  EXPECT_FALSE(guard.checkWatchdog(100));  // refused: already stopped, nothing more to say
}

/// Two tasks in one process, joined by an OutputProxy and an InputProxy.
TEST(PortProxies, CarryEveryPortTypeFromOneStoreToAnother) {
  gw::test::useLoopbackDomain(gw::test::domain::kCodecsRoundTrip);
  Participant pa(gw::test::domain::kCodecsRoundTrip), pb(gw::test::domain::kCodecsRoundTrip);
  const std::vector<gw::PortSpec> specs{gw::PortSpec::of<gw::VelocityScrew>("velocity", ""),
                                        gw::PortSpec::of<cv::Mat>("image", ""),
                                        gw::PortSpec::of<gw::TrackedGrasp>("grasp", "")};
  std::vector<RemotePort> ports;
  for (const auto& s : specs) ports.push_back({s, "rt/test/" + s.name, "f"});
  OutputProxy out("out", pa, ports, [] { return 5.0; });
  InputProxy in("in", pb, ports);
  gw::DataStore sa, sb;
  std::map<std::string, std::string> keys{{"velocity", "v"}, {"image", "i"}, {"grasp", "g"}};
  gw::Ports pout(sa, keys, {}), pin(sb, {}, keys);
  for (int tries = 0; tries < 500 && (out.matchedReaders(0) == 0 || out.matchedReaders(1) == 0 ||
                                      out.matchedReaders(2) == 0);
       ++tries)
    in.waitForData(0, 0.01);  // discovery
  sa.put<gw::VelocityScrew>("v", gw::VelocityScrew::fourDof(0.01, 0.02, 0.03, 0.04));
  sa.put<cv::Mat>("i", cv::Mat(cv::Mat1b(3, 4, 7)));
  sa.put<gw::TrackedGrasp>(
      "g", gw::TrackedGrasp{true, false, {1, 2}, {3, 4}, gw::FollowStatus::Tracked, "tracked"});
  out.process(pout);
  out.process(pout);  // nothing fresh: nothing sent again
  EXPECT_EQ(out.messagesSent(), 3);
  for (int tries = 0; tries < 100 && in.messagesReceived() < 3; ++tries) {
    in.waitForData(in.messagesReceived() > 0 ? 1 : 0, 0.05);
    in.process(pin);
  }
  ASSERT_EQ(in.messagesReceived(), 3) << in.lastError();
  EXPECT_DOUBLE_EQ(sb.require<gw::VelocityScrew>("v")->w_radps.z(), 0.04);
  EXPECT_EQ(sb.require<cv::Mat>("i")->at<unsigned char>(2, 3), 7);
  EXPECT_EQ(sb.require<gw::TrackedGrasp>("g")->status, "tracked");
  EXPECT_EQ(sb.require<gw::TrackedGrasp>("g")->p2_px, cv::Point2d(3, 4));
  EXPECT_EQ(sb.require<gw::TrackedGrasp>("g")->state, gw::FollowStatus::Tracked);
}

TEST(PortProxies, APortTypeWithoutCodecIsAnErrorNamingThePort) {
  gw::test::useLoopbackDomain(gw::test::domain::kCodecsImages);
  Participant p(gw::test::domain::kCodecsImages);
  try {
    OutputProxy out("out", p, {{gw::PortSpec::of<double>("gain", ""), "rt/gain", ""}});
    FAIL() << "no error";
  } catch (const DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("'gain'"), std::string::npos) << e.what();
  }
}

}  // namespace
