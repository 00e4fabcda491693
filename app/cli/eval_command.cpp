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

void progressBar(int done, int total) {
  const int width = 30, filled = total > 0 ? done * width / total : width;
  std::fprintf(stderr, "\r[%s%s] %d/%d", std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(width - filled), '.').c_str(), done, total);
  if (done == total) std::fprintf(stderr, "\n");
}

struct EvalCliOptions {
  std::vector<std::string> dataset;
  std::string format = "jacquard", input = "rgb", predictor = "workbench", json, csv, failures, preset;
  long top_k = 5, jobs = 0;
  bool quiet = false;
  std::unique_ptr<ParameterOptions> params;
};

EvaluationOptions evalOptions(const EvalCliOptions& o, ParameterSet& set) {
  o.params->apply(set);
  if (!o.preset.empty()) set.setFromText("quality_preset", o.preset);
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

void writeReports(const EvalCliOptions& o, const ParameterSet& set, const EvaluationOptions& eo,
                  const std::vector<DatasetView>& views, const std::vector<ViewEvaluation>& rows) {
  if (o.json != "-") std::cout << evaluationTable(rows, summarize(rows), eo.top_k) << std::flush;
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
  const auto rows = evaluateViews(views, eo, static_cast<int>(jobs), bar ? progressBar : nullptr);
  writeReports(o, set, eo, views, rows);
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
  o->params = std::make_unique<ParameterOptions>(app, rankingParameters().specs());
  return [o] { return runEval(*o); };
}

const Registration reg{
    "eval", "grasp benchmark on a dataset: success top-1/top-k (rectangle metric), IoU, segmentation",
    &defineEval};

}  // namespace
}  // namespace gw::cli
