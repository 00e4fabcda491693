#include "middleware/port_proxies.hpp"

#include "middleware/ros_names.hpp"

namespace gw::dds {
namespace {

const PortCodec& requireCodec(const RemotePort& p) {
  const PortCodec* c = codecFor(p.spec.type);
  if (!c) throw DdsError("port '" + p.spec.name + "' (type " + p.spec.type.name() + ") has no DDS codec");
  return *c;
}

}  // namespace

OutputProxy::OutputProxy(std::string name, const Participant& p, std::vector<RemotePort> ports,
                         std::function<double()> stamp_s)
    : Actuator(std::move(name)), clock_(stamp_s ? std::move(stamp_s) : std::function<double()>(wallTimeS)) {
  for (auto& port : ports) {
    const PortCodec& c = requireCodec(port);
    auto w = std::make_unique<Writer>(p, c.descriptor(), port.topic, c.qos());
    slots_.push_back(Slot{std::move(port), &c, std::move(w)});
  }
}

std::vector<PortSpec> OutputProxy::inputs() const {
  std::vector<PortSpec> v;
  for (const auto& s : slots_) v.push_back(s.port.spec);
  return v;
}

void OutputProxy::process(Ports& ports) {
  for (auto& s : slots_) {
    std::string key;
    try {
      key = ports.inputKey(s.port.spec.name);
    } catch (const WiringError&) {
      continue;  // optional port not connected
    }
    const std::uint64_t stamp = ports.store().stamp(key);
    if (stamp == 0 || stamp == s.last_stamp) continue;
    s.last_stamp = stamp;
    s.codec->write(*s.writer, ports.store(), key, clock_(), s.port.frame_id);
    ++sent_;
  }
}

void OutputProxy::reset() {
  for (auto& s : slots_) s.last_stamp = 0;
}

InputProxy::InputProxy(std::string name, const Participant& p, std::vector<RemotePort> ports)
    : Sensor(std::move(name)) {
  for (auto& port : ports) {
    const PortCodec& c = requireCodec(port);
    auto r = std::make_unique<Reader>(p, c.descriptor(), port.topic, c.qos());
    slots_.push_back(Slot{std::move(port), &c, std::move(r)});
  }
}

std::vector<PortSpec> InputProxy::outputs() const {
  std::vector<PortSpec> v;
  for (const auto& s : slots_) v.push_back(s.port.spec);
  return v;
}

void InputProxy::process(Ports& ports) {
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    Slot& s = slots_[i];
    const std::string& key = ports.outputKey(s.port.spec.name);
    s.reader->take([&](const void* sample, const dds_sample_info_t& info) {
      if (accept_ && !accept_(i, info)) return;
      try {
        s.codec->put(sample, ports.store(), key);
        ++received_;
      } catch (const DdsError& e) {
        error_ = s.port.topic + ": " + e.what();
      }
    });
  }
}

}  // namespace gw::dds
