// grasp-cli eval DATASET --format jacquard: the built-in grasp benchmark
// (core/evaluation): every view in one process, one row per view, a summary.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <opencv2/core/utils/logger.hpp>
#include <thread>

#include "command.hpp"
#include "common/error.hpp"
#include "common/file_io.hpp"
#include "common/image_file.hpp"
#include "common/opencv_io.hpp"
#include "eval_report.hpp"
#include "evaluation/evaluation_drawing.hpp"
#include "evaluation/grasp_evaluation.hpp"
#include "evaluation/leave_one_object_out.hpp"
#include "grasp/gripper_profile.hpp"
#include "grasp_json.hpp"
#include "options.hpp"
#include "result_json.hpp"

namespace gw::cli {
namespace {

void writeFailures(const std::string& dir, const std::vector<DatasetView>& views,
                   const std::vector<ViewEvaluation>& rows, const EvaluationOptions& opt) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, "cannot create the folder: " + ec.message());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].success_top1 || rows[i].status == "input_error") continue;
    const cv::Mat image = readImageFile(views[i].rgb_path);
    cv::Mat1b mask;
    if (!views[i].mask_path.empty()) mask = readImageFile(views[i].mask_path, ImageReadMode::Gray8) > 127;
    std::vector<uchar> png;
    encodeImageBytes(".png", evaluationOverlay(image, rows[i], mask, opt.metric), png);
    writeFileAtomic((std::filesystem::path(dir) / (rows[i].name + "_failure.png")).string(),
                    std::string(png.begin(), png.end()));
  }
}

struct EvalCliOptions {
  std::vector<std::string> dataset;
  std::string format = "jacquard", input = "rgb", predictor = "workbench", json, csv, failures, preset;
  std::string gripper, grid, choose_by = "iou";
  long top_k = 5, jobs = 0;
  bool quiet = false, leave_one_object_out = false;
  std::unique_ptr<ParameterOptions> params;
};

void progressBar(int done, int total);

/// Views that could not be evaluated (an unreadable image, a missing mask) are rows scored 0;
/// they are said on stderr, and when no view at all could be evaluated the run is an error
/// naming the dataset and the first view's problem (exit 2), not a table of zeros.
void reportInputErrors(const std::string& dataset, int errors, int evaluations, const std::string& first) {
  if (errors == 0) return;
  if (errors == evaluations)
    throw InputError(dataset, "no view could be evaluated (" + std::to_string(errors) + " of " +
                                  std::to_string(evaluations) + "); the first: " + first);
  std::fprintf(stderr,
               "grasp-cli eval: %d of %d view evaluations could not be made (scored 0); the first: %s\n",
               errors, evaluations, first.c_str());
}

void writeLeaveOneObjectOut(const EvalCliOptions& o, const LeaveOneObjectOutResult& r) {
  const auto choice = [&r](int g) {
    return g >= 0 ? r.points[static_cast<std::size_t>(g)] : std::string("-");
  };
  if (o.json != "-") {
    std::printf("%-64s %8s %6s %6s %6s\n", "grid point (every view)", "seg_iou", "top1", "topk", "errors");
    for (std::size_t g = 0; g < r.points.size(); ++g)
      std::printf("%-64.64s %8.3f %5.0f%% %5.0f%% %6d\n", r.points[g].c_str(), r.point_scores[g].iou,
                  100 * r.point_scores[g].top1, 100 * r.point_scores[g].topk, r.point_scores[g].input_errors);
    std::printf("chosen by %s\n", o.choose_by == "iou" ? "mean segmentation IoU" : "top-1, then top-k");
    std::printf("%-34s %5s %8s %8s %7s %7s  %s\n", "object (held out)", "views", "iou_out", "iou_all",
                "top1_out", "top1_all", "chosen on the other objects");
    for (const LeaveOneObjectOutRow& x : r.rows)
      std::printf("%-34.34s %5d %8.3f %8.3f %7.0f%% %7.0f%%  %s\n", x.object.c_str(), x.held_out.views,
                  x.held_out.iou, x.all_in.iou, 100 * x.held_out.top1, 100 * x.all_in.top1,
                  choice(x.held_out_choice).c_str());
    std::printf(
        "summary: held out IoU %.3f, top-1 %.0f%%, top-%ld %.0f%%; all in (%s) IoU %.3f, top-1 %.0f%%, "
        "top-%ld %.0f%%\n",
        r.held_out.iou, 100 * r.held_out.top1, o.top_k, 100 * r.held_out.topk,
        r.rows.empty() ? "-" : choice(r.rows.front().all_in_choice).c_str(), r.all_in.iou,
        100 * r.all_in.top1, o.top_k, 100 * r.all_in.topk);
  }
  if (o.json.empty()) return;
  const auto score = [](const ObjectScore& s) {
    return nlohmann::json{{"views", s.views},
                          {"segmentation_iou", s.iou},
                          {"top1", s.top1},
                          {"topk", s.topk},
                          {"input_errors", s.input_errors}};
  };
  nlohmann::json points = nlohmann::json::array();
  for (std::size_t g = 0; g < r.points.size(); ++g)
    points.push_back({{"point", r.points[g]}, {"score", score(r.point_scores[g])}});
  nlohmann::json j = {{"dataset", o.dataset[0]},   {"grid", points},
                      {"choose_by", o.choose_by},  {"held_out", score(r.held_out)},
                      {"all_in", score(r.all_in)}, {"objects", nlohmann::json::array()}};
  for (const LeaveOneObjectOutRow& x : r.rows)
    j["objects"].push_back({{"object", x.object},
                            {"held_out_choice", choice(x.held_out_choice)},
                            {"all_in_choice", choice(x.all_in_choice)},
                            {"held_out", score(x.held_out)},
                            {"all_in", score(x.all_in)}});
  writeOutput(o.json, j.dump(2) + "\n");
}

