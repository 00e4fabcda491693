#pragma once
// The "robot" actuator of fig. 3.5 / 6.6 as an architecture component: it
// reads a velocity screw (end-effector frame) from its input port and sends it
// to a VelocityRobot (the simulated one or a driver). The outcome of the last
// command (accepted / saturated / rejected, with its reason) is kept.
#include "architecture/component.hpp"
#include "simulation/robot.hpp"

namespace gw {

class RobotActuator : public Actuator {
 public:
  /// `robot` must outlive the actuator.
  explicit RobotActuator(VelocityRobot& robot, std::string name = std::string(kRobotActuatorName));

  /// Input "velocity": VelocityScrew in the end-effector frame (m/s, rad/s).
  /// When the port holds no fresh value the actuator sends nothing (the robot's
  /// watchdog then stops it).
  std::vector<PortSpec> inputs() const override;
  void process(Ports& ports) override;
  void reset() override;

  /// While muted the actuator consumes its input without commanding the robot
  /// (the Engine re-running a past frame must not move the live robot).
  void setMuted(bool muted) { muted_ = muted; }
  bool muted() const { return muted_; }

  const CommandResult& lastResult() const { return last_; }
  int commandsSent() const { return sent_; }

 private:
  VelocityRobot& robot_;
  CommandResult last_;
  std::uint64_t last_stamp_ = 0;
  int sent_ = 0;
  bool muted_ = false;
};

}  // namespace gw
