#include "grasp/gripper_profile.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "camera/json_fields.hpp"
#include "common/error.hpp"
#include "common/file_io.hpp"
#include "grasp/grasp.hpp"

namespace gw {

namespace {
constexpr double kMaxLength = 100000;

void checkLength(const char* field, double v) {
  if (!std::isfinite(v) || v < 0 || v > kMaxLength)
    throw ParameterError(std::string("gripper ") + field + " = " + std::to_string(v) + ": must be in [0, " +
                         std::to_string(kMaxLength) + "]");
}
}  // namespace

void GripperProfile::validate() const {
  checkLength("min_opening", min_opening);
  checkLength("max_opening", max_opening);
  checkLength("jaw_width", jaw_width);
  checkLength("clearance", clearance);
  if (jaw_width <= 0) throw ParameterError("gripper jaw_width must be > 0");
  if (min_opening > max_opening)
    throw ParameterError("gripper min_opening = " + std::to_string(min_opening) +
                         " exceeds max_opening = " + std::to_string(max_opening));
}

GripperProfile GripperProfile::toPx(double px_per_mm) const {
  if (unit == LengthUnit::Px) return *this;
  if (!(px_per_mm > 0) || !std::isfinite(px_per_mm))
    throw ParameterError("gripper '" + name + "' is in mm: converting it to px needs px_per_mm > 0 (got " +
                         std::to_string(px_per_mm) + ")");
  GripperProfile g = *this;
  g.unit = LengthUnit::Px;
  g.min_opening *= px_per_mm;
  g.max_opening *= px_per_mm;
  g.jaw_width *= px_per_mm;
  g.clearance *= px_per_mm;
  return g;
}

double pxPerMm(double focal_px, double depth_mm) {
  if (!(focal_px > 0) || !(depth_mm > 0) || !std::isfinite(focal_px) || !std::isfinite(depth_mm))
    throw ParameterError("px per mm needs focal_px > 0 and depth_mm > 0 (got " + std::to_string(focal_px) +
                         ", " + std::to_string(depth_mm) + ")");
  return focal_px / depth_mm;
}

GripperProfile loadGripperProfile(const std::string& path) {
  const nlohmann::json j = readJsonFile(path);
  const JsonFields f(j, path);
  f.rejectUnknown({"name", "unit", "min_opening", "max_opening", "jaw_width", "clearance", "description"});
  GripperProfile g;
  g.name = f.text("name", g.name);
  const std::string unit = f.text("unit");
  if (unit == "px")
    g.unit = LengthUnit::Px;
  else if (unit == "mm")
    g.unit = LengthUnit::Mm;
  else
    f.fail("unit", "must be \"px\" or \"mm\" (got \"" + unit + "\")");
  g.min_opening = f.numberIn("min_opening", 0.0, 0.0, kMaxLength);
  g.max_opening = f.numberIn("max_opening", 0.0, kMaxLength);
  g.jaw_width = f.numberIn("jaw_width", 1e-6, kMaxLength);
  g.clearance = f.numberIn("clearance", 0.0, 0.0, kMaxLength);
  if (g.min_opening > g.max_opening) f.fail("min_opening", "exceeds max_opening");
  return g;
}

std::string gripperProfileJson(const GripperProfile& g) {
  nlohmann::ordered_json j;
  j["name"] = g.name;
  j["unit"] = enumName(g.unit);
  j["min_opening"] = g.min_opening;
  j["max_opening"] = g.max_opening;
  j["jaw_width"] = g.jaw_width;
  j["clearance"] = g.clearance;
  return j.dump(2) + "\n";
}

void saveGripperProfile(const GripperProfile& g, const std::string& path) {
  g.validate();
  writeFileAtomic(path, gripperProfileJson(g));
}

GripperProfile gripperOf(const GraspParams& p) {
  GripperProfile g;
  g.name = "grasp parameters";
  g.unit = LengthUnit::Px;
  g.min_opening = p.min_opening_px;
  g.max_opening = p.max_opening_px;
  g.jaw_width = p.finger_width_px;
  g.clearance = p.clearance_px;
  return g;
}

void applyGripper(const GripperProfile& g, GraspParams& p, double px_per_mm) {
  const GripperProfile px = g.toPx(px_per_mm);
  px.validate();
  p.min_opening_px = px.min_opening;
  p.max_opening_px = px.max_opening;
  p.finger_width_px = px.jaw_width;
  p.clearance_px = px.clearance;
}

void applyImageGripperProfile(const std::string& path, GraspParams& p) {
  const GripperProfile profile = loadGripperProfile(path);
  if (profile.unit != LengthUnit::Px)
    throw InputError(path, "the benchmark scores images: the gripper profile must be in px (unit \"px\")");
  applyGripper(profile, p);
}

}  // namespace gw
