#pragma once
// The engine thread's side of the "Robot" choice (EngineWorker owns one): opens a scene
// with its robot in another process over DDS (core/middleware/remote_robot_link.hpp) or
// in this process, and polls the remote robot's state. Without Cyclone DDS in the
// build, a DDS choice is refused with the reason (the in-process robot stays).
#include <memory>
#include <optional>

#include "robot_choice.hpp"
#include "source_spec.hpp"

namespace gw {
class Engine;
}

namespace gw::app {

/// The DDS Security a choice's link would use, checked now (OpenSSL, security/credentials.hpp):
/// its description ("DDS Security: enclave /x (CN=/x, valid until ...)" or "UNAUTHENTICATED
/// link: ..."). Throws gw::InputError naming the missing, expired or unsigned file when the
/// choice enforces a keystore's credentials. A choice without a keystore uses ROS 2's
/// ROS_SECURITY_* variables; a build without DDS: empty.
QString checkRobotSecurity(const RobotChoice& c);

class RobotHost {
 public:
  RobotHost();
  ~RobotHost();

  void setChoice(const RobotChoice& c) { choice_ = c; }
  const RobotChoice& choice() const { return choice_; }

  /// Opens `spec` on `engine`: a scene with the DDS choice connects to the remote robot
  /// (its head's images become the source, calibration from the scene file); anything else
  /// opens as usual with no remote robot. Throws gw::InputError / DdsError on failure.
  void open(Engine& engine, const SourceSpec& spec);
  /// A remote robot is connected to the engine's task.
  bool remote() const;
  /// Polls the remote robot (after each step and when idle). `stop_reason` gets the
  /// reason the controller stops now (first time only: the robot was sent zero velocity).
  RobotLinkInfo poll(std::optional<QString>* stop_reason = nullptr);

 private:
  struct Link;
  RobotChoice choice_;
  std::unique_ptr<Link> link_;
  bool stop_reported_ = false;
};

}  // namespace gw::app
