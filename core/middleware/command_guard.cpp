#include "middleware/command_guard.hpp"

#include <cstdio>

#include "middleware/ros_names.hpp"

namespace gw::dds {

const char* toString(GuardState s) {
  switch (s) {
    case GuardState::Idle:
      return "idle";
    case GuardState::Commanded:
      return "commanded";
    case GuardState::Refused:
      return "refused";
    case GuardState::WatchdogStopped:
      return "watchdog stopped";
    case GuardState::ControllerLost:
      return "controller lost";
  }
  return "?";
}

CommandGuard::CommandGuard(VelocityRobot& robot, RobotLimits limits, double watchdog_s)
    : robot_(robot), limits_(limits), watchdog_s_(watchdog_s) {}

CommandResult CommandGuard::commandAt(const VelocityScrew& eV, double now_s) {
  ++received_;
  last_command_s_ = now_s;
  char buf[160] = "";
  if (!eV.allFinite())
    std::snprintf(buf, sizeof buf, "refused: command has a NaN/Inf component: stopped");
  else if (eV.v_mps.norm() > limits_.max_linear_mps)
    std::snprintf(buf, sizeof buf, "refused: |v| = %.4g m/s > limit %.4g m/s: stopped", eV.v_mps.norm(),
                  limits_.max_linear_mps);
  else if (eV.w_radps.norm() > limits_.max_angular_radps)
    std::snprintf(buf, sizeof buf, "refused: |w| = %.4g rad/s > limit %.4g rad/s: stopped", eV.w_radps.norm(),
                  limits_.max_angular_radps);
  if (buf[0]) {
    ++refused_;
    robot_.stop();
    state_ = GuardState::Refused;
    reason_ = buf;
    CommandResult r;
    r.status = CommandStatus::RejectedNonFinite;
    r.requested = eV;
    r.reason = reason_;
    return r;
  }
  state_ = GuardState::Commanded;
  reason_.clear();
  return robot_.command(eV);
}

CommandResult CommandGuard::command(const VelocityScrew& eV) { return commandAt(eV, wallTimeS()); }

void CommandGuard::stop() { robot_.stop(); }

bool CommandGuard::checkWatchdog(double now_s) {
  if (watchdog_s_ <= 0 || state_ != GuardState::Commanded) return false;
  const double age = now_s - last_command_s_;
  if (age <= watchdog_s_) return false;
  robot_.stop();
  state_ = GuardState::WatchdogStopped;
  char buf[128];
  std::snprintf(buf, sizeof buf, "watchdog: no command for %.3f s (timeout %.3f s): stopped", age,
                watchdog_s_);
  reason_ = buf;
  return true;
}

void CommandGuard::stopControllerLost(const std::string& why) {
  robot_.stop();
  state_ = GuardState::ControllerLost;
  reason_ = why;
}

}  // namespace gw::dds
