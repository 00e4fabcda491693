#pragma once
// The behavior of thesis fig. 3.6 as a CompositeFilter, and the task of fig. 3.5
// (stereo-head sensor -> behavior -> robot actuator + recorder).
//
//   stereo_head.left  -> behavior.left  -> perception  -> left_perception  -> tracking -> left_grasp
//   stereo_head.right -> behavior.right -> perception  -> right_perception -> external -> right_grasp
//   left_grasp, right_grasp, perceptions, calibration -> target  -> target
//   left_grasp, right_grasp, target, calibration, perceptions -> control -> control, velocity
//   behavior.velocity -> robot (simulated world), everything -> recorder
//
// The stages (behavior_stages.hpp) talk only through these ports (the external and the
// control stage also read tracking.left_tracking, how the left grasp was tracked); their
// state lives in a copyable BehaviorState owned by the caller (Engine), so a frame can be
// re-run from the same state (reprocess); they write their wall-clock time into a shared
// StageTimings.
#include <memory>
#include <optional>

#include "architecture/component.hpp"
#include "pipeline/behavior_stages.hpp"

namespace gw {

/// What the stereo-head sensor offers each frame.
struct HeadOutput {
  cv::Mat left, right;
  std::optional<StereoCalibration> calibration;
};

/// The stereo-head virtual sensor: emits the frame set by the Engine.
class HeadFrameSensor : public Sensor {
 public:
  HeadFrameSensor() : Sensor(std::string(stage::kStereoHead)) {}
  std::vector<PortSpec> outputs() const override;
  void process(Ports& ports) override;
  void set(HeadOutput h) { current_ = std::move(h); }

 private:
  HeadOutput current_;
};

/// The recorder actuator: keeps the latest value of every intermediate result.
class RecorderActuator : public Actuator {
 public:
  RecorderActuator() : Actuator(std::string(stage::kRecorder)) {}
  std::vector<PortSpec> inputs() const override;
  void process(Ports& ports) override;
  /// Copies the recorded data into `r` (perceptions, grasps, target, control).
  void fill(FrameResult& r) const;

 private:
  std::shared_ptr<const PerceptionResult> lp_, rp_;
  std::shared_ptr<const TrackedGrasp> lg_, rg_;
  std::shared_ptr<const LeftTracking> lt_;
  std::shared_ptr<const GraspSearchResult> search_;
  std::shared_ptr<const bool> search_ran_;
  std::shared_ptr<const TargetResult> target_;
  std::shared_ptr<const ControlOutput> control_;
};

/// Builds the behavior composite. `state` and `timings` must outlive it.
std::unique_ptr<CompositeFilter> makeBehavior(BehaviorState& state, StageTimings& timings);

/// The parameter specs of the whole behavior (all groups), as makeBehavior() exposes them.
std::vector<ParamSpec> behaviorParameterSpecs();

}  // namespace gw
