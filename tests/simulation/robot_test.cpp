// The simulated robot against closed-form motion for constant screws, plus
// saturation, watchdog, non-finite commands and the actuator component.
#include <gtest/gtest.h>

#include <cmath>

#include "architecture/data_store.hpp"
#include "camera/camera_model.hpp"
#include "simulation/robot.hpp"
#include "simulation/robot_actuator.hpp"
#include "simulation/stereo_renderer.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

RobotLimits unlimited() {
  RobotLimits l;
  l.max_linear_mps = 0;
  l.max_angular_radps = 0;
  l.watchdog_timeout_s = 0;
  l.four_dof = false;
  return l;
}

void run(SimulatedRobot& r, const VelocityScrew& v, double dt, int n) {
  r.command(v);
  for (int i = 0; i < n; ++i) r.step(dt);
}

TEST(Se3Exp, IdentityForZeroScrew) {
  EXPECT_TRUE(se3Exp(VelocityScrew{}, 1.0).isApprox(Eigen::Isometry3d::Identity()));
}

TEST(Se3Exp, BothBranchesMatchTheClosedForm) {
  // Just below (Taylor) and above (trigonometric) the threshold th = 1e-2.
  VelocityScrew a = VelocityScrew::fourDof(0.1, -0.2, 0.05, 0.0);
  a.w_radps = Eigen::Vector3d(0.3, -0.2, 0.5).normalized();
  for (double dt : {1e-6, 0.0099999, 0.0100001, 0.5}) {
    SCOPED_TRACE(dt);
    const Eigen::Isometry3d E = se3Exp(a, dt);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(dt, a.w_radps).toRotationMatrix();
    EXPECT_LT((E.linear() - R).norm(), 1e-15);
    // t = V v dt with V computed in long double.
    const long double th = dt;
    const long double B = (1.0L - std::cos(th)) / (th * th), C = (th - std::sin(th)) / (th * th * th);
    Eigen::Matrix3d U;
    const Eigen::Vector3d u = a.w_radps * dt;
    U << 0, -u.z(), u.y(), u.z(), 0, -u.x(), -u.y(), u.x(), 0;
    const Eigen::Vector3d t =
        (Eigen::Matrix3d::Identity() + static_cast<double>(B) * U + static_cast<double>(C) * U * U) *
        a.v_mps * dt;
    EXPECT_LT((E.translation() - t).norm(), 1e-12 * std::max(1.0, dt));
  }
  const Eigen::Isometry3d tiny = se3Exp(VelocityScrew::fourDof(1, 0, 0, 1e-12), 1.0);
  EXPECT_TRUE(tiny.matrix().allFinite());
  EXPECT_NEAR(tiny.translation().x(), 1.0, 1e-12);
}

TEST(Se3Exp, MatchesFineNumericalIntegration) {
  VelocityScrew s;
  s.v_mps = Eigen::Vector3d(0.05, -0.02, 0.03);
  s.w_radps = Eigen::Vector3d(0.4, -0.7, 1.1);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    // first-order step on a tiny interval
    Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
    const double h = 1.0 / n;
    d.linear() = Eigen::AngleAxisd(s.w_radps.norm() * h, s.w_radps.normalized()).toRotationMatrix();
    d.translation() = s.v_mps * h;
    T = T * d;
  }
  const Eigen::Isometry3d E = se3Exp(s, 1.0);
  EXPECT_LT((E.linear() - T.linear()).norm(), 1e-9);
  EXPECT_LT((E.translation() - T.translation()).norm(), 1e-5);
}

struct ScrewCase {
  const char* name;
  double vx, vy, vz, wz;
  double yaw0;
};

void PrintTo(const ScrewCase& c, std::ostream* os) { *os << c.name; }

class ConstantScrew : public ::testing::TestWithParam<ScrewCase> {};

