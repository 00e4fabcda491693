#pragma once
// Everything a viewer needs about one processed frame (the recorders of the
// grasp-execution task, thesis fig. 3.5 "data viewers"). Plain data: the GUI and
// the CLI only read these fields. Produced by gw::Engine (pipeline/engine.hpp).
//
// Index conventions: [0] = left camera, [1] = right camera; grasp point 0 = p1,
// 1 = p2. Pixels: u right, v down. Velocities: gripper frame e, m/s and rad/s.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "common/parameters.hpp"
#include "control/control_law.hpp"
#include "execution/execution.hpp"
#include "grasp/grasp.hpp"
#include "perception/perception.hpp"
#include "pipeline/contour_representation.hpp"
#include "pipeline/grasp_following.hpp"
#include "target/target_generator.hpp"
#include "tracking/grasp_tracker.hpp"

namespace gw {

/// Wall-clock time of each stage for this frame, milliseconds (0 when the stage did not run).
struct StageTimings {
  double source_ms = 0;            ///< acquisition (rendering for the simulated head)
  double perception_left_ms = 0;   ///< primary visual perception, left image
  double perception_right_ms = 0;  ///< primary visual perception, right image
  double tracking_ms = 0;          ///< grasp search + tracking, left image
  double external_ms = 0;          ///< external grasp tracking (left -> right)
  double target_ms = 0;            ///< target generator
  double control_ms = 0;           ///< control law
  double contour_ms = 0;           ///< contour representation (GA / optimal / DP / B-spline)
  double total_ms = 0;             ///< whole step() / reprocess() including the above
};

/// The grasp the behavior follows in one image (left: tracked; right: translated).
struct ImageGrasp {
  bool valid = false;
  cv::Point2d p1_px, p2_px;
  std::string status;                          ///< tracking status text ("new grasp", "tracked", "lost: ...")
  std::optional<Grasp> grasp;                  ///< TrackedGrasp::grasp: descriptions and evaluation at p1, p2
  FollowStatus state = FollowStatus::NoGrasp;  ///< the status as a value (status is its text)
};

/// Ground truth of the simulated world (absent for real sources).
struct RobotState {
  bool available = false;
  Eigen::Isometry3d wMe = Eigen::Isometry3d::Identity();       ///< gripper pose in the world
  Eigen::Isometry3d wMe_star = Eigen::Isometry3d::Identity();  ///< pose at which the grasp reaches its target
  double position_error_m = 0;  ///< |t(wMe) - t(wMe*)| when the desired pose is known, else NaN
  double yaw_error_deg = 0;     ///< yaw(wMe) - yaw(wMe*), deg
  bool desired_known = false;
};

/// The grasp closed when the servo converged on a simulated scene (parameter
/// servo_execute, pipeline/loop_execution.hpp).
struct LoopExecution {
  int converged_frame = -1;  ///< index of the frame that converged
  ExecutionGrasp grasp;      ///< the jaws' grasp, left image px
  ExecutionResult result;    ///< outcome with its reason, pose change (left px), contacts, epsilon
  double rotation_deg = 0;   ///< the object's yaw change on its plane (world, from +X_w towards +Y_w)
  double translation_m = 0;  ///< displacement of the object frame's origin on its plane
};

struct FrameResult {
  int frame_index = 0;
  double time_s = 0;
  bool reprocessed = false;  ///< produced by reprocess() (no robot motion)
  std::string source_description;
  /// The parameter set the frame was computed with (a snapshot shared by the frames run with
  /// the same revision; null only for a result built by hand). Viewers draw from it, so a kept
  /// frame shows the parameters its regions and grasps came from, not the current ones.
  std::shared_ptr<const ParameterSet> parameters;
  /// The frame's parameters of type P (P::fromParameters of `parameters`); P's defaults when
  /// the result has no parameter set.
  template <class P>
  P paramsOf() const {
    return parameters ? P::fromParameters(*parameters) : P{};
  }

  cv::Mat left_gray, right_gray;  ///< right empty for mono sources
  /// BGR of a mono colour source (StereoFrame::left_colour; empty otherwise): what it perceives
  /// and what the left viewer shows (the same data as the source's frame, not a copy).
  cv::Mat left_colour;
  PerceptionResult left_perception, right_perception;

  /// Full ranked list when a search ran this frame (search_ran), else a copy of the last one.
  GraspSearchResult left_search;
  bool search_ran = false;

  /// The left selected object's contours as a polygon or a B-spline (parameter
  /// contour_representation; method None = not computed).
  ContourRepresentationResult contour;

  std::array<ImageGrasp, 2> grasp;  ///< [left tracked, right external]
  /// Algorithm 5.2 on the left image this frame: status, tracking window (oldest
  /// first), the entry applied, the translation method and its diagnostics.
  /// Absent with the "moments_follow" closed-loop tracker.
  std::optional<TrackingResult> left_tracking;

  // Target generator and control law (present when the source is stereo and calibrated).
  bool target_ran = false;
  TargetResult target;  ///< target grasp points and box per image, landmark, feasibility + reason
  bool control_ran = false;
  ControlOutput control;  ///< features s, s*, velocity screw, error, state + reason, rank note
  RobotState robot;

  /// Set on the frame that shows the executed grasp (the last of a run with servo_execute).
  std::optional<LoopExecution> execution;

  StageTimings timings;
  std::vector<std::string> messages;  ///< warnings/errors of this frame, human readable
};

}  // namespace gw
