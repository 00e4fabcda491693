#pragma once
// Planar grasp-execution simulator: the two jaws of a parallel gripper close on
// the object's silhouette; the object moves quasi-statically on the table until
// it is squeezed stable, squeezed out or the approach fails. The thesis stops at
// positioning (2.1, 2.3) and names contact-based execution as future work (7.3).
//
// Frames and units: image px, u right, v DOWN (perception/object_description.hpp).
// Grasp: centre c (px), closing direction d = (cos a, sin a) with a = angle_deg
// from +u towards +v (as grasp_rectangle.hpp / Jacquard's angle_deg), lateral
// direction e = (-sin a, cos a). Jaw 1 starts at c - (opening/2) d and moves +d,
// jaw 2 at c + (opening/2) d moving -d; each jaw is a segment of length
// jaw_width_px along e centred on the grasp line.
//
// Model (docs/execution.md): rigid object, planar, quasi-static, uniform
// Coulomb friction mu at both pads, squeeze force large against the table's
// friction.
//  1. Approach: a jaw whose pre-grasp segment crosses the object's material
//     lands on it: `blocked` (so is an opening beyond the gripper's stroke).
//     Each jaw's first touch is the material point of the swept strip
//     |e.(p - c)| <= jaw_width/2 nearest to it along d (not only the grasp
//     points). Nothing in the strip between the jaws: `misses`.
//  2. Push: one jaw touching translates the object along d until the other touches.
//  3. Squeeze: with both jaws touching, the grasp holds when some pair of
//     contact points has its joining line inside both friction cones (half
//     angle atan mu; Nguyen 1988). Otherwise the object rotates (about its
//     centroid) and slides along the pads in the direction that decreases the
//     jaw separation S(theta, y) (Goldberg 1993's squeeze function, extended to
//     pads of finite width), the jaws following, until it holds (`holds`) or is
//     squeezed out of the pads / finds no stable configuration (`slips`).
//     A vertex on a pad has the pad's normal; a pad end on an edge has the edge's.
//  4. Resistance of a held grasp: epsilon, execution/resistance.hpp.
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/enum_table.hpp"
#include "common/parameters.hpp"
#include "grasp/gripper_profile.hpp"
#include "perception/object_description.hpp"

namespace gw {

enum class ExecutionOutcome { Holds, Slips, Blocked, Misses };
/// "holds", "slips", "blocked", "misses" (the JSON values).
inline constexpr auto kExecutionOutcomeTable =
    makeEnumTable<ExecutionOutcome>("execution outcome", {{ExecutionOutcome::Holds, "holds"},
                                                          {ExecutionOutcome::Slips, "slips"},
                                                          {ExecutionOutcome::Blocked, "blocked"},
                                                          {ExecutionOutcome::Misses, "misses"}});
constexpr const auto& enumTable(ExecutionOutcome) { return kExecutionOutcomeTable; }
inline const char* name(ExecutionOutcome o) { return enumName(o); }

/// The object as polygons: outer contour(s) and holes, px, any orientation
/// (the simulator uses even-odd material: a point is material when it is inside
/// an odd number of contours).
struct ExecutionObject {
  std::vector<std::vector<cv::Point2d>> contours;
  /// The contours' complete point lists (external first, then holes).
  static ExecutionObject fromDescription(const ObjectDescription& obj);
};

/// A grasp to execute (formulas in the header comment).
struct ExecutionGrasp {
  cv::Point2d center_px;
  double angle_deg = 0;   ///< closing direction, from +u towards +v
  double opening_px = 0;  ///< pre-grasp distance between the pads
};

/// Simulation parameters (group "execution", execution_params.cpp).
struct ExecutionParams {
  double mu = -1;                     ///< pad friction coefficient; < 0: tan(beta_deg) of the grasp params
  double step_px = 0.5;               ///< jaw / object displacement per simulation step
  double contact_tolerance_px = 0.5;  ///< a point this close to a pad touches it
  int max_steps = 4000;               ///< squeeze steps before giving up (`slips`)
  bool record_trace = true;           ///< fill ExecutionResult::trace
  // Robust success (robust_success.hpp)
  int samples = 0;             ///< Monte-Carlo samples (0: not computed)
  std::int64_t seed = 1;       ///< std::mt19937_64 seed
  double sigma_center_px = 2;  ///< grasp centre, each axis
  double sigma_angle_deg = 3;  ///< closing direction
  double sigma_mu = 0.05;      ///< absolute, mu clamped to >= 0
  double sigma_pose_deg = 2;   ///< object rotation about its centroid
  double sigma_pose_px = 1;    ///< object translation, each axis

