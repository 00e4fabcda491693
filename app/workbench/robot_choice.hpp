#pragma once
// The workbench's "Robot" choice: the simulated robot in this process, or a robot and
// stereo head in another process over DDS (grasp-robot or a ROS 2 driver; the shared
// glue is core/middleware/remote_robot_link.hpp). Saved in session files as
//   "robot": {"kind": "in-process" | "dds", "namespace": "/robot1", "stale_s": 0.5, "domain": -1,
//             "security": {"keystore": DIR, "enclave": "/grasp_workbench/controller",
//                          "mode": "enforce" | "permissive"}}   (only with a keystore)
// and the connection state the status bar shows (RobotLinkInfo, statusText()).
// The security is DDS Security with an enclave of an SROS2-layout keystore
// (docs/security.md); without a keystore, ROS 2's ROS_SECURITY_* variables decide.
#include <QMetaType>
#include <QString>
#include <array>
#include <nlohmann/json.hpp>

namespace gw::app {

struct RobotChoice {
  bool dds = false;        ///< false: in-process simulated robot
  QString ns = "/robot1";  ///< ROS namespace of the robot's topics
  double stale_s = 0.5;    ///< robot state older than this (wall clock, s) -> stop
  int domain = -1;         ///< DDS domain 0..232; -1: ROS_DOMAIN_ID (default 0)
  /// Keystore folder (SROS2 layout, `grasp-cli keystore create`); empty: ROS_SECURITY_*
  /// variables, and without them an unauthenticated, loopback-only link.
  QString keystore;
  QString enclave;  ///< enclave path in the keystore ("/grasp_workbench/controller")
  /// Invalid credentials: enforce refuses to connect and names the file; permissive
  /// connects unauthenticated and says why (ROS_SECURITY_STRATEGY's two values).
  bool permissive = false;

  nlohmann::json toJson() const;
  /// Throws gw::InputError("session", ...) naming the bad field (kind, namespace, stale_s 0.01..60
  /// s, domain -1..232, security: a keystore needs an enclave that is a ROS name, mode enforce
  /// or permissive).
  static RobotChoice fromJson(const nlohmann::json& j);
  bool operator==(const RobotChoice&) const = default;
};

/// True when this build has Cyclone DDS (the DDS choice can be made).
bool ddsAvailable();
/// Why the DDS choice is disabled ("built without Cyclone DDS ..."), empty when available.
QString ddsUnavailableReason();

/// The remote robot as the engine's thread last saw it (core's LinkStatus, plus InProcess/NotUsed).
struct RobotLinkInfo {
  enum class State { InProcess, NotUsed, Waiting, Connected, Stale, NoRobot, Failed };
  State state = State::InProcess;
  double state_age_s = -1;  ///< wall-clock age of the robot's last pose (s), -1 before the first
  QString reason;           ///< why it is stopped (Stale, NoRobot, Failed)
  bool has_pose = false;
  std::array<double, 4> pose_xyz_yaw{};  ///< last published wMe: x, y, z (m), yaw (deg)
  QString robot_state;                   ///< the robot's own status ("moving", "stopped: watchdog ...")
  std::array<double, 6> last_command{};  ///< last velocity sent: vx vy vz (m/s), wx wy wz (rad/s)
  long frames = 0;                       ///< stereo pairs received from the robot's head
  QString description;                   ///< "robot /robot1 over DDS (domain 0, ...)"
  /// "secured as CN=/grasp_workbench/controller" or "UNAUTHENTICATED" (empty in-process).
  QString security;

  /// True once the controller is stopped for good (Stale, NoRobot, Failed).
  bool stopped() const { return state == State::Stale || state == State::NoRobot || state == State::Failed; }
};

/// "Robot: in-process (simulated)", "Robot: DDS /robot1 — connected (state 12 ms old)",
/// "Robot: DDS /robot1 — waiting for grasp-robot", "Robot: DDS /robot1 — stale: no state for
/// 0.6 s — robot stopped", ...; the link's security follows after " · " once known.
QString statusText(const RobotChoice& choice, const RobotLinkInfo& info);

}  // namespace gw::app

Q_DECLARE_METATYPE(gw::app::RobotChoice)
Q_DECLARE_METATYPE(gw::app::RobotLinkInfo)
