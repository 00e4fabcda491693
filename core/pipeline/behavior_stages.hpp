#pragma once
// The five filters of the behavior of thesis fig. 3.6. Each reads only its input
// ports and its own parameters (thesis 3.1.2: a component never knows who produces its
// data); their state between frames lives in a copyable BehaviorState owned by the
// caller (Engine), so a frame can be re-run from the same state (reprocess).
//
//   PerceptionStage "perception": left, right (cv::Mat) -> left_perception, right_perception
//   TrackingStage   "tracking":   left_perception -> left_grasp, left_tracking, search, search_ran
//   ExternalStage   "external":   right_perception, left_grasp, left_tracking, calibration -> right_grasp
//   TargetStage     "target":     left/right_grasp, left/right_perception, calibration -> target
//   ControlStage    "control":    left/right_grasp, target, calibration, left/right_perception,
//                                 left_tracking -> control, velocity
//
// Every stage writes its wall-clock time into a shared StageTimings.
#include <array>
#include <optional>

#include "architecture/component.hpp"
#include "camera/camera_model.hpp"
#include "common/param_table.hpp"
#include "control/control_law.hpp"
#include "evaluation/robust_ranking.hpp"
#include "perception/window_perception.hpp"
#include "pipeline/behavior_ports.hpp"
#include "pipeline/frame_result.hpp"
#include "pipeline/grasp_following.hpp"
#include "pipeline/grasp_readiness.hpp"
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

/// The state each stage keeps between frames (each field belongs to one stage).
struct BehaviorState {
  GraspTracker tracker;    ///< tracking: algorithm 5.2
  int last_entry_id = -1;  ///< tracking: window entry followed on the previous frame
  /// tracking: left grasp points of the previous frame: a tracked (not new) grasp keeps its
  /// p1/p2 order (a 180-deg symmetric shape can come back swapped; the target would then be
  /// half a turn away).
  std::optional<std::array<cv::Point2d, 2>> previous_left_px;
  GraspFollower follower;         ///< tracking: the moments follower
  GraspSearchResult last_search;  ///< tracking: the last search that ran
  TargetGenerator target;         ///< target
  ControlLaw control;             ///< control
  /// perception: the tracking window of each image (0 = left, 1 = right), window_perception.hpp
  std::array<WindowReference, 2> window;
  bool right_tracked = false;  ///< external: a grasp was tracked in the right image on the last frame
  /// control -> tracking, next frame: at the target the grasp's simulated closing did not hold
  /// (grasp_readiness.hpp); select anew with the simulator settings it was judged with.
  bool reselect_grasp = false;
  ExecutionParams reselect_execution;
  double reselect_tolerance_px = 0;  ///< hold_polygon_tolerance_px it was judged with
  int reselections = 0;              ///< control: re-selections requested so far (hold_reselections)
};

/// Primary perception of both images: in the tracking window once a grasp is tracked in that
/// image (window_perception.hpp), else the whole image; parameters PerceptionParams and WindowParams.
class PerceptionStage : public Filter {
 public:
  PerceptionStage(BehaviorState& s, StageTimings& t);
  std::vector<PortSpec> inputs() const override;
  std::vector<PortSpec> outputs() const override;
  void process(Ports& p) override;

 private:
  BehaviorState& s_;
  StageTimings& t_;
  ParamCache<PerceptionParams> params_cache_;
  ParamCache<WindowParams> window_cache_;
};

/// Grasp search and tracking on the left image; parameters GraspParams, TrackingParams and
/// BehaviorParams (closed_loop_tracker).
class TrackingStage : public Filter {
 public:
  TrackingStage(BehaviorState& s, StageTimings& t);
  std::vector<PortSpec> inputs() const override;
  std::vector<PortSpec> outputs() const override;
  void process(Ports& p) override;

 private:
  TrackedGrasp trackAlg52(const PerceptionResult& lp, const GraspParams& gp, const TrackingParams& tp,
                          GraspSearchResult& sr, bool& ran, LeftTracking& lt);
  BehaviorState& s_;
  StageTimings& t_;
  ParamCache<GraspParams> grasp_;
  ParamCache<TrackingParams> tracking_;
  ParamCache<BehaviorParams> behavior_;
};

/// External grasp tracking: the left grasp carried into the right image (no parameters of its
/// own: the translation and evaluation parameters come with port left_tracking).
class ExternalStage : public Filter {
 public:
  ExternalStage(BehaviorState& s, StageTimings& t);
  std::vector<PortSpec> inputs() const override;
  std::vector<PortSpec> outputs() const override;
  void process(Ports& p) override;

 private:
  BehaviorState& s_;
  StageTimings& t_;
};

class TargetStage : public Filter {
 public:
  TargetStage(BehaviorState& s, StageTimings& t);
  std::vector<PortSpec> inputs() const override;
  std::vector<PortSpec> outputs() const override;
  void process(Ports& p) override;

 private:
  BehaviorState& s_;
  StageTimings& t_;
  ParamCache<TargetParams> params_cache_;
};

class ControlStage : public Filter {
 public:
  ControlStage(BehaviorState& s, StageTimings& t);
  std::vector<PortSpec> inputs() const override;
  std::vector<PortSpec> outputs() const override;
  void process(Ports& p) override;

 private:
  /// ControlInput::grasp_ready and ready_note: the simulated closing at the target, checked
  /// only on a frame that could converge, with converge_on_hold set and the tracker of
  /// algorithm 5.2 (which can select anew: GraspTracker::reselectNext).
  void checkReadiness(ControlInput& in, const ControlParams& cp, const LeftTracking& lt,
                      const PerceptionResult& lp, const TargetResult& tg);
  BehaviorState& s_;
  StageTimings& t_;
  ParamCache<ControlParams> params_cache_;
  ParamCache<ReadinessParams> readiness_;
  ParamCache<ExecutionParams> execution_;
};

/// Converts the control output to the robot's screw type.
VelocityScrew toScrew(const Vector6& v);

}  // namespace gw
