#pragma once
// ROS 2 conventions on DDS (rmw_cyclonedds_cpp, ROS 2 Humble..Kilted):
//  - topic "/robot1/cmd_vel" is the DDS topic "rt/robot1/cmd_vel";
//  - the domain is the environment variable ROS_DOMAIN_ID (default 0);
//  - builtin_interfaces/Time = {int32 sec, uint32 nanosec}.
#include <string>

#include "builtin_interfaces.h"

namespace gw::dds {

/// "/robot1/cmd_vel" or "robot1/cmd_vel" -> "rt/robot1/cmd_vel". Throws DdsError for an
/// empty name or one with characters ROS 2 does not allow ([A-Za-z0-9_/] only, no "//").
std::string rosTopic(const std::string& ros_name);

/// ROS_DOMAIN_ID, or 0 when unset. Throws DdsError naming the value when it is not an
/// integer in 0..232.
int rosDomainId();

/// Sets CYCLONEDDS_URI to the shipped loopback-only configuration
/// (samples/cyclonedds-local.xml, compiled in) unless the user set CYCLONEDDS_URI.
/// Returns a description of the configuration in use, for messages.
std::string useLocalConfigUnlessSet();

/// Seconds <-> builtin_interfaces/Time (nanosec in [0, 1e9), rounded to the nanosecond).
builtin_interfaces_msg_dds__Time_ toTime(double t_s);
double toSeconds(const builtin_interfaces_msg_dds__Time_& t);

/// Wall-clock time (system clock, as rclcpp's default clock), seconds since the epoch.
double wallTimeS();

}  // namespace gw::dds
