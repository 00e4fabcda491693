#pragma once
// The behavior of thesis fig. 3.6 as a CompositeFilter, and the task of fig. 3.5
// (stereo-head sensor -> behavior -> robot actuator + recorder).
//
//   stereo_head.left  -> behavior.left  -> perception  -> left_perception  -> tracking -> left_grasp
//   stereo_head.right -> behavior.right -> perception  -> right_perception -> external -> right_grasp
//   left_grasp, right_grasp, perceptions, calibration -> target  -> target
//   left_grasp, right_grasp, target, calibration      -> control -> control, velocity
//   behavior.velocity -> robot (simulated world), everything -> recorder
//
// The filters keep their state in a copyable BehaviorState owned by the caller
// (Engine), so a frame can be re-run from the same state (reprocess), and write
// their wall-clock time into a shared StageTimings.
#include <memory>
#include <optional>

#include "architecture/component.hpp"
#include "camera/camera_model.hpp"
#include "control/control_law.hpp"
#include "pipeline/frame_result.hpp"
#include "pipeline/grasp_following.hpp"
#include "simulation/robot.hpp"
#include "target/target_generator.hpp"
#include "tracking/grasp_tracker.hpp"

namespace gw {

/// Tracker used by the closed loop (parameter closed_loop_tracker, group "tracking"):
///  "grasp_tracker"  thesis algorithm 5.2 (core/tracking: window, tolerance, external tracking);
///  "moments_follow" the simpler continuity follower of grasp_following.hpp.
enum class ClosedLoopTracker { GraspTracker, MomentsFollow };
inline constexpr auto kClosedLoopTrackerTable = makeEnumTable<ClosedLoopTracker>(
    "closed_loop_tracker", {{ClosedLoopTracker::GraspTracker, "grasp_tracker"},
                            {ClosedLoopTracker::MomentsFollow, "moments_follow"}});
constexpr const auto& enumTable(ClosedLoopTracker) { return kClosedLoopTrackerTable; }

/// Parameters of the behavior itself (beside those of its stages).
struct BehaviorParams {
  ClosedLoopTracker tracker = ClosedLoopTracker::GraspTracker;

  static const ParamTable<BehaviorParams>& table();
  static std::vector<ParamSpec> specs();
  static BehaviorParams fromParameters(const ParameterSet& p);
};

/// The state the behavior's stages keep between frames.
struct BehaviorState {
  GraspTracker tracker;
  GraspParams grasp_params;                     ///< as set by the tracking stage this frame
  std::optional<TrackingResult> left_tracking;  ///< of this frame (for external tracking)
  int last_entry_id = -1;                       ///< window entry followed on the previous frame
  /// Left grasp points of the previous frame: a tracked (not new) grasp keeps its p1/p2
  /// order (a 180-deg symmetric shape can come back swapped; the target would then be
  /// half a turn away).
  std::optional<std::array<cv::Point2d, 2>> previous_left_px;
  GraspFollower follower;
  GraspSearchResult last_search;
  TargetGenerator target;
  ControlLaw control;
};

/// What the stereo-head sensor offers each frame.
struct HeadOutput {
  cv::Mat left, right;
  std::optional<StereoCalibration> calibration;
};

/// The stereo-head virtual sensor: emits the frame set by the Engine.
class HeadFrameSensor : public Sensor {
 public:
  HeadFrameSensor() : Sensor("stereo_head") {}
  std::vector<PortSpec> outputs() const override;
  void process(Ports& ports) override;
  void set(HeadOutput h) { current_ = std::move(h); }

 private:
  HeadOutput current_;
};

/// The recorder actuator: keeps the latest value of every intermediate result.
class RecorderActuator : public Actuator {
 public:
  RecorderActuator() : Actuator("recorder") {}
  std::vector<PortSpec> inputs() const override;
  void process(Ports& ports) override;
  /// Copies the recorded data into `r` (perceptions, grasps, target, control).
  void fill(FrameResult& r) const;

 private:
  std::shared_ptr<const PerceptionResult> lp_, rp_;
  std::shared_ptr<const TrackedGrasp> lg_, rg_;
  std::shared_ptr<const GraspSearchResult> search_;
  std::shared_ptr<const bool> search_ran_;
  std::shared_ptr<const TargetResult> target_;
  std::shared_ptr<const ControlOutput> control_;
};

/// Builds the behavior composite. `state` and `timings` must outlive it.
std::unique_ptr<CompositeFilter> makeBehavior(BehaviorState& state, StageTimings& timings);

/// The parameter specs of the whole behavior (all groups), as makeBehavior() exposes them.
std::vector<ParamSpec> behaviorParameterSpecs();

/// Converts the control output to the robot's screw type.
VelocityScrew toScrew(const Vector6& v);

}  // namespace gw
