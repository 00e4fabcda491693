#include "execute_run.hpp"

#include "command.hpp"
#include "common/error.hpp"
#include "execution/grasp_execution.hpp"
#include "grasp/grasp_search.hpp"
#include "grasp/gripper_profile.hpp"
#include "options.hpp"

namespace gw::cli {
namespace {

/// The grasp to execute: a search candidate, or the one given by centre and angle.
ExecutionGrasp chooseGrasp(const ExecuteRequest& r, const ObjectDescription& obj,
                           const GraspSearchResult& search, const GraspParams& gp, const std::string& image,
                           ExecutedGraspSource& src) {
  ExecutionGrasp g;
  if (r.center_px) {
    g.center_px = *r.center_px;
    g.angle_deg = r.angle_deg.value_or(0);
    g.opening_px = preGraspOpening(ExecutionObject::fromDescription(obj), g.center_px, g.angle_deg, gp);
    src = {"given", -1};
  } else {
    if (search.grasps.empty())
      throw InputError(image, "the grasp search found no candidate (" + search.message +
                                  "): give one with --grasp-center U,V --grasp-angle DEG");
    const long i = r.grasp >= 0 ? r.grasp : (search.selected >= 0 ? search.selected : 0);
    if (i >= static_cast<long>(search.grasps.size()))
      throw UsageError("--grasp " + std::to_string(i) + ": the search found " +
                       std::to_string(search.grasps.size()) + " candidates on " + image + " (0 to " +
                       std::to_string(search.grasps.size() - 1) + ")");
    g = executionGraspOf(search.grasps[static_cast<std::size_t>(i)], gp);
    src = {"search", i};
  }
  if (r.opening_px) g.opening_px = *r.opening_px;
  return g;
}

}  // namespace

ParameterSet executeParameters() {
  ParameterSet set = perceptionGraspParameters();
  set.add(ExecutionParams::specs());
  return set;
}

void checkExecuteRequest(const ExecuteRequest& r) {
  if (r.center_px && r.grasp >= 0) throw UsageError("--grasp and --grasp-center exclude each other");
  if (r.center_px && !r.angle_deg) throw UsageError("--grasp-center needs --grasp-angle DEG");
  if (!r.center_px && r.angle_deg) throw UsageError("--grasp-angle needs --grasp-center U,V");
  if (r.opening_px && !(*r.opening_px >= 0))
    throw UsageError("--opening expects a number >= 0 (px), got " + std::to_string(*r.opening_px));
}

void applyExecuteGripper(const ExecuteRequest& r, ParameterSet& set) {
  if (r.gripper.empty()) return;
  GraspParams gp = GraspParams::fromParameters(set);
  const GripperProfile profile = loadGripperProfile(r.gripper);
  if (profile.unit == LengthUnit::Mm && !(r.px_per_mm > 0))
    throw InputError(r.gripper,
                     "the gripper is in mm: give the image scale with --px-per-mm S "
                     "(focal_px / depth_mm)");
  applyGripper(profile, gp, r.px_per_mm);
  gp.toParameters(set);
}

ExecuteRun executeOnPerception(const ExecuteRequest& r, const PerceptionResult& per, const ParameterSet& set,
                               const std::string& image) {
  const std::string label = image.empty() ? "<image>" : image;
  const GraspParams gp = GraspParams::fromParameters(set);
  const ExecutionParams ep = ExecutionParams::fromParameters(set);
  const ObjectDescription* obj = per.selectedObject();
  if (!obj) throw InputError(label, "no object to grasp: " + per.message);
  const GraspSearchResult search = GraspSearch(gp).search(*obj);
  ExecutedGraspSource src;
  const ExecutionGrasp g = chooseGrasp(r, *obj, search, gp, label, src);
  ExecuteRun run{executeGrasp(*obj, g, gp, ep, r.cancel), src, ep, {}};
  run.document = executionJson(run.execution, src, gp, ep, r.trace);
  run.document["file"] = image.empty() ? nlohmann::json(nullptr) : nlohmann::json(image);
  if (!r.gripper.empty()) run.document["gripper"]["file"] = r.gripper;
  return run;
}

}  // namespace gw::cli
