#pragma once
// grasp-cli servo --robot dds: the robot (and its stereo head) in another process
// (grasp-robot or a ROS 2 driver) on DDS; the task here is unchanged except that
// its "robot" actuator and its stereo head are remote (core/middleware).
#include <memory>
#include <optional>
#include <string>

#include "pipeline/engine.hpp"

namespace CLI {
class App;
}
#include "simulation/scene.hpp"

namespace gw::cli {

struct RemoteOptions {
  std::string ns = "/robot1";        ///< ROS namespace of the robot's topics
  double stale_s = 0.5;              ///< robot state older than this (wall clock) -> stop
  double connect_s = 10;             ///< first frame/pose: wait this long
  std::string keystore, enclave;     ///< DDS Security (empty keystore: ROS_SECURITY_* or none)
  std::string security = "enforce";  ///< enforce | permissive
};

/// --keystore, --enclave and --security on `app` (servo, track), into `opt`.
void addSecurityOptions(CLI::App& app, RemoteOptions& opt);

class RemoteServo {
 public:
  virtual ~RemoteServo() = default;
  /// After each engine.step(): why the loop must stop now (stale robot state), or nullopt.
  virtual std::optional<std::string> check() = 0;
  /// Zero velocity to the robot (end of the run, or a stop).
  virtual void stopRobot() = 0;
  /// poseText() of the last pose the robot published, or "unknown".
  virtual std::string lastPose() = 0;
  virtual std::string description() const = 0;
};

/// "x y z m, yaw Y deg" of a pose wMe (6 decimals in metres, 4 in degrees).
std::string poseText(const Eigen::Isometry3d& wMe);

/// Connects `engine` to the remote robot (source + actuator; calibration from `scene`).
/// UsageError when this grasp-cli was built without Cyclone DDS.
std::unique_ptr<RemoteServo> connectRemoteRobot(Engine& engine, const Scene& scene, const RemoteOptions& opt);

}  // namespace gw::cli
