#pragma once
// The ROS 2 topics of a robot with an eye-in-hand stereo head under namespace `ns`
// ("/robot1"), as DDS topic names:
//   <ns>/cmd_vel               geometry_msgs/TwistStamped   controller -> robot (e frame)
//   <ns>/pose                  geometry_msgs/PoseStamped    robot -> controller (wMe, frame "world")
//   <ns>/status                grasp_workbench_msgs/RobotStatus  robot -> controller (state, reason)
//   <ns>/left/image_raw        sensor_msgs/Image            camera -> controller
//   <ns>/right/image_raw       sensor_msgs/Image
#include <string>

#include "middleware/ros_names.hpp"

namespace gw::dds {

struct RobotTopics {
  std::string cmd_vel, pose, status, left_image, right_image;  ///< DDS names ("rt/...")

  static RobotTopics forNamespace(const std::string& ns) {
    std::string base = ns;
    while (!base.empty() && base.back() == '/') base.pop_back();
    return RobotTopics{rosTopic(base + "/cmd_vel"), rosTopic(base + "/pose"), rosTopic(base + "/status"),
                       rosTopic(base + "/left/image_raw"), rosTopic(base + "/right/image_raw")};
  }
};

}  // namespace gw::dds
