#include "sources/stereo_head_sensor.hpp"

namespace gw {

StereoHeadSensor::StereoHeadSensor(FrameSource& source, std::string name)
    : Sensor(std::move(name)), source_(source) {}

std::vector<PortSpec> StereoHeadSensor::outputs() const {
  return {PortSpec::of(kFrame, "left/right 8-bit gray images of one acquisition"),
          PortSpec::of(kCalibration, "stereo-head calibration (when the source knows it)", true)};
}

void StereoHeadSensor::process(Ports& ports) {
  std::optional<StereoFrame> f = source_.next();
  if (!f) {
    finished_ = true;
    return;
  }
  ports.out(kFrame, std::move(*f));
  if (auto c = source_.calibration()) {
    try {
      ports.out(kCalibration, *c);
    } catch (const WiringError&) {
      // optional output not bound in this task
    }
  }
}

void StereoHeadSensor::reset() {
  source_.rewind();
  finished_ = false;
}

}  // namespace gw
