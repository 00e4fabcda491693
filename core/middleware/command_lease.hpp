#pragma once
// One controller at a time: the robot grants <ns>/cmd_vel to one controller -- one DDS
// participant, whatever its writers -- (a lease) and drops the commands of every other
// one until the lease is freed. DDS's OWNERSHIP
// EXCLUSIVE would pick the strongest writer, not the first, and a ROS 2 controller
// (shared ownership, rclcpp's default) would no longer match the robot; the lease keeps
// the topic's QoS as ROS 2 has it.
//  - The first command received while the lease is free grants it to its participant.
//  - The lease is freed when the robot stops for want of commands (the watchdog) or when
//    no writer of the holder is matched any more (its process ended, liveliness lost);
//    the robot then stops (RobotServer) and the next controller may take it.
// Identities are what the writers declare (Participant::identity(): with DDS Security,
// the subject of a certificate the permissions allow to publish cmd_vel).
#include <string>

namespace gw::dds {

class CommandLease {
 public:
  /// A command from participant `key` (its GUID) declaring identity `who`: true when
  /// that participant holds the lease (granted now when it was free; an empty key never).
  bool admit(const std::string& key, const std::string& who);
  /// Frees the lease; `why` is kept (lastRelease()).
  void release(const std::string& why);

  bool held() const { return !key_.empty(); }
  const std::string& key() const { return key_; }
  const std::string& holder() const { return holder_; }             ///< "" when free
  int refused() const { return refused_; }                          ///< commands dropped (another holder)
  const std::string& lastRefused() const { return last_refused_; }  ///< identity of the last one
  const std::string& lastRelease() const { return last_release_; }

 private:
  std::string key_;
  std::string holder_, last_refused_, last_release_;
  int refused_ = 0;
};

}  // namespace gw::dds
