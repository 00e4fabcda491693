#pragma once
// The control-law filter of thesis 6.5 (eq. 6.1-6.4 features, 6.23-6.31
// interaction matrix, 6.32-6.35 proportional law) with the safety rules of
// SPEC 8 ("the actuator never receives NaN or unbounded velocity; stop on lost
// tracking").
//
// Convention: see control/interaction_matrix.hpp. The output screw is the
// GRIPPER velocity expressed in the gripper frame e:
//   s      = [x1l y1l x2l y2l x1r y1r x2r y2r], x = (u-u0)/fx, y = (v-v0)/fy   (6.2-6.4)
//   s_bar  = (s(t) + s(t-1)) / 2        (6.33; s(t-1) = s(t) on the first frame of a grasp)
//   v_e    = -lambda L^+ (s_bar - s*)   (6.32, 6.34, 6.35), L = standard-sign stacked matrix
// 4 d.o.f.: v_e = (Vx, Vy, Vz, 0, 0, wz); 6 d.o.f.: all six. With two points the
// 6-d.o.f. matrix has rank 5 (the rotation about the 3D line through the two grasp
// points does not move them): the pseudo-inverse is rank-truncated and the output
// reports rank 5 and the unobservable motion.
// Saturation scales the linear (resp. angular) part as a whole so its norm is at most
// max_linear_mps (max_angular_radps): the direction is kept.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "camera/camera_model.hpp"
#include "common/enum_table.hpp"
#include "common/parameters.hpp"
#include "common/stop_reason.hpp"
#include "control/interaction_inverse.hpp"
#include "control/interaction_matrix.hpp"

namespace gw {

struct ControlParams {
  double lambda_per_s = 0.3;
  int dof = 4;  ///< 4 (Vx,Vy,Vz,wz) or 6
  InteractionAt interaction = InteractionAt::Desired;
  double max_linear_mps = 0.05;
  double max_angular_radps = 0.5;
  double convergence_threshold_px = 1.0;  ///< max pixel distance of the 4 points to their targets
  int convergence_frames = 5;             ///< K consecutive frames below the threshold
  bool smoothing = true;                  ///< eq. 6.33 on/off
  double min_depth_m = 0.02, max_depth_m = 5.0;
  double image_margin_px =
      2.0;  ///< a feature or the object closer than this to the border has "left the image"
  double rank_tolerance = 1e-6;  ///< relative singular-value threshold of the pseudo-inverse
  /// Stop (StopReason::Stalled) when the pixel error has not improved by 1 % on its best
  /// value for this many frames (a loop stuck on a saddle or in noise); 0 = never.
  int stall_frames = 250;

