#pragma once
// The target generator of thesis 6.4.2-6.4.6 (algorithms 6.2-6.4): where the grasp
// points must appear in each image when the gripper is at the target pose.
//
// Input each frame: the current grasp points in both images, the selected object
// of each image (for the bounding box), whether the grasp is new, the calibration
// and the landmark (landmark.hpp). Per camera frame c all target geometry lies in
// the landmark plane (Z = const):
//   alg. 6.3  P_g1, P_g2 triangulated (eq. 4.6-4.8), d_g12 = |P_g1 P_g2|;
//             alpha = circular mean of the grasp-line inclinations alpha_l, alpha_r;
//             each object contour rotated by -alpha, axis-aligned box, rotated back:
//             4 corners per image, triangulated as correspondences -> 3D box;
//             base segment = box side parallel to the grasp line and closest to it;
//             d_bl,g = distance grasp centre -> base line (= d_ln,g at the target);
//   alg. 6.4  P_blt = foot of the grasp centre on the base line, w_bb1 / w_bb2 =
//             distances from P_blt to the base extremes on the side of P_g1 / P_g2,
//             h_bb = distance between the two sides parallel to the grasp line
//             (decision: alg. 6.4 says "perpendicular", which would be the width);
//   eq. 6.7-6.9   P_gc* = P_lnc + d_ln,g V_lnn,  P_g1,2* = P_gc* +- side d_g12/2 V_ln
//   eq. 6.12-6.15 P_bb1* = P_lnc + side w_bb1 V_ln,  P_bb4* = P_lnc - side w_bb2 V_ln,
//                 P_bb2* = P_bb1* + h_bb V_lnn,  P_bb3* = P_bb4* + h_bb V_lnn
//   eq. 6.10-6.11, 6.16-6.17  projection with camera c's intrinsics.
// side (decision): chosen so that the target is a rotation + translation of the
// current grasp/box configuration in its plane, never a mirror image (a mirror
// image is unreachable by the 4-d.o.f. robot): with D = unit vector from the grasp
// centre to the base, g = unit P_g1 -> P_g2 and z the optical axis,
//   side = sign(((g x D) . z)) * sign(((V_ln x V_lnn) . z)).
// Gripper symmetry (decision): a parallel-jaw gripper is symmetric, so which
// finger goes to which target is free. Besides the thesis's base (the box side closer to
// the grasp line) the generator builds the target on the farther side (d_ln,g = distance
// to that side, side flipped: the object turned by 180 deg, p1 and p2 swap targets) and
// keeps the one needing the smaller rotation of the grasp line in the left image
// (a feasible one first; ties within 1 deg keep the thesis's base). Without this, a
// target 180 deg away is a saddle of point-feature IBVS the loop never leaves.
// Feasibility (6.4.4): grasp-size test d_g12 <= d_ln12; observability test: the four
// target-box corners (and the target grasp points) inside both images, with margin.
// Recomputation (thesis 6.4): only when the grasp is new or no target exists yet
// (parameter recompute_target_every_frame overrides).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "camera/camera_model.hpp"
#include "common/enum_table.hpp"
#include "common/parameters.hpp"
#include "perception/object_description.hpp"
#include "target/landmark.hpp"

namespace gw {

struct TargetParams {
  double observability_margin_px = 0;  ///< corners must be this far inside the image
  double extra_clearance_m = 0;        ///< added to d_ln,g (more room between landmark and object)
  bool recompute_every_frame = false;  ///< thesis: only for a new grasp (thesis 6.4)
  // Default landmark (landmarkFromEndEffector) when none is learned or loaded.
  double landmark_depth_m = 0.40;
  double landmark_offset_y_m = 0.08;  ///< 0.08 (not 0.10): room below the object for the path
  double landmark_length_m = 0.09;

