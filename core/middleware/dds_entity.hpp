#pragma once
// A small C++ layer over the Cyclone DDS C API (dds/dds.h): every entity is a
// move-only owner that dds_delete()s its handle; errors become DdsError with
// Cyclone's message. Typed access stays with the codecs (port_codecs.hpp).
//
// Participants join the DDS domain `domain` (ROS 2: ROS_DOMAIN_ID, see ros_names.hpp)
// with the configuration of CYCLONEDDS_URI (local_config.hpp sets the loopback one).
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <dds/dds.h>

namespace gw::dds {

class LinkSecurity;

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws DdsError("<what>: <Cyclone error text>") when `rc` is negative; returns `rc`.
dds_return_t check(dds_return_t rc, const std::string& what);

/// ROS 2 QoS profiles (rclcpp):
///  Commands:   reliable, keep-last 10, volatile (rclcpp default QoS; commands and state)
///  SensorData: best-effort, keep-last 5, volatile (camera drivers' images)
enum class QosProfile { Commands, SensorData };

/// Owns one dds_entity_t; deleting it deletes its children too (DDS rule).
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t h) : h_(h) {}
  ~Entity();
  Entity(Entity&& o) noexcept : h_(o.h_) { o.h_ = 0; }
  Entity& operator=(Entity&& o) noexcept;
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  dds_entity_t handle() const { return h_; }

 private:
  dds_entity_t h_ = 0;
};

class Participant {
 public:
  /// Joins DDS domain `domain_id` (0..232; with security 0..230), unauthenticated.
  /// Throws DdsError.
  explicit Participant(int domain_id);
  /// Joins with DDS Security when `sec` is secured (dds_security.hpp); DdsError when
  /// Cyclone refuses the credentials (its log says why).
  Participant(int domain_id, const LinkSecurity& sec);
  dds_entity_t handle() const { return e_.handle(); }
  int domain() const { return domain_; }
  /// What every writer of this participant declares in its USER_DATA ("gw.identity=..."):
  /// the certificate subject when secured, else "unauthenticated (pid N)".
  const std::string& identity() const { return identity_; }

 private:
  Entity e_;
  int domain_;
  std::string identity_;
};

/// A writer of samples of one generated type on topic `topic_name` (e.g. "rt/robot1/cmd_vel").
class Writer {
 public:
  Writer(const Participant& p, const dds_topic_descriptor_t* type, const std::string& topic_name,
         QosProfile qos);
  /// `sample` points at the generated C struct of the writer's type.
  void write(const void* sample);
  /// Number of matched readers right now.
  std::uint32_t matchedReaders() const;
  const std::string& topic() const { return topic_name_; }

 private:
  Entity topic_, writer_;
  std::string topic_name_;
};

class Reader {
 public:
  Reader(const Participant& p, const dds_topic_descriptor_t* type, const std::string& topic_name,
         QosProfile qos);
  /// Takes every received sample (oldest first), calling `fn` on each valid one; returns the count.
  int take(const std::function<void(const void* sample, const dds_sample_info_t& info)>& fn);
  /// Takes every received sample as its serialized bytes on the wire (CDR encapsulation
  /// header included), oldest first.
  std::vector<std::vector<unsigned char>> takeSerialized();
  /// Blocks until data is available or `timeout_s` passed; true if data is there.
  bool waitForData(double timeout_s);
  std::uint32_t matchedWriters() const;
  /// Instance handles of the writers matched now.
  std::vector<dds_instance_handle_t> matchedPublications() const;
  struct WriterInfo {
    std::string participant;  ///< its participant's GUID (hex); "" when not matched
    std::string identity;     ///< Participant::identity() it declared, else "participant <GUID>"
  };
  /// Who a matched writer is (a ROS 2 node declares no identity: its GUID stands for it).
  WriterInfo writerInfo(dds_instance_handle_t publication) const;
  const std::string& topic() const { return topic_name_; }

 private:
  Entity topic_, reader_, waitset_, readcond_;
  std::string topic_name_;
};

}  // namespace gw::dds
