#pragma once
// The parallel-jaw gripper, declared once: the search's gripper fields of
// GraspParams (min_opening_px, max_opening_px, finger_width_px, clearance_px)
// and the execution simulator (execution/execution.hpp) both read it.
//
// A profile is written in px (single images) or in mm (a real gripper); a mm
// profile is converted to px with the camera model's scale at the object's
// depth, px_per_mm = focal_px / depth_mm (pinhole, thesis 4.1), see toPx().
//
// Fields (same unit, `unit`):
//   min_opening, max_opening  the jaws' stroke (distance between the pads)
//   jaw_width                 pad size along the jaw, across the closing direction
//   clearance                 added to the contact distance on each side for the
//                             pre-grasp opening: opening = |p1 p2| + 2 clearance
//                             (clamped to the stroke, grasp_rectangle.hpp)
//
// JSON file (samples/grippers/*.json):
//   {"name": "...", "unit": "mm" | "px", "min_opening": 0, "max_opening": 85,
//    "jaw_width": 22, "clearance": 5}
// Errors name the file and the field (InputError), e.g.
//   "samples/grippers/x.json: max_opening: must be in [0, 100000] (got -3)".
#include <string>

#include "common/enum_table.hpp"

namespace gw {

struct GraspParams;

enum class LengthUnit { Px, Mm };
/// "px" / "mm" (the JSON values).
inline constexpr auto kLengthUnitTable =
    makeEnumTable<LengthUnit>("length unit", {{LengthUnit::Px, "px"}, {LengthUnit::Mm, "mm"}});
constexpr const auto& enumTable(LengthUnit) { return kLengthUnitTable; }

struct GripperProfile {
  std::string name = "default";
  LengthUnit unit = LengthUnit::Px;
  double min_opening = 0;      ///< smallest distance between the pads (unit)
  double max_opening = 10000;  ///< largest distance between the pads (unit)
  double jaw_width = 9;        ///< pad size along the jaw (unit)
  double clearance = 5;        ///< pre-grasp clearance each side (unit)

  /// The same gripper in px: lengths * px_per_mm for a mm profile, unchanged for
  /// a px one. A mm profile needs px_per_mm > 0 (ParameterError otherwise).
  GripperProfile toPx(double px_per_mm = 0) const;
  /// Throws ParameterError when a length is negative / not finite, jaw_width <= 0
  /// or min_opening > max_opening.
  void validate() const;
};

/// px per mm of a length at depth `depth_mm` seen by a camera of focal length
/// `focal_px` (pinhole: px = focal_px * mm / depth_mm). ParameterError if either is <= 0.
double pxPerMm(double focal_px, double depth_mm);

/// Reads a profile (format above). InputError naming the file and the field.
GripperProfile loadGripperProfile(const std::string& path);
/// Writes `g` atomically (common/file_io.hpp). InputError when the file cannot be written.
void saveGripperProfile(const GripperProfile& g, const std::string& path);
/// The JSON text of a profile (what saveGripperProfile writes).
std::string gripperProfileJson(const GripperProfile& g);

/// The px profile held by the search's parameters (one source of truth:
/// GraspParams' gripper fields are the profile).
GripperProfile gripperOf(const GraspParams& p);
/// Sets GraspParams' gripper fields from `g` (converted with toPx(px_per_mm)).
void applyGripper(const GripperProfile& g, GraspParams& p, double px_per_mm = 0);
/// The grasp benchmark's gripper (`grasp-cli eval --gripper`, the Benchmark dock): reads the
/// profile at `path` and sets `p`'s gripper fields from it. Images carry no scale, so the
/// profile must be in px: InputError naming the file otherwise (and for a bad file).
void applyImageGripperProfile(const std::string& path, GraspParams& p);

}  // namespace gw
