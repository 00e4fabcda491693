#pragma once
// The ports and component names of the closed-loop task (thesis fig. 3.5, 3.6), declared
// once: the stages, the behavior composite, the engine's sensor and actuators all read,
// write and connect through these constants (architecture/port.hpp), so a port's name
// and type live in one place.
//
//   stereo_head: left, right, calibration -> behavior -> recorder, robot (velocity)
//   behavior:    perception -> tracking -> external -> target -> control
#include <optional>
#include <string_view>

#include <opencv2/core.hpp>

#include "architecture/port.hpp"
#include "camera/camera_model.hpp"
#include "control/control_law.hpp"
#include "grasp/grasp.hpp"
#include "perception/perception.hpp"
#include "pipeline/grasp_following.hpp"
#include "simulation/robot.hpp"
#include "target/target_generator.hpp"
#include "tracking/grasp_tracker.hpp"

namespace gw {

/// Port "left_tracking": how the left grasp was tracked this frame, what the external
/// stage needs to carry it into the right image.
struct LeftTracking {
  std::optional<TrackingResult> alg52;          ///< algorithm 5.2 (closed_loop_tracker = grasp_tracker)
  std::optional<RelativeGraspCoords> relative;  ///< moments follower: the grasp relative to the moments
  TrackingParams tracking;                      ///< translation method and tolerance in use
  GraspParams grasp;                            ///< grasp evaluation parameters in use
};

namespace ports {

using OptCalib = std::optional<StereoCalibration>;

inline constexpr Port<cv::Mat> kLeft{"left"};    ///< left image: gray, or BGR from a colour image file
inline constexpr Port<cv::Mat> kRight{"right"};  ///< right gray image
inline constexpr Port<OptCalib> kCalibration{"calibration"};  ///< stereo calibration, if known
inline constexpr Port<PerceptionResult> kLeftPerception{"left_perception"};
inline constexpr Port<PerceptionResult> kRightPerception{"right_perception"};
inline constexpr Port<TrackedGrasp> kLeftGrasp{"left_grasp"};
inline constexpr Port<TrackedGrasp> kRightGrasp{"right_grasp"};
inline constexpr Port<LeftTracking> kLeftTracking{"left_tracking"};
inline constexpr Port<GraspSearchResult> kSearch{"search"};  ///< last grasp search (ranked list)
inline constexpr Port<bool> kSearchRan{"search_ran"};        ///< a search ran this frame
inline constexpr Port<TargetResult> kTarget{"target"};
inline constexpr Port<ControlOutput> kControl{"control"};
using gw::kVelocityPort;  ///< gripper velocity screw (e frame), simulation/robot.hpp

}  // namespace ports

/// Component names of the task.
namespace stage {
inline constexpr std::string_view kPerception = "perception";
inline constexpr std::string_view kTracking = "tracking";
inline constexpr std::string_view kExternal = "external";
inline constexpr std::string_view kTarget = "target";
inline constexpr std::string_view kControl = "control";
inline constexpr std::string_view kBehavior = "behavior";
inline constexpr std::string_view kStereoHead = "stereo_head";
inline constexpr std::string_view kRecorder = "recorder";
using gw::kRobotActuatorName;
}  // namespace stage

}  // namespace gw
