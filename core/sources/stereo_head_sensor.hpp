#pragma once
// The "stereo head" virtual sensor of fig. 3.5 as an architecture component:
// each process() acquires the next frame of a FrameSource and writes it, with
// the head's calibration when the source knows it (thesis 4.1).
#include <memory>

#include "architecture/component.hpp"
#include "architecture/frame_source.hpp"

namespace gw {

class StereoHeadSensor : public Sensor {
 public:
  /// `source` must outlive the sensor.
  explicit StereoHeadSensor(FrameSource& source, std::string name = "stereo_head");
  static constexpr Port<StereoFrame> kFrame{"frame"};
  static constexpr Port<StereoCalibration> kCalibration{"calibration"};

  /// "frame": StereoFrame; "calibration": StereoCalibration (only when known).
  std::vector<PortSpec> outputs() const override;
  /// Writes the next frame; at the end of a finite source writes nothing and sets finished().
  void process(Ports& ports) override;
  /// Rewinds the source.
  void reset() override;
  bool finished() const { return finished_; }

 private:
  FrameSource& source_;
  bool finished_ = false;
};

}  // namespace gw
