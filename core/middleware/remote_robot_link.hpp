#pragma once
// A task whose robot and stereo head are in another process (grasp-robot, or a ROS 2
// driver with the topics of robot_topics.hpp): what grasp-cli servo --robot dds and
// the workbench's "Robot: DDS" choice share. connect() declares the robot remote
// (Engine::setRobotActuator) and sets the engine's source to the robot's two image
// topics; the rest of the task is unchanged (thesis 3.1.2, fig. 3.4).
//
// Safety: after each Engine::step() the caller asks check(). Once the robot was seen
// (a stereo pair or a pose), its state (<ns>/pose) older than stale_s of wall-clock time
// is stale: check() says why, the link stops the robot (a zero TwistStamped) and from
// then on its actuator sends nothing but zero velocity -- the controller is stopped.
// One controller at a time (command_lease.hpp): when the robot's status names another
// controller for refused_after_s while this one commands, check() says who holds it and
// the link stops (Refused).
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "camera/camera_model.hpp"
#include "middleware/dds_security.hpp"
#include "pipeline/engine.hpp"
#include "simulation/robot.hpp"

namespace gw::dds {

class Participant;
class RemoteRobot;
class DdsFrameSource;

struct RemoteRobotOptions {
  std::string ns = "/robot1";  ///< ROS namespace of the robot's topics
  double stale_s = 0.5;        ///< robot state older than this (wall clock, s) -> stop
  double connect_s = 10;       ///< nothing received for this long (s) -> NoRobot; <= 0: wait for ever
  double frame_wait_s = -1;    ///< before connection, a step waits this long for images; < 0: connect_s
  int domain = -1;             ///< DDS domain; -1: ROS_DOMAIN_ID (default 0)
  SecurityOptions security;    ///< DDS Security (no keystore: unauthenticated, loopback)
  double refused_after_s = 1;  ///< another controller holds the robot this long -> Refused
};

enum class LinkState {
  Waiting,    ///< nothing received yet (within connect_s)
  Connected,  ///< the robot's state is fresh
  Stale,      ///< it was connected, its state is now older than stale_s: stopped
  NoRobot,    ///< nothing received within connect_s: stopped
  Refused,    ///< another controller holds the robot (its status says who): stopped
};
const char* toString(LinkState s);

struct LinkStatus {
  LinkState state = LinkState::Waiting;
  double state_age_s = -1;               ///< wall-clock age of the last pose (s), -1 before the first
  std::string reason;                    ///< why it is stopped (Stale, NoRobot), else empty
  std::optional<Eigen::Isometry3d> wMe;  ///< last pose the robot published (world frame)
  std::string robot_state;               ///< the robot's own status ("moving", "watchdog: ...")
  VelocityScrew last_command;            ///< last velocity written on <ns>/cmd_vel (e frame)
  long frames = 0;                       ///< stereo pairs received
};

class RemoteRobotLink {
 public:
  /// Connects `engine`: calibration `calib` (the robot's head), source = the robot's image
  /// topics, robot actuator = <ns>/cmd_vel. Throws DdsError (bad namespace or domain).
  RemoteRobotLink(Engine& engine, const StereoCalibration& calib, const RemoteRobotOptions& opt);
  ~RemoteRobotLink();

  /// Polls the robot's pose and status; the reason the loop must stop now (stale state,
  /// no robot within connect_s), or nullopt. On the first stop: zero velocity sent.
  std::optional<std::string> check();
  /// The state after the last check().
  LinkStatus status() const;
  /// Zero velocity to the robot (end of a run, or a stop).
  void stopRobot();
  /// "robot /robot1 over DDS (domain 0, <configuration>; <security>)".
  std::string description() const;
  /// The DDS Security in use (LinkSecurity::description() says it in words).
  const LinkSecurity& security() const { return security_; }
  const RemoteRobotOptions& options() const { return opt_; }

  class Gate;  ///< what the link shares with the robot actuator in the engine's task (internal)

 private:
  /// True (reason_ set) once the robot's status named another controller for refused_after_s.
  bool heldByAnother(double now_s);
  RemoteRobotOptions opt_;
  double start_s_;
  std::string config_;
  LinkSecurity security_;
  std::shared_ptr<Participant> participant_;
  std::unique_ptr<RemoteRobot> robot_;
  DdsFrameSource* source_ = nullptr;  // owned by the engine
  std::shared_ptr<Gate> gate_;        // shared with the robot actuator in the engine's task
  LinkState state_ = LinkState::Waiting;
  std::string reason_;
  double other_holder_since_s_ = -1;  ///< wall time another controller was first seen holding it
};

}  // namespace gw::dds
