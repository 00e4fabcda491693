// grasp-cli execute IMAGE [--grasp N | --grasp-center U,V --grasp-angle DEG] [--opening PX]
//   [--friction MU] [--samples N --seed S] [--gripper FILE [--px-per-mm S]] [--json FILE|-]:
// perception + grasp search as `grasp-cli search`, then the planar execution
// simulator (core/execution) closes the gripper on the chosen grasp.
#include <iostream>
#include <opencv2/core/utils/logger.hpp>

#include "command.hpp"
#include "common/error.hpp"
#include "common/image_file.hpp"
#include "execute_report.hpp"
#include "execution/grasp_execution.hpp"
#include "grasp/grasp_search.hpp"
#include "grasp/gripper_profile.hpp"
#include "options.hpp"
#include "perception/perception.hpp"

namespace gw::cli {
namespace {

struct ExecuteOptions {
  std::vector<std::string> images;
  std::string json, gripper, center;
  long grasp = -1;
  double angle_deg = 0, opening_px = -1, px_per_mm = 0;
  bool trace = false;
  CLI::Option *angle_opt = nullptr, *opening_opt = nullptr;
  std::unique_ptr<ParameterOptions> params;
};

ParameterSet executeParameters() {
  ParameterSet set = perceptionGraspParameters();
  set.add(ExecutionParams::specs());
  return set;
}

/// The grasp to execute: a search candidate, or the one given by centre and angle.
ExecutionGrasp chooseGrasp(const ExecuteOptions& o, const ObjectDescription& obj,
                           const GraspSearchResult& search, const GraspParams& gp, const std::string& image,
                           ExecutedGraspSource& src) {
  ExecutionGrasp g;
  if (!o.center.empty()) {
    const std::vector<double> c = numberList("--grasp-center", o.center);
    if (c.size() != 2) throw UsageError("--grasp-center expects U,V (two numbers), got '" + o.center + "'");
    g.center_px = {c[0], c[1]};
    g.angle_deg = o.angle_deg;
    g.opening_px = preGraspOpening(ExecutionObject::fromDescription(obj), g.center_px, g.angle_deg, gp);
    src = {"given", -1};
  } else {
    if (search.grasps.empty())
      throw InputError(image, "the grasp search found no candidate (" + search.message +
                                  "): give one with --grasp-center U,V --grasp-angle DEG");
    long i = o.grasp >= 0 ? o.grasp : (search.selected >= 0 ? search.selected : 0);
    if (i >= static_cast<long>(search.grasps.size()))
      throw UsageError("--grasp " + std::to_string(i) + ": the search found " +
                       std::to_string(search.grasps.size()) + " candidates on " + image + " (0 to " +
                       std::to_string(search.grasps.size() - 1) + ")");
    g = executionGraspOf(search.grasps[static_cast<std::size_t>(i)], gp);
    src = {"search", i};
  }
  if (o.opening_px >= 0) g.opening_px = o.opening_px;
  return g;
}

void checkOptions(const ExecuteOptions& o) {
  if (!o.center.empty() && o.grasp >= 0) throw UsageError("--grasp and --grasp-center exclude each other");
  if (!o.center.empty() && o.angle_opt->count() == 0)
    throw UsageError("--grasp-center needs --grasp-angle DEG");
  if (o.center.empty() && o.angle_opt->count() > 0)
    throw UsageError("--grasp-angle needs --grasp-center U,V");
  if (o.opening_opt->count() > 0 && !(o.opening_px >= 0))
    throw UsageError("--opening expects a number >= 0 (px), got " + std::to_string(o.opening_px));
}

int runExecute(const ExecuteOptions& o) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  if (o.params->listRequested()) {
    o.params->print(std::cout);
    return 0;
  }
  requirePositionals(o.images, 1, "missing IMAGE", "one IMAGE");
  checkOptions(o);
  const std::string& image_path = o.images[0];
  ParameterSet set = executeParameters();
  o.params->apply(set);
  GraspParams gp = GraspParams::fromParameters(set);
  if (!o.gripper.empty()) {
    const GripperProfile profile = loadGripperProfile(o.gripper);
    if (profile.unit == LengthUnit::Mm && !(o.px_per_mm > 0))
      throw InputError(o.gripper,
                       "the gripper is in mm: give the image scale with --px-per-mm S "
                       "(focal_px / depth_mm)");
    applyGripper(profile, gp, o.px_per_mm);
    gp.toParameters(set);
  }
  const ExecutionParams ep = ExecutionParams::fromParameters(set);
  const PerceptionResult per = perceive(readImageFile(image_path), PerceptionParams::fromParameters(set));
  const ObjectDescription* obj = per.selectedObject();
  if (!obj) throw InputError(image_path, "no object to grasp: " + per.message);
  const GraspSearchResult search = GraspSearch(gp).search(*obj);
  ExecutedGraspSource src;
  const ExecutionGrasp g = chooseGrasp(o, *obj, search, gp, image_path, src);
  const GraspExecution ex = executeGrasp(*obj, g, gp, ep);
  if (!o.json.empty()) {
    nlohmann::json j = executionJson(ex, src, gp, ep, o.trace);
    j["file"] = image_path;
    if (!o.gripper.empty()) j["gripper"]["file"] = o.gripper;
    writeOutput(o.json, j.dump(2) + "\n");
  }
  if (o.json != "-") printExecutionSummary(std::cout, image_path, ex, src, ep);
  return 0;
}

Runner defineExecute(CLI::App& app) {
  auto o = std::make_shared<ExecuteOptions>();
  app.add_option("IMAGE", o->images, "the image (PNG, JPEG, PGM, GIF, ...)");
  app.add_option("--grasp", o->grasp,
                 "execute the search's candidate N (0 = best; default: the selected one)")
      ->type_name("N")
      ->check(integerText());
  app.add_option("--grasp-center", o->center, "execute the grasp centred at U,V (px) instead of a candidate")
      ->type_name("U,V");
  o->angle_opt =
      app.add_option("--grasp-angle", o->angle_deg,
                     "with --grasp-center: closing direction, deg from +u towards +v (as angle_deg)")
          ->type_name("DEG")
          ->check(numberText());
  o->opening_opt = app.add_option("--opening", o->opening_px,
                                  "pre-grasp opening (px; default: contact distance + 2 clearance_px)")
                       ->type_name("PX")
                       ->check(numberText());
  app.add_option("--gripper", o->gripper,
                 "gripper profile (samples/grippers/*.json): stroke, jaw width, clearance")
      ->type_name("FILE");
  app.add_option("--px-per-mm", o->px_per_mm, "image scale for a gripper in mm (focal_px / depth_mm)")
      ->type_name("S")
      ->check(numberText());
  app.add_option("--json", o->json, "write the result as JSON to FILE (- for stdout)")->type_name("FILE|-");
  app.add_flag("--trace", o->trace, "with --json: include every simulation step");
  o->params = std::make_unique<ParameterOptions>(app, executeParameters().specs());
  o->params->alias("friction", "friction_mu");
  o->params->alias("samples", "robust_samples");
  o->params->alias("seed", "robust_seed");
  return [o] { return runExecute(*o); };
}

const Registration reg{"execute",
                       "perception + grasp search, then close the gripper on a grasp: the planar execution "
                       "simulator's trace and verdict (holds, slips, blocked, misses)",
                       &defineExecute};

}  // namespace
}  // namespace gw::cli