void progressBar(int done, int total) {
  const int width = 30, filled = total > 0 ? done * width / total : width;
  std::fprintf(stderr, "\r[%s%s] %d/%d", std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(width - filled), '.').c_str(), done, total);
  if (done == total) std::fprintf(stderr, "\n");
}

/// The command line's parameters: --param, --preset, then the gripper profile (px) of --gripper.
void applyCommandLine(const EvalCliOptions& o, ParameterSet& set) {
  o.params->apply(set);
  if (!o.preset.empty()) set.setFromText("quality_preset", o.preset);
  if (o.gripper.empty()) return;
  GraspParams gp = GraspParams::fromParameters(set);
  applyImageGripperProfile(o.gripper, gp);
  gp.toParameters(set);
}

/// The evaluation options of a parameter set (every option but the parameters from `o`).
EvaluationOptions optionsOf(const EvalCliOptions& o, const ParameterSet& set) {
  EvaluationOptions eo;
  eo.predictor.perception = PerceptionParams::fromParameters(set);
  eo.predictor.grasp = GraspParams::fromParameters(set);
  eo.predictor.execution = ExecutionParams::fromParameters(set);
  eo.predictor.ranking = RobustRankingParams::fromParameters(set);
  eo.predictor.input = parseEnum<PredictorInput>(o.input);
  eo.predictor.predictor = parseEnum<GraspPredictor>(o.predictor);
  if (o.top_k < 1) throw UsageError("--top-k expects an integer >= 1");
  eo.top_k = static_cast<int>(o.top_k);
  return eo;
}

EvaluationOptions evalOptions(const EvalCliOptions& o, ParameterSet& set) {
  applyCommandLine(o, set);
  return optionsOf(o, set);
}

void writeReports(const EvalCliOptions& o, const ParameterSet& set, const EvaluationOptions& eo,
                  const std::vector<DatasetView>& views, const std::vector<ViewEvaluation>& rows) {
  if (o.json != "-") {
    std::cout << evaluationTable(rows, summarize(rows), eo.top_k)
              << evaluationGripperLine(eo.predictor.grasp, o.gripper) << std::flush;
  }
  if (!o.json.empty()) writeOutput(o.json, evaluationDocument(o.dataset[0], eo, set, rows).dump(2) + "\n");
  if (!o.csv.empty()) writeOutput(o.csv, evaluationCsv(rows));
  if (!o.failures.empty()) writeFailures(o.failures, views, rows, eo);
}