  static std::vector<ParamSpec> specs();
  static ExecutionParams fromParameters(const ParameterSet& p);
  void toParameters(ParameterSet& p) const;  ///< `p` must hold specs()
};

/// One contact between a jaw and the object (world px, at the pose it belongs to).
struct ExecutionContact {
  int jaw = 0;  ///< 0 = jaw 1 (starts at c - opening/2 d), 1 = jaw 2
  cv::Point2d point_px;
  cv::Point2d normal;  ///< outward unit normal of the object there (the pad pushes along -normal)
  bool on_pad_face =
      true;  ///< an object vertex / face on the pad (normal = pad's); false: pad end on an edge
};

/// The object's pose relative to its pose before the grasp: rotation about its
/// initial centroid, then translation. p' = pivot + R(rotation) (p - pivot) + translation.
struct ObjectPose {
  double rotation_deg = 0;  ///< from +u towards +v
  cv::Point2d translation_px;
  cv::Point2d pivot_px;  ///< the object's centroid before the grasp
  cv::Point2d apply(cv::Point2d p) const;
};

/// One simulation step (what a GUI animates with a time slider).
struct ExecutionStep {
  double half_opening1_px = 0, half_opening2_px = 0;  ///< distance of jaw 1 / jaw 2 from the centre along d
  ObjectPose pose;
  std::vector<ExecutionContact> contacts;
  std::string phase;  ///< "approach", "push", "squeeze", "held"
};

/// Where a jaw first touches the object: the first jaw to touch meets it where
/// it lies, the other once the first has pushed it (phase 2).
struct FirstTouch {
  bool touched = false;
  cv::Point2d point_px;        ///< world px, at the object's pose then
  double half_opening_px = 0;  ///< the jaw's distance from the centre then
};

struct ExecutionResult {
  ExecutionOutcome outcome = ExecutionOutcome::Misses;
  std::string blocked_by;  ///< why it is blocked (empty otherwise)
  std::string message;     ///< human-readable explanation of the outcome
  double mu = 0;           ///< friction coefficient used
  ObjectPose pose;         ///< final pose change
  double rotation_deg() const { return pose.rotation_deg; }
  cv::Point2d translation_px() const { return pose.translation_px; }
  std::vector<ExecutionContact> contacts;  ///< final contacts (empty unless squeezed)
  std::array<FirstTouch, 2> first_touch;
  double final_opening_px = 0;       ///< distance between the pads at the end
  double epsilon = 0;                ///< Ferrari-Canny resistance of the final contacts (0 unless holds)
  std::vector<ExecutionStep> trace;  ///< every step, first = pre-grasp (record_trace)
};

/// Simulates closing `gripper` (a px profile: GripperProfile::toPx) with grasp
/// `g` on `obj`. mu < 0 in `params` is an error here (ParameterError): the caller
/// resolves the default (frictionFor()). Never throws on degenerate geometry
/// (empty, zero-area, self-intersecting contours): `misses` with a message.
ExecutionResult simulateExecution(const ExecutionObject& obj, const ExecutionGrasp& g,
                                  const GripperProfile& gripper, const ExecutionParams& params);

/// mu of `params`, or tan(beta_deg) when it is < 0 (beta's friction cone, thesis 5.2.6).
double frictionFor(const ExecutionParams& params, double beta_deg);

}  // namespace gw
