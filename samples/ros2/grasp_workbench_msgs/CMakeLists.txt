# The ROS 2 message package of Grasp Workbench (build it in a colcon workspace:
# cp -r .../samples/ros2/grasp_workbench_msgs ~/ws/src/ && cd ~/ws && colcon build).
# Not part of the workbench's own build: the workbench speaks these types over DDS directly
# (core/middleware/idl/grasp_workbench_msgs.idl).
cmake_minimum_required(VERSION 3.8)
project(grasp_workbench_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/ImagePoint.msg"
  "msg/GraspPoints.msg"
  "msg/GraspTarget.msg"
  "msg/RobotStatus.msg"
  DEPENDENCIES std_msgs geometry_msgs)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
