#pragma once
// The velocity-controlled robot of thesis 6.6: its input is a velocity
// screw expressed in the end-effector (gripper) frame e; four d.o.f. are used by
// the thesis (Vx, Vy, Vz, wz), six are supported.
//
// Frames: w world, e end-effector. The pose is wMe (P_w = wMe * P_e).
// A constant screw xi = (v, w) held for dt moves the end-effector by the SE(3)
// exponential in its own frame:   wMe(t + dt) = wMe(t) * exp(dt [xi]).
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "architecture/port.hpp"
#include "common/enum_table.hpp"
#include "common/parameters.hpp"

namespace gw {

/// A velocity screw in the end-effector frame: linear velocity (m/s) and angular velocity (rad/s).
struct VelocityScrew {
  Eigen::Vector3d v_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_radps = Eigen::Vector3d::Zero();

  /// The 4-d.o.f. screw of the thesis (6.3.3): (Vx, Vy, Vz, wz).
  static VelocityScrew fourDof(double vx_mps, double vy_mps, double vz_mps, double wz_radps);
  bool allFinite() const { return v_mps.allFinite() && w_radps.allFinite(); }
  bool isZero() const { return v_mps.isZero(0) && w_radps.isZero(0); }
};

/// The port a robot actuator reads its command from (thesis fig. 3.5, 6.6), and the
/// actuator's name in a task (the simulated robot's, or a remote robot's over DDS).
inline constexpr Port<VelocityScrew> kVelocityPort{"velocity"};
inline constexpr std::string_view kRobotActuatorName = "robot";

/// exp(dt [xi]) in SE(3): R = exp(dt [w]x) (Rodrigues), t = V(dt w) dt v with
/// V = I + (1-cos th)/th^2 [u]x + (th - sin th)/th^3 [u]x^2, u = dt w, th = |u|.
/// Taylor series below th = 1e-2 (small-angle safe, exact to double precision).
Eigen::Isometry3d se3Exp(const VelocityScrew& xi, double dt_s);

struct RobotLimits {
  double max_linear_mps = 0.2;      ///< |v| limit; larger screws are scaled down (direction kept)
  double max_angular_radps = 1.0;   ///< |w| limit
  double watchdog_timeout_s = 0.5;  ///< no new command for this long -> stop (<= 0: disabled)
  bool four_dof = true;             ///< ignore wx, wy (the thesis's 4 d.o.f., 6.3.3)

  /// Parameters (group "simulation"): sim_max_linear_mps, sim_max_angular_deg_s,
  /// sim_watchdog_timeout_s, sim_four_dof.
  /// The field table (common/param_table.hpp) behind specs(), fromParameters() and toParameters().
  static const ParamTable<RobotLimits>& table();
  static std::vector<ParamSpec> specs();
  static RobotLimits fromParameters(const ParameterSet& p);  ///< names absent from `p` keep their default
  void toParameters(ParameterSet& p) const;                  ///< `p` must hold specs()
};

enum class CommandStatus {
  Accepted,          ///< applied as given
  Saturated,         ///< scaled down to the limits (see scale)
  Reduced,           ///< wx/wy dropped in 4-d.o.f. mode (possibly also saturated)
  RejectedNonFinite  ///< NaN/Inf component: the robot stops (zero velocity)
};
inline constexpr auto kCommandStatusTable = makeEnumTable<CommandStatus>(
    "command status", {{CommandStatus::Accepted, "accepted"},
                       {CommandStatus::Saturated, "saturated"},
                       {CommandStatus::Reduced, "reduced"},
                       {CommandStatus::RejectedNonFinite, "rejected (non-finite)"}});
constexpr const auto& enumTable(CommandStatus) { return kCommandStatusTable; }
inline const char* toString(CommandStatus s) { return enumName(s); }

/// What the robot did with a command. Keeps the reason (team rule: results keep their reasons).
struct CommandResult {
  CommandStatus status = CommandStatus::Accepted;
  VelocityScrew requested;
  VelocityScrew applied;
  double scale = 1.0;  ///< saturation factor applied to the whole screw (1 = none)
  std::string reason;  ///< e.g. "|v| = 0.5 m/s > max_linear_mps 0.2: scaled by 0.4"
};

/// Why the robot is (not) moving.
enum class MotionState { Moving, Stopped, WatchdogStopped, Rejected };
inline constexpr auto kMotionStateTable =
    makeEnumTable<MotionState>("motion state", {{MotionState::Moving, "moving"},
                                                {MotionState::Stopped, "stopped"},
                                                {MotionState::WatchdogStopped, "stopped by watchdog"},
                                                {MotionState::Rejected, "stopped (command rejected)"}});
constexpr const auto& enumTable(MotionState) { return kMotionStateTable; }
inline const char* toString(MotionState s) { return enumName(s); }

/// Interface of a velocity-controlled robot (the "robot" actuator of fig. 3.5).
/// A real robot driver implements the same interface.
class VelocityRobot {
 public:
  virtual ~VelocityRobot() = default;
  /// Sets the velocity to hold until the next command (or the watchdog).
  virtual CommandResult command(const VelocityScrew& eV) = 0;
  /// Zero velocity.
  virtual void stop() = 0;
  /// Current pose wMe (ground truth for the simulated robot).
  virtual Eigen::Isometry3d pose() const = 0;
  virtual double time_s() const = 0;
};

/// Integrates the commanded screw exactly (se3Exp); time advances only by step().
class SimulatedRobot : public VelocityRobot {
 public:
  explicit SimulatedRobot(const Eigen::Isometry3d& wMe0 = Eigen::Isometry3d::Identity(),
                          RobotLimits limits = {});

  CommandResult command(const VelocityScrew& eV) override;
  void stop() override;
  Eigen::Isometry3d pose() const override { return wMe_; }
  double time_s() const override { return time_s_; }

  /// Advances time by dt_s, moving with the current velocity; if the watchdog
  /// expires inside the step, moves only up to the expiry and stops there.
  void step(double dt_s);
  /// Back to `wMe0`, time 0, stopped.
  void reset(const Eigen::Isometry3d& wMe0);

  const VelocityScrew& velocity() const { return current_; }  ///< applied velocity now
  MotionState state() const { return state_; }
  const std::string& stateReason() const { return state_reason_; }
  const CommandResult& lastCommand() const { return last_; }
  const RobotLimits& limits() const { return limits_; }
  void setLimits(const RobotLimits& l) { limits_ = l; }

 private:
  Eigen::Isometry3d wMe_;
  RobotLimits limits_;
  VelocityScrew current_;
  CommandResult last_;
  double time_s_ = 0.0;
  double last_command_s_ = 0.0;
  MotionState state_ = MotionState::Stopped;
  std::string state_reason_ = "no command yet";
};

}  // namespace gw