  /// The field table (common/param_table.hpp) behind specs(), fromParameters() and toParameters().
  static const ParamTable<TargetParams>& table();
  static std::vector<ParamSpec> specs();
  static TargetParams fromParameters(const ParameterSet& p);  ///< names absent from `p` keep their default
  void toParameters(ParameterSet& p) const;                   ///< `p` must hold specs()
};

/// NoCalibration: mono source or uncalibrated stereo head (the target generator needs both cameras).
enum class TargetStatus { Ok, NoGrasp, NoCalibration, NoLandmark, NoObject, TriangulationFailed, Infeasible };
inline constexpr auto kTargetStatusTable =
    makeEnumTable<TargetStatus>("target status", {{TargetStatus::Ok, "ok"},
                                                  {TargetStatus::NoGrasp, "no grasp"},
                                                  {TargetStatus::NoCalibration, "no stereo calibration"},
                                                  {TargetStatus::NoLandmark, "no landmark"},
                                                  {TargetStatus::NoObject, "no object"},
                                                  {TargetStatus::TriangulationFailed, "triangulation failed"},
                                                  {TargetStatus::Infeasible, "infeasible"}});
constexpr const auto& enumTable(TargetStatus) { return kTargetStatusTable; }
inline const char* toString(TargetStatus s) { return enumName(s); }

struct TargetInput {
  bool grasp_valid = false;  ///< grasp points known in both images
  bool new_grasp = false;
  std::array<std::array<cv::Point2d, 2>, 2> grasp_px{};  ///< [camera][point]
  std::array<const ObjectDescription*, 2> objects{nullptr, nullptr};
};

struct TargetResult {
  TargetStatus status = TargetStatus::NoGrasp;
  std::string message;  ///< reason when not Ok, with numbers
  bool computed_this_frame = false;
  bool valid() const { return status == TargetStatus::Ok || status == TargetStatus::Infeasible; }
  bool feasible() const { return status == TargetStatus::Ok; }
  bool size_test_ok = false, observability_test_ok = false;

  // Model parameters (metres, deg) measured on the current grasp.
  double d_g12_m = 0, d_ln12_m = 0, d_lng_m = 0, w_bb1_m = 0, w_bb2_m = 0, h_bb_m = 0;
  int side = 1;
  double alpha_deg = 0;     ///< mean inclination of the grasp line
  bool far_base = false;    ///< built on the box side farther from the grasp line (gripper symmetry)
  double rotation_deg = 0;  ///< rotation of p1->p2 onto p1*->p2* in the left image, (-180, 180]
  double alternative_rotation_deg = 0;  ///< the same for the other base (not chosen)
  bool alternative_feasible = false;    ///< whether the other base passed the feasibility tests

  std::array<std::array<cv::Point2d, 2>, 2> target_px{};        ///< p_g1*, p_g2* per camera
  std::array<std::array<Eigen::Vector3d, 2>, 2> target_P_m{};   ///< P_g1*, P_g2* per camera frame
  std::array<std::array<cv::Point2d, 4>, 2> target_box_px{};    ///< p_bb1..4* per camera
  std::array<std::array<cv::Point2d, 4>, 2> current_box_px{};   ///< rotated box of the current object
  std::array<std::array<cv::Point2d, 2>, 2> landmark_px{};      ///< p_ln1, p_ln2 per camera
  std::array<std::array<Eigen::Vector3d, 2>, 2> current_P_m{};  ///< triangulated grasp points per camera
};

/// Algorithms 6.2-6.4 for one grasp, stateless.
TargetResult computeTarget(const TargetInput& in, const StereoCalibration& calib, const LandmarkSegment& lm,
                           const TargetParams& params);

/// The filter's state: keeps the last target until a new grasp is selected.
class TargetGenerator {
 public:
  void setParams(const TargetParams& p) { params_ = p; }
  void setLandmark(std::optional<LandmarkSegment> lm) {
    landmark_ = std::move(lm);
    last_.reset();
  }
  const std::optional<LandmarkSegment>& landmark() const { return landmark_; }
  TargetResult update(const TargetInput& in, const StereoCalibration& calib);
  void reset() { last_.reset(); }

 private:
  TargetParams params_;
  std::optional<LandmarkSegment> landmark_;
  std::optional<TargetResult> last_;
};

}  // namespace gw
