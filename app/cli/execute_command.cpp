// grasp-cli execute IMAGE [--grasp N | --grasp-center U,V --grasp-angle DEG] [--opening PX]
//   [--friction MU] [--samples N --seed S] [--gripper FILE [--px-per-mm S]] [--json FILE|-]:
// perception + grasp search as `grasp-cli search`, then the planar execution
// simulator (core/execution) closes the gripper on the chosen grasp.
#include <iostream>
#include <opencv2/core/utils/logger.hpp>

#include "command.hpp"
#include "common/error.hpp"
#include "common/image_file.hpp"
#include "execute_run.hpp"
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

/// The request of the command line, checked (checkExecuteRequest) before --grasp-center's
/// text is parsed, so an inconsistent request is reported first.
ExecuteRequest requestOf(const ExecuteOptions& o) {
  ExecuteRequest r;
  r.grasp = o.grasp;
  if (!o.center.empty()) r.center_px = cv::Point2d();
  if (o.angle_opt->count() > 0) r.angle_deg = o.angle_deg;
  if (o.opening_opt->count() > 0) r.opening_px = o.opening_px;
  r.gripper = o.gripper;
  r.px_per_mm = o.px_per_mm;
  r.trace = o.trace;
  checkExecuteRequest(r);
  if (!o.center.empty()) {
    const std::vector<double> c = numberList("--grasp-center", o.center);
    if (c.size() != 2) throw UsageError("--grasp-center expects U,V (two numbers), got '" + o.center + "'");
    r.center_px = cv::Point2d(c[0], c[1]);
  }
  return r;
}

int runExecute(const ExecuteOptions& o) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  if (o.params->listRequested()) {
    o.params->print(std::cout);
    return 0;
  }
  requirePositionals(o.images, 1, "missing IMAGE", "one IMAGE");
  const ExecuteRequest request = requestOf(o);
  const std::string& image_path = o.images[0];
  ParameterSet set = executeParameters();
  o.params->apply(set);
  applyExecuteGripper(request, set);
  const PerceptionResult per = perceive(readImageFile(image_path), PerceptionParams::fromParameters(set));
  const ExecuteRun run = executeOnPerception(request, per, set, image_path);
  if (!o.json.empty()) writeOutput(o.json, run.document.dump(2) + "\n");
  if (o.json != "-") printExecutionSummary(std::cout, image_path, run.execution, run.source, run.params);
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

const Registration executeCommand{
    "execute",
    "perception + grasp search, then close the gripper on a grasp: the planar execution "
    "simulator's trace and verdict (holds, slips, blocked, misses)",
    &defineExecute};

}  // namespace
}  // namespace gw::cli
