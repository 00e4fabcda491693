#pragma once
// grasp-cli servo --robot dds: the robot (and its stereo head) in another process
// (grasp-robot or a ROS 2 driver) on DDS; the task here is unchanged except that
// its "robot" actuator and its stereo head are remote (core/middleware).
#include <memory>
#include <optional>
#include <string>

#include "pipeline/engine.hpp"
#include "simulation/scene.hpp"

namespace gw::cli {

struct RemoteOptions {
  std::string ns = "/robot1";  ///< ROS namespace of the robot's topics
  double stale_s = 0.5;        ///< robot state older than this (wall clock) -> stop
  double connect_s = 10;       ///< first frame/pose: wait this long
};

class RemoteServo {
 public:
  virtual ~RemoteServo() = default;
  /// After each engine.step(): why the loop must stop now (stale robot state), or nullopt.
  virtual std::optional<std::string> check() = 0;
  /// Zero velocity to the robot (end of the run, or a stop).
  virtual void stopRobot() = 0;
  /// "x_m y_m z_m yaw_deg" of the last pose the robot published, or "unknown".
  virtual std::string lastPose() const = 0;
  virtual std::string description() const = 0;
};

/// Connects `engine` to the remote robot (source + actuator; calibration from `scene`).
/// UsageError when this grasp-cli was built without Cyclone DDS.
std::unique_ptr<RemoteServo> connectRemoteRobot(Engine& engine, const Scene& scene, const RemoteOptions& opt);

}  // namespace gw::cli
