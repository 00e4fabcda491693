#pragma once
// The controller's side of a robot in another process (grasp-robot, or a ROS 2
// driver with the topics of robot_topics.hpp). The task is built as usual; only
// the "robot" actuator is declared remote: makeActuator() gives the communications
// wrapper with RobotActuator's input port "velocity" (an OutputProxy writing
// <ns>/cmd_vel), so the rest of the task does not change.
//
// Safety: poll() says why the robot's state is stale -- no <ns>/pose for more than
// stale_s of wall-clock time (robot process gone, network cut) -- and the controller
// must then stop (stopRobot() sends a zero TwistStamped, in case the robot still listens).
// The age counts from the later of the last pose and the first command sent after it:
// the controller's own time to answer a pose is not the robot's delay (a lockstep robot,
// grasp-robot --lockstep, publishes nothing until it is answered).
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "architecture/component.hpp"
#include "middleware/dds_entity.hpp"
#include "middleware/robot_topics.hpp"

namespace gw::dds {

class RemoteRobot {
 public:
  RemoteRobot(std::shared_ptr<Participant> p, const std::string& ns, double stale_s = 0.5);

  /// The "robot" actuator: an OutputProxy with input "velocity" on <ns>/cmd_vel, each
  /// message stamped by `stamp_s` (the controller gives the time of the frame it answers).
  /// Each command written is noted (the staleness clock, above). The first one waits at
  /// most `match_wait_s` for the robot's subscriber (discovery), so that it is not lost.
  std::unique_ptr<Actuator> makeActuator(std::function<double()> stamp_s, double match_wait_s = 2.0);

  /// Takes the pose and status received; returns the reason when the state is stale at
  /// wall time `now_s` (seconds, wallTimeS()), std::nullopt when fresh. The age counts
  /// from the later of the last pose (before the first one: construction) and the first
  /// command written after it.
  std::optional<std::string> poll(double now_s);
  /// Sends a zero velocity.
  void stopRobot();

  const std::optional<Eigen::Isometry3d>& pose() const { return pose_; }
  double poseStampS() const { return pose_stamp_s_; }  ///< header.stamp of the last pose
  /// Wall time (s, wallTimeS()) the last pose was taken by poll(); -1 before the first.
  double lastPoseWallS() const { return last_pose_wall_s_; }
  const std::string& robotState() const { return state_; }
  const std::string& robotReason() const { return reason_; }
  /// Who holds the robot's cmd_vel, from its last status ("" when free).
  const std::string& robotController() const { return controller_; }
  /// This controller's identity as the robot sees it (Participant::identity()).
  const std::string& identity() const { return participant_->identity(); }
  const RobotTopics& topics() const { return topics_; }

 private:
  std::shared_ptr<Participant> participant_;
  RobotTopics topics_;
  double stale_s_;
  Reader pose_reader_, status_reader_;
  Writer stop_writer_;
  double created_s_, last_pose_wall_s_ = -1;
  /// Wall time of the first command written since the last pose, -1 if none (the actuator
  /// may write from another thread than poll()'s).
  std::shared_ptr<std::atomic<double>> answered_wall_s_ = std::make_shared<std::atomic<double>>(-1);
  std::optional<Eigen::Isometry3d> pose_;
  double pose_stamp_s_ = 0;
  std::string state_, reason_, controller_;
};

}  // namespace gw::dds