int runEval(const EvalCliOptions& o) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  if (o.params->listRequested()) {
    o.params->print(std::cout);
    return 0;
  }
  requirePositionals(o.dataset, 1, "missing DATASET", "one DATASET folder");
  if (o.format != "jacquard") throw UsageError("--format '" + o.format + "' is not supported (jacquard)");
  ParameterSet set = rankingParameters();
  const EvaluationOptions eo = evalOptions(o, set);
  const long jobs = o.jobs > 0
                        ? o.jobs
                        : std::min(2L, static_cast<long>(std::max(1u, std::thread::hardware_concurrency())));
  if (jobs > 256) throw UsageError("--jobs expects an integer in [1, 256]");
  const std::vector<DatasetView> views = listJacquardViews(o.dataset[0]);
  const bool bar = ::isatty(2) && !o.quiet;
  if (o.leave_one_object_out) {
    const std::vector<GridAxis> axes = o.grid.empty() ? defaultGrid() : parseGrid(o.grid);
    ParameterSet probe = set;  // a bad name or value fails now, before any view is evaluated
    for (const GridAxis& a : axes)
      for (const std::string& v : a.values) probe.setFromText(a.name, v);
    const auto at = [&o](const ParameterSet& s) { return optionsOf(o, s); };
    const LeaveOneObjectOutResult r =
        leaveOneObjectOut(views, set, axes, at, static_cast<int>(jobs), bar ? progressBar : nullptr,
                          parseEnum<ChoiceCriterion>(o.choose_by));
    writeLeaveOneObjectOut(o, r);
    int errors = 0;
    for (const ObjectScore& p : r.point_scores) errors += p.input_errors;
    reportInputErrors(o.dataset[0], errors, static_cast<int>(views.size() * r.points.size()),
                      r.first_input_error);
    return 0;
  }
  if (!o.grid.empty()) throw UsageError("--grid needs --leave-one-object-out");
  if (o.choose_by != "iou") throw UsageError("--choose-by needs --leave-one-object-out");
  const auto rows = evaluateViews(views, eo, static_cast<int>(jobs), bar ? progressBar : nullptr);
  writeReports(o, set, eo, views, rows);
  int errors = 0;
  std::string first;
  for (const ViewEvaluation& v : rows)
    if (v.status == "input_error" && errors++ == 0) first = v.message;
  reportInputErrors(o.dataset[0], errors, static_cast<int>(rows.size()), first);
  return 0;
}

Runner defineEval(CLI::App& app) {
  auto o = std::make_shared<EvalCliOptions>();
  app.add_option("DATASET", o->dataset, "dataset folder (searched recursively for *_RGB.png + *_grasps.txt)");
  app.add_option("--format", o->format, "dataset format")->check(CLI::IsMember({"jacquard"}));
  app.add_option("--input", o->input, "what the predictor sees: the RGB image or the true mask")
      ->check(CLI::IsMember({"rgb", "mask"}));
  app.add_option("--predictor", o->predictor, "workbench (perception + grasp search) or naive (README rule)")
      ->check(CLI::IsMember({"workbench", "naive"}));
  app.add_option("--top-k", o->top_k, "success when one of the first K grasps matches")->check(integerText());
  app.add_option("--jobs", o->jobs, "threads over the views (default: min(2, cores))")->check(integerText());
  app.add_option("--json", o->json, "write rows + summary as JSON to FILE (- for stdout)")
      ->type_name("FILE|-");
  app.add_option("--csv", o->csv, "write one CSV row per view to FILE (- for stdout)")->type_name("FILE|-");
  app.add_option("--failures", o->failures, "write an overlay PNG of every view failed at top-1 into DIR")
      ->type_name("DIR");
  app.add_option("--preset", o->preset, "quality preset (same as --param quality_preset=...)")
      ->check(CLI::IsMember({"default", "thesis", "mechanics", "custom"}));
  app.add_flag("--quiet", o->quiet, "no progress bar");
  app.add_option("--gripper", o->gripper,
                 "gripper profile in px (samples/grippers/*.json): stroke, jaw, clearance")
      ->type_name("FILE");
  app.add_flag(
      "--leave-one-object-out", o->leave_one_object_out,
      "choose the grid's constants on all objects but one by mean segmentation IoU, score the one left "
      "out; one row per object, held out beside all in");
  app.add_option("--grid", o->grid,
                 "the constants tried: \"name=v1,v2;name2=w1,w2\" (default: object_threshold_sigma x "
                 "cut_smoothness)")
      ->type_name("SPEC");
  app.add_option("--choose-by", o->choose_by,
                 "what --leave-one-object-out chooses the grid point by: iou (mean segmentation IoU) or top1 "
                 "(top-1 success rate, then top-k; for ranking constants with --input mask)")
      ->check(CLI::IsMember(enumChoices<ChoiceCriterion>()));
  o->params = std::make_unique<ParameterOptions>(app, rankingParameters().specs());
  return [o] { return runEval(*o); };
}

const Registration evalCommand{
    "eval", "grasp benchmark on a dataset: success top-1/top-k (rectangle metric), IoU, segmentation",
    &defineEval};

}  // namespace
}  // namespace gw::cli
