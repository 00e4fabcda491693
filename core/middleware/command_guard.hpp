#pragma once
// Safety of a robot commanded over the network:
// a VelocityRobot decorator that
//  - refuses a command with a NaN/Inf component or with |v| > max_linear_mps or
//    |w| > max_angular_radps (no scaling: a remote controller asking for more than
//    the limits is wrong) -- the robot stops (zero velocity);
//  - stops the robot when no command arrived for watchdog_s of wall-clock time
//    (as ros2_control's command timeout): checkWatchdog(now_s).
// Every stop keeps its reason (reason()).
#include <string>

#include "simulation/robot.hpp"

namespace gw::dds {

enum class GuardState { Idle, Commanded, Refused, WatchdogStopped, ControllerLost };
const char* toString(GuardState s);

class CommandGuard : public VelocityRobot {
 public:
  /// `robot` must outlive the guard. Limits: those of RobotLimits (m/s, rad/s).
  CommandGuard(VelocityRobot& robot, RobotLimits limits, double watchdog_s);

  /// `eV` stamped with wall time `now_s` (seconds, any epoch used consistently).
  CommandResult commandAt(const VelocityScrew& eV, double now_s);
  CommandResult command(const VelocityScrew& eV) override;  ///< commandAt(eV, wall clock)
  void stop() override;
  Eigen::Isometry3d pose() const override { return robot_.pose(); }
  double time_s() const override { return robot_.time_s(); }

  /// Stops the robot (once) when the last command is older than watchdog_s; true if it stopped now.
  bool checkWatchdog(double now_s);
  /// Stops the robot because its controller is gone (command_lease.hpp); `why` is the reason.
  void stopControllerLost(const std::string& why);

  GuardState state() const { return state_; }
  const std::string& reason() const { return reason_; }
  int received() const { return received_; }
  int refused() const { return refused_; }

 private:
  VelocityRobot& robot_;
  RobotLimits limits_;
  double watchdog_s_;
  double last_command_s_ = 0;
  GuardState state_ = GuardState::Idle;
  std::string reason_ = "no command yet";
  int received_ = 0, refused_ = 0;
};

}  // namespace gw::dds
