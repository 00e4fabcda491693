#pragma once
// The communications wrapper of an extended component (thesis 3.1.2,
// fig. 3.4), on DDS. It reproduces the input or output interface of a component
// that runs in another process, so the rest of the task does not change:
//
//  - OutputProxy: an actuator standing for remote component(s); it has their input
//    ports, and each process() writes every port holding a fresh value (DataStore
//    stamp) on the port's topic -- one DDS writer per port.
//  - InputProxy: a sensor with the output ports of a remote component; each
//    process() takes what arrived on each port's topic and puts the newest sample
//    into the data store -- one DDS reader per port.
//
// Port types and their wire messages: port_codecs.hpp. Topics: rosTopic() names.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "architecture/component.hpp"
#include "middleware/dds_entity.hpp"
#include "middleware/port_codecs.hpp"

namespace gw::dds {

/// One port of a remote component and the DDS topic carrying it ("rt/robot1/cmd_vel").
struct RemotePort {
  PortSpec spec;
  std::string topic;
  std::string frame_id;  ///< header.frame_id of written messages
};

class OutputProxy : public Actuator {
 public:
  /// `stamp_s` gives header.stamp of each message (default: wall clock). DdsError when a
  /// port type has no codec (its name is in the message).
  OutputProxy(std::string name, const Participant& p, std::vector<RemotePort> ports,
              std::function<double()> stamp_s = {});
  std::vector<PortSpec> inputs() const override;
  void process(Ports& ports) override;
  void reset() override;

  int messagesSent() const { return sent_; }
  /// Readers matched on port `i` (0 until discovery completed).
  std::uint32_t matchedReaders(std::size_t i) const { return slots_.at(i).writer->matchedReaders(); }

 private:
  struct Slot {
    RemotePort port;
    const PortCodec* codec;
    std::unique_ptr<Writer> writer;
    std::uint64_t last_stamp = 0;
  };
  std::vector<Slot> slots_;
  std::function<double()> clock_;
  int sent_ = 0;
};

class InputProxy : public Sensor {
 public:
  InputProxy(std::string name, const Participant& p, std::vector<RemotePort> ports);
  std::vector<PortSpec> outputs() const override;
  /// Puts the newest received sample of each port into the store (nothing when none
  /// arrived since the last call). A sample that cannot be decoded is dropped and its
  /// reason kept in lastError().
  void process(Ports& ports) override;

  /// Only samples for which `accept(port index, sample info)` is true reach the store
  /// (the robot's command lease, command_lease.hpp); the others are taken and dropped.
  void setFilter(std::function<bool(std::size_t, const dds_sample_info_t&)> accept) {
    accept_ = std::move(accept);
  }
  const Reader& reader(std::size_t i) const { return *slots_.at(i).reader; }

  int messagesReceived() const { return received_; }
  const std::string& lastError() const { return error_; }
  /// Blocks until port `i` has data or `timeout_s` passed.
  bool waitForData(std::size_t i, double timeout_s) { return slots_.at(i).reader->waitForData(timeout_s); }
  /// Writers matched on port `i` (0 until discovery completed).
  std::uint32_t matchedWriters(std::size_t i) const { return slots_.at(i).reader->matchedWriters(); }

 private:
  struct Slot {
    RemotePort port;
    const PortCodec* codec;
    std::unique_ptr<Reader> reader;
  };
  std::vector<Slot> slots_;
  std::function<bool(std::size_t, const dds_sample_info_t&)> accept_;
  int received_ = 0;
  std::string error_;
};

}  // namespace gw::dds
