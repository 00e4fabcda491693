#include "simulation/robot_actuator.hpp"

namespace gw {

RobotActuator::RobotActuator(VelocityRobot& robot, std::string name)
    : Actuator(std::move(name)), robot_(robot) {}

std::vector<PortSpec> RobotActuator::inputs() const {
  return {PortSpec::of(kVelocityPort, "velocity screw in the end-effector frame (m/s, rad/s)", true)};
}

void RobotActuator::process(Ports& ports) {
  std::string key;
  try {
    key = ports.inputKey("velocity");
  } catch (const WiringError&) {
    return;  // optional input not connected
  }
  const std::uint64_t stamp = ports.store().stamp(key);
  if (stamp == 0 || stamp == last_stamp_) return;
  last_stamp_ = stamp;
  if (muted_) return;
  auto v = ports.in(kVelocityPort);
  if (!v) return;
  last_ = robot_.command(*v);
  ++sent_;
}

void RobotActuator::reset() {
  robot_.stop();
  last_ = CommandResult{};
  last_stamp_ = 0;
  sent_ = 0;
}

}  // namespace gw