  /// The field table (common/param_table.hpp) behind specs(), fromParameters() and toParameters().
  static const ParamTable<ControlParams>& table();
  static std::vector<ParamSpec> specs();
  static ControlParams fromParameters(const ParameterSet& p);  ///< names absent from `p` keep their default
  void toParameters(ParameterSet& p) const;                    ///< `p` must hold specs()
};

/// One camera as the control law needs it: pinhole intrinsics (eq. 6.3-6.4, 4.9-4.10),
/// image size (table 4.3) and the gripper pose in the camera frame cMe (4.1.2).
struct ControlCamera {
  double fx_px = 500, fy_px = 500, u0_px = 320, v0_px = 240;  ///< F_u/d_u, F_v/d_v, centre
  int width_px = 640, height_px = 480;
  Eigen::Isometry3d cMe = Eigen::Isometry3d::Identity();
};

/// The tracked object as one camera sees it, for the full-observability restriction
/// (thesis 6.3.1: the whole object must stay in the field of view).
struct ObjectView {
  bool known = false;           ///< false: no description given (the restriction is not checked)
  bool touches_border = false;  ///< a raw contour pixel lies on the image border (perception)
  cv::Rect2d box_px;            ///< bounding box of the external contour, px
};

/// What the control law reads each frame. Index order [camera 0=left,1=right][grasp point 0,1].
struct ControlInput {
  bool grasp_valid = false;   ///< a tracked grasp exists in BOTH images this frame
  bool new_grasp = false;     ///< the grasp changed: forget s(t-1) and the convergence count
  std::string tracking_note;  ///< why the grasp is not valid (copied into the stop reason)
  std::array<std::array<cv::Point2d, 2>, 2> current_px{};
  std::array<std::array<double, 2>, 2> current_Z_m{};  ///< from stereo triangulation; NaN if unknown
  bool target_valid = false;
  bool target_feasible = false;
  std::string target_note;  ///< infeasibility reason
  std::array<std::array<cv::Point2d, 2>, 2> target_px{};
  std::array<std::array<double, 2>, 2> target_Z_m{};
  std::array<ObjectView, 2> object{};  ///< the tracked object per camera (full observability)
  /// D.o.f. of the camera motion the grasp translation is invariant to (thesis 6.3.1):
  /// 4 for second-order moments (image-plane translation, rotation,
  /// scale), 6 for a homography. Control on more d.o.f. than this is warned about.
  int translation_dof = 4;
  std::string translation_name = "moments";  ///< named in the warning
  /// Convergence also needs this (pipeline/grasp_readiness.hpp: the grasp's simulated closing
  /// at the target holds). false: below the threshold the law keeps moving, state Moving,
  /// ControlOutput::awaiting_grasp set and `ready_note` in reason_text.
  bool grasp_ready = true;
  std::string ready_note;
};

enum class ControlState { Moving, Converged, Stopped };
inline constexpr auto kControlStateTable =
    makeEnumTable<ControlState>("control state", {{ControlState::Moving, "moving"},
                                                  {ControlState::Converged, "converged"},
                                                  {ControlState::Stopped, "stopped"}});
constexpr const auto& enumTable(ControlState) { return kControlStateTable; }
inline const char* toString(ControlState s) { return enumName(s); }

struct ControlOutput {
  ControlState state = ControlState::Stopped;
  StopReason reason = StopReason::NoGrasp;
  std::string reason_text;  ///< human readable, with the numbers
  int dof = 4;
  Vector8 s = Vector8::Zero();         ///< current features (normalized)
  Vector8 s_bar = Vector8::Zero();     ///< smoothed (eq. 6.33)
  Vector8 s_star = Vector8::Zero();    ///< targets
  Vector6 velocity = Vector6::Zero();  ///< gripper screw sent to the robot (m/s, rad/s)
  Vector6 velocity_unsaturated = Vector6::Zero();
  bool saturated = false;
  int rank = 0;  ///< rank of the stacked matrix used (4 or 6 columns)
  bool rank_deficient = false;
  Vector6 unobservable_motion = Vector6::Zero();  ///< least observable gripper motion (unit)
  std::string rank_note;  ///< e.g. "6-dof matrix has rank 5: rotation about the grasp line is unobservable"
  /// Non-empty when dof > ControlInput::translation_dof: the grasp translation does not
  /// stay valid under the extra rotations (thesis 6.3.1); set whatever the state.
  std::string dof_warning;
  double error_norm = 0;      ///< ||s - s*|| (normalized units)
  double pixel_error_px = 0;  ///< max over the 4 image points of |p - p*|
  int frames_below_threshold = 0;
  /// Below the threshold for convergence_frames frames, but ControlInput::grasp_ready false.
  bool awaiting_grasp = false;
};

/// Stateful control law (keeps s(t-1) and the convergence counter).
class ControlLaw {
 public:
  ControlLaw() = default;
  explicit ControlLaw(ControlParams p) : params_(p) {}
  void setParams(const ControlParams& p) { params_ = p; }
  const ControlParams& params() const { return params_; }

  /// Never throws for bad data and never returns a non-finite velocity.
  ControlOutput compute(const ControlInput& in, const std::array<ControlCamera, 2>& cams);
  /// The same step written into `out` (every field set as compute() sets it), reusing its
  /// strings' storage: with an unchanged target, a moving or converged step allocates nothing
  /// once `out` has been through one step of each (test ControlStepAllocation).
  void compute(const ControlInput& in, const std::array<ControlCamera, 2>& cams, ControlOutput& out);
  void reset();
  /// Consecutive frames below the convergence threshold so far (the next compute() can
  /// converge when this is at least convergence_frames - 1).
  int framesBelowThreshold() const { return below_; }
  /// How many times the pseudo-inverse of the interaction matrix was computed (once per
  /// target change at the desired features, every step at the current or mean features).
  long inversions() const { return inverse_.inversions(); }

 private:
  /// Empty, or why the loop is stalled (see ControlParams::stall_frames).
  std::string stallCheck(double error_px);
  /// ControlOutput::dof_warning for this input, rebuilt only when the d.o.f. or the translation changed.
  const std::string& dofWarning(const ControlInput& in);
  /// ControlOutput::rank_note for a rank-deficient matrix, rebuilt only when dof or rank changed.
  const std::string& rankNoteText(int dof, int rank);

 private:
  ControlParams params_;
  bool have_prev_ = false;
  Vector8 s_prev_ = Vector8::Zero();
  int below_ = 0;
  double best_error_px_ = 0;  ///< stall detection (kept across stops, cleared by a new grasp)
  int since_best_ = 0;
  bool stalled_ = false;
  InteractionInverseCache inverse_;  ///< L^+ of the last step (thesis 6.5.2)
  int warning_dof_ = 0, warning_translation_dof_ = 0;
  std::string warning_name_, warning_;  ///< dofWarning()'s key (with the two above) and text
  int note_dof_ = 0, note_rank_ = -1;
  std::string note_;  ///< rankNoteText()'s text
};

/// The two control cameras of a stereo head (intrinsics + cMe of each mount).
std::array<ControlCamera, 2> controlCameras(const StereoCalibration& calib);

/// Normalized coordinates of a pixel (eq. 6.3-6.4).
inline cv::Point2d normalize(const ControlCamera& c, const cv::Point2d& p_px) {
  return {(p_px.x - c.u0_px) / c.fx_px, (p_px.y - c.v0_px) / c.fy_px};
}

}  // namespace gw