TEST_P(ConstantScrew, MatchesClosedForm) {
  const ScrewCase k = GetParam();
  SCOPED_TRACE(k.name);
  const Eigen::Isometry3d P0 = poseXyzYaw(0.1, -0.2, 0.05, k.yaw0);
  SimulatedRobot r(P0, unlimited());
  const double dt = 0.04;
  const int n = 100;
  run(r, VelocityScrew::fourDof(k.vx, k.vy, k.vz, k.wz), dt, n);
  const double T = dt * n;
  // Closed form in the initial end-effector frame: planar screw about Z.
  double x, y;
  if (std::abs(k.wz) < 1e-15) {
    x = k.vx * T;
    y = k.vy * T;
  } else {
    const double a = k.wz * T;
    const double omc = 2 * std::sin(a / 2) * std::sin(a / 2);  // 1 - cos(a) without cancellation
    x = (k.vx * std::sin(a) - k.vy * omc) / k.wz;
    y = (k.vx * omc + k.vy * std::sin(a)) / k.wz;
  }
  const Eigen::Vector3d expected = P0 * Eigen::Vector3d(x, y, k.vz * T);
  EXPECT_LT((r.pose().translation() - expected).norm(), 1e-12);
  double dyaw = yawOf(r.pose()) - (k.yaw0 + k.wz * T);
  dyaw = std::atan2(std::sin(dyaw), std::cos(dyaw));
  EXPECT_NEAR(dyaw, 0.0, 1e-12);
  EXPECT_NEAR(r.pose().linear()(2, 2), 1.0, 1e-12);
  EXPECT_NEAR(r.time_s(), T, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Cases, ConstantScrew,
                         ::testing::Values(ScrewCase{"pure translation", 0.05, -0.03, 0.02, 0.0, 0.3},
                                           ScrewCase{"pure rotation about z", 0, 0, 0, 0.5, -1.0},
                                           ScrewCase{"screw motion", 0.04, 0.0, 0.01, 0.8, 0.0},
                                           ScrewCase{"general planar screw", -0.02, 0.03, -0.01, -1.3, 2.0},
                                           ScrewCase{"tiny rotation", 0.05, 0.0, 0.0, 1e-9, 0.0}),
                         [](const auto& info) { return test::testName(info.param.name); });

TEST(SimulatedRobot, SaturationKeepsDirection) {
  RobotLimits l = unlimited();
  l.max_linear_mps = 0.2;
  l.max_angular_radps = 1.0;
  SimulatedRobot r(Eigen::Isometry3d::Identity(), l);
  const CommandResult c = r.command(VelocityScrew::fourDof(0.3, 0.4, 0.0, 0.5));
  EXPECT_EQ(c.status, CommandStatus::Saturated);
  EXPECT_NEAR(c.scale, 0.4, 1e-12);
  EXPECT_NEAR(c.applied.v_mps.norm(), 0.2, 1e-12);
  EXPECT_NEAR(c.applied.w_radps.z(), 0.2, 1e-12);
  EXPECT_NE(c.reason.find("max_linear_mps"), std::string::npos) << c.reason;
  const CommandResult w = r.command(VelocityScrew::fourDof(0.0, 0.0, 0.0, -4.0));
  EXPECT_EQ(w.status, CommandStatus::Saturated);
  EXPECT_NEAR(w.applied.w_radps.z(), -1.0, 1e-12);
  const CommandResult ok = r.command(VelocityScrew::fourDof(0.1, 0, 0, 0.1));
  EXPECT_EQ(ok.status, CommandStatus::Accepted);
  EXPECT_DOUBLE_EQ(ok.scale, 1.0);
}

TEST(SimulatedRobot, FourDofDropsTilts) {
  RobotLimits l = unlimited();
  l.four_dof = true;
  SimulatedRobot r(Eigen::Isometry3d::Identity(), l);
  VelocityScrew s = VelocityScrew::fourDof(0.01, 0, 0, 0.1);
  s.w_radps.x() = 0.3;
  const CommandResult c = r.command(s);
  EXPECT_EQ(c.status, CommandStatus::Reduced);
  EXPECT_EQ(c.applied.w_radps.x(), 0.0);
  r.step(1.0);
  EXPECT_NEAR(r.pose().linear()(2, 2), 1.0, 1e-15);
}

TEST(SimulatedRobot, WatchdogStopsAtTheTimeout) {
  RobotLimits l = unlimited();
  l.watchdog_timeout_s = 0.5;
  SimulatedRobot r(Eigen::Isometry3d::Identity(), l);
  r.command(VelocityScrew::fourDof(0.1, 0, 0, 0));
  r.step(0.3);
  EXPECT_EQ(r.state(), MotionState::Moving);
  r.step(0.3);  // expires 0.2 s into this step
  EXPECT_EQ(r.state(), MotionState::WatchdogStopped);
  EXPECT_NEAR(r.pose().translation().x(), 0.05, 1e-12);
  r.step(1.0);
  EXPECT_NEAR(r.pose().translation().x(), 0.05, 1e-12);
  EXPECT_NE(r.stateReason().find("watchdog"), std::string::npos);
  // A fresh command restarts motion; commands each step keep it alive.
  for (int i = 0; i < 10; ++i) {
    r.command(VelocityScrew::fourDof(0.1, 0, 0, 0));
    r.step(0.3);
  }
  EXPECT_EQ(r.state(), MotionState::Moving);
  EXPECT_NEAR(r.pose().translation().x(), 0.05 + 0.3, 1e-12);
}

TEST(SimulatedRobot, NonFiniteCommandStopsAndSaysWhy) {
  SimulatedRobot r(Eigen::Isometry3d::Identity(), unlimited());
  r.command(VelocityScrew::fourDof(0.1, 0, 0, 0));
  r.step(0.1);
  const CommandResult c = r.command(VelocityScrew::fourDof(std::nan(""), 0, INFINITY, 0));
  EXPECT_EQ(c.status, CommandStatus::RejectedNonFinite);
  EXPECT_TRUE(c.applied.isZero());
  EXPECT_NE(c.reason.find("vx"), std::string::npos);
  EXPECT_NE(c.reason.find("vz"), std::string::npos);
  r.step(1.0);
  EXPECT_NEAR(r.pose().translation().x(), 0.01, 1e-12);
  EXPECT_TRUE(r.pose().matrix().allFinite());
  EXPECT_EQ(r.state(), MotionState::Rejected);
}

TEST(RobotLimits, ParametersRoundTrip) {
  ParameterSet p(RobotLimits::specs());
  p.add(RenderSettings::specs());
  p.set("sim_max_angular_deg_s", 90.0);
  p.set("sim_four_dof", false);
  const RobotLimits l = RobotLimits::fromParameters(p);
  EXPECT_NEAR(l.max_angular_radps, CV_PI / 2, 1e-12);
  EXPECT_FALSE(l.four_dof);
  RenderSettings r;
  r.noise_sigma_gray = 3.5;
  r.fingers.visible = true;
  r.toParameters(p);
  const RenderSettings back = RenderSettings::fromParameters(p);
  EXPECT_DOUBLE_EQ(back.noise_sigma_gray, 3.5);
  EXPECT_TRUE(back.fingers.visible);
  for (const auto& s : p.specs()) EXPECT_EQ(s.group, "simulation") << s.name;
}

TEST(RobotActuator, SendsFreshCommandsOnly) {
  SimulatedRobot robot(Eigen::Isometry3d::Identity(), unlimited());
  RobotActuator act(robot);
  DataStore store;
  Ports ports(store, {{"velocity", "cmd"}}, {});
  act.process(ports);  // nothing yet
  EXPECT_EQ(act.commandsSent(), 0);
  store.put<VelocityScrew>("cmd", VelocityScrew::fourDof(0.02, 0, 0, 0));
  act.process(ports);
  act.process(ports);  // same value: not resent
  EXPECT_EQ(act.commandsSent(), 1);
  EXPECT_NEAR(robot.velocity().v_mps.x(), 0.02, 1e-15);
  EXPECT_EQ(act.lastResult().status, CommandStatus::Accepted);
  act.reset();
  EXPECT_TRUE(robot.velocity().isZero());
}

}  // namespace
}  // namespace gw
