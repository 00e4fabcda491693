// The PortCodec of each port type (port_codecs.hpp): one template over toMsg/fromMsg.
#include <map>

#include "middleware/port_codecs.hpp"

namespace gw::dds {
namespace {

template <class T, class Msg>
class CodecOf : public PortCodec {
 public:
  CodecOf(const dds_topic_descriptor_t* desc, QosProfile qos) : desc_(desc), qos_(qos) {}
  const dds_topic_descriptor_t* descriptor() const override { return desc_; }
  QosProfile qos() const override { return qos_; }
  void write(Writer& w, const DataStore& store, const std::string& key, double stamp_s,
             const std::string& frame_id) const override {
    const auto v = store.require<T>(key);
    auto h = toMsg(*v, stamp_s, frame_id);
    w.write(&h.msg);
  }
  void put(const void* sample, DataStore& store, const std::string& key) const override {
    store.put<T>(key, fromMsg(*static_cast<const Msg*>(sample)));
  }

 private:
  const dds_topic_descriptor_t* desc_;
  QosProfile qos_;
};

}  // namespace

const PortCodec* codecFor(std::type_index type) {
  static const CodecOf<VelocityScrew, TwistStampedMsg> twist(&geometry_msgs_msg_dds__TwistStamped__desc,
                                                             QosProfile::Commands);
  static const CodecOf<Eigen::Isometry3d, PoseStampedMsg> pose(&geometry_msgs_msg_dds__PoseStamped__desc,
                                                               QosProfile::Commands);
  static const CodecOf<cv::Mat, ImageMsg> image(&sensor_msgs_msg_dds__Image__desc, QosProfile::SensorData);
  static const CodecOf<TrackedGrasp, GraspPointsMsg> grasp(&grasp_workbench_msgs_msg_dds__GraspPoints__desc,
                                                           QosProfile::Commands);
  static const CodecOf<TargetResult, GraspTargetMsg> target(&grasp_workbench_msgs_msg_dds__GraspTarget__desc,
                                                            QosProfile::Commands);
  static const std::map<std::type_index, const PortCodec*> table = {{typeid(VelocityScrew), &twist},
                                                                    {typeid(Eigen::Isometry3d), &pose},
                                                                    {typeid(cv::Mat), &image},
                                                                    {typeid(TrackedGrasp), &grasp},
                                                                    {typeid(TargetResult), &target}};
  const auto it = table.find(type);
  return it == table.end() ? nullptr : it->second;
}

}  // namespace gw::dds
