#pragma once
// Port codecs: each port type of the task <-> a ROS 2 message (the wire types of
// the communications wrapper, thesis fig. 3.4).
//
//   VelocityScrew (e frame, m/s, rad/s) <-> geometry_msgs/TwistStamped (linear, angular)
//   Eigen::Isometry3d wMe               <-> geometry_msgs/PoseStamped (position m, unit quaternion)
//   cv::Mat 8UC1 / 8UC3 (BGR)           <-> sensor_msgs/Image mono8 / bgr8 (rgb8 read as well)
//   TrackedGrasp (grasp points, px)     <-> grasp_workbench_msgs/GraspPoints
//   TargetResult (target grasp points)  <-> grasp_workbench_msgs/GraspTarget
//
// A message built by toMsg() points into its holder (strings, pixel buffer): keep
// the holder alive until the message is written. fromMsg() copies.
#include <memory>
#include <string>
#include <typeindex>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "architecture/data_store.hpp"
#include "geometry_msgs.h"
#include "grasp_workbench_msgs.h"
#include "middleware/dds_entity.hpp"
#include "pipeline/grasp_following.hpp"
#include "sensor_msgs.h"
#include "simulation/robot.hpp"
#include "target/target_generator.hpp"

namespace gw::dds {

using TwistStampedMsg = geometry_msgs_msg_dds__TwistStamped_;
using PoseStampedMsg = geometry_msgs_msg_dds__PoseStamped_;
using ImageMsg = sensor_msgs_msg_dds__Image_;
using GraspPointsMsg = grasp_workbench_msgs_msg_dds__GraspPoints_;
using GraspTargetMsg = grasp_workbench_msgs_msg_dds__GraspTarget_;
using RobotStatusMsg = grasp_workbench_msgs_msg_dds__RobotStatus_;

/// A message with the storage it points into.
template <class Msg>
struct Holder {
  Msg msg{};
  std::string frame_id, text1, text2;
  cv::Mat pixels;
};

Holder<TwistStampedMsg> toMsg(const VelocityScrew& eV, double stamp_s, const std::string& frame_id);
VelocityScrew fromMsg(const TwistStampedMsg& m);

Holder<PoseStampedMsg> toMsg(const Eigen::Isometry3d& wMe, double stamp_s, const std::string& frame_id);
Eigen::Isometry3d fromMsg(const PoseStampedMsg& m);

/// 8UC1 -> mono8, 8UC3 -> bgr8 (OpenCV order); other types: DdsError.
Holder<ImageMsg> toMsg(const cv::Mat& image, double stamp_s, const std::string& frame_id);
/// mono8 -> 8UC1; bgr8 / rgb8 -> 8UC3 BGR. DdsError naming the problem for another
/// encoding, a step below width * channels, or fewer than step * height bytes.
cv::Mat fromMsg(const ImageMsg& m);

Holder<GraspPointsMsg> toMsg(const TrackedGrasp& g, double stamp_s, const std::string& frame_id);
/// DdsError for an unknown state name.
TrackedGrasp fromMsg(const GraspPointsMsg& m);

/// Status as toString(TargetStatus); target_px / target_m in the order
/// [left p1, left p2, right p1, right p2].
Holder<GraspTargetMsg> toMsg(const TargetResult& t, double stamp_s, const std::string& frame_id);
/// DdsError for an unknown status string.
TargetResult fromMsg(const GraspTargetMsg& m);

/// The codec of one port type, for the proxies (port_proxies.hpp).
class PortCodec {
 public:
  virtual ~PortCodec() = default;
  virtual const dds_topic_descriptor_t* descriptor() const = 0;
  /// The ROS 2 profile a port of this type uses (images: SensorData, else Commands).
  virtual QosProfile qos() const = 0;
  /// Writes store[key] (of the codec's type) on `w`, stamped `stamp_s`.
  virtual void write(Writer& w, const DataStore& store, const std::string& key, double stamp_s,
                     const std::string& frame_id) const = 0;
  /// Decodes `sample` and puts it into store[key].
  virtual void put(const void* sample, DataStore& store, const std::string& key) const = 0;
};

/// The codec for a port type; nullptr when the type has none.
const PortCodec* codecFor(std::type_index type);

}  // namespace gw::dds
