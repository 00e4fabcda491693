// grasp-cli eval DATASET --format jacquard: the built-in grasp benchmark
// (core/evaluation): every view in one process, one row per view, a summary.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <thread>

#include "command.hpp"
#include "common/error.hpp"
#include "common/file_io.hpp"
#include "common/image_file.hpp"
#include "evaluation/evaluation_drawing.hpp"
#include "evaluation/grasp_evaluation.hpp"
#include "grasp_json.hpp"

namespace gw::cli {
namespace {

nlohmann::json rowJson(const ViewEvaluation& r) {
  nlohmann::json top = nlohmann::json::array();
  for (const GraspRectangle& g : r.top) top.push_back(rectangleJson(g));
  return {
      {"view", r.name},
      {"success_top1", r.success_top1},
      {"success_topk", r.success_topk},
      {"iou", r.iou},
      {"angle_error_deg", r.angle_error_deg},
      {"segmentation_iou", r.segmentation_iou >= 0 ? nlohmann::json(r.segmentation_iou) : nlohmann::json()},
      {"time_ms", r.time_ms},
      {"predictions", r.predictions},
      {"status", r.status},
      {"message", r.message},
      {"top", top}};
}

nlohmann::json summaryJson(const EvaluationSummary& s) {
  auto opt = [](double v) { return v >= 0 ? nlohmann::json(v) : nlohmann::json(); };
  return {{"views", s.views},
          {"success_top1", s.success_top1},
          {"success_topk", s.success_topk},
          {"rate_top1", s.rate_top1},
          {"rate_topk", s.rate_topk},
          {"mean_iou", s.mean_iou},
          {"failed_views", s.failed_views},
          {"mean_segmentation_iou", opt(s.mean_segmentation_iou)},
          {"min_segmentation_iou", opt(s.min_segmentation_iou)},
          {"median_time_ms", s.median_time_ms}};
}

std::string csvText(const std::vector<ViewEvaluation>& rows) {
  std::ostringstream o;
  o << "view,success_top1,success_topk,iou,angle_error_deg,segmentation_iou,time_ms,predictions,status\n";
  for (const ViewEvaluation& r : rows)
    o << r.name << "," << r.success_top1 << "," << r.success_topk << "," << r.iou << "," << r.angle_error_deg
      << "," << r.segmentation_iou << "," << r.time_ms << "," << r.predictions << "," << r.status << "\n";
  return o.str();
}

void printTable(const std::vector<ViewEvaluation>& rows, const EvaluationSummary& s, int k) {
  std::printf("%-42s %4s %4s %6s %7s %7s %8s  %s\n", "view", "top1", "topk", "iou", "angle", "seg_iou",
              "time_ms", "status");
  for (const ViewEvaluation& r : rows)
    std::printf("%-42.42s %4s %4s %6.3f %7.1f %7.3f %8.1f  %s\n", r.name.c_str(),
                r.success_top1 ? "yes" : "no", r.success_topk ? "yes" : "no", r.iou, r.angle_error_deg,
                r.segmentation_iou, r.time_ms, r.status.c_str());
  std::printf("summary: %d views, top-1 %d/%d (%.1f%%), top-%d %d/%d (%.1f%%), mean IoU %.3f", s.views,
              s.success_top1, s.views, 100 * s.rate_top1, k, s.success_topk, s.views, 100 * s.rate_topk,
              s.mean_iou);
  if (s.mean_segmentation_iou >= 0)
    std::printf(", segmentation IoU mean %.3f min %.3f", s.mean_segmentation_iou, s.min_segmentation_iou);
  std::printf(", %d without prediction, median %.1f ms/view\n", s.failed_views, s.median_time_ms);
}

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
    cv::imencode(".png", evaluationOverlay(image, rows[i], mask, opt.metric), png);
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

EvaluationOptions evalOptions(const Options& opt, ParameterSet& set) {
  if (opt.has("params")) set.loadFile(opt.get("params"));
  for (const auto& [key, val] : opt.pairs())
    if (key == "param") setParamOption(set, val, " (see grasp-cli search --help-params)");
  if (opt.has("preset")) set.set("quality_preset", opt.get("preset"));
  EvaluationOptions eo;
  eo.predictor.perception = PerceptionParams::fromParameters(set);
  eo.predictor.grasp = GraspParams::fromParameters(set);
  eo.predictor.input = predictorInputFromString(opt.get("input", "rgb"));
  eo.predictor.predictor = graspPredictorFromString(opt.get("predictor", "workbench"));
  eo.top_k = static_cast<int>(opt.getInt("top-k", 5));
  if (eo.top_k < 1) throw UsageError("--top-k expects an integer >= 1");
  return eo;
}

int runEval(const Args& args) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  const Options opt(args, {"quiet"},
                    {"format", "input", "top-k", "jobs", "json", "csv", "failures", "predictor", "param",
                     "params", "preset"});
  if (opt.positional().size() != 1) throw UsageError("expected one DATASET folder");
  if (opt.get("format", "jacquard") != "jacquard")
    throw UsageError("--format '" + opt.get("format") + "' is not supported (jacquard)");
  ParameterSet set(PerceptionParams::specs());
  set.add(GraspParams::specs());
  const EvaluationOptions eo = evalOptions(opt, set);
  const long hw = std::max(1u, std::thread::hardware_concurrency());
  const long jobs = opt.getInt("jobs", std::min(2L, hw));
  if (jobs < 1 || jobs > 256) throw UsageError("--jobs expects an integer in [1, 256]");
  const std::vector<DatasetView> views = listJacquardViews(opt.positional()[0]);
  const bool bar = ::isatty(2) && !opt.has("quiet");
  const auto rows = evaluateViews(views, eo, static_cast<int>(jobs), bar ? progressBar : nullptr);
  const EvaluationSummary sum = summarize(rows);
  if (opt.get("json") != "-") printTable(rows, sum, eo.top_k);
  if (opt.has("json")) {
    nlohmann::json j = {{"dataset", opt.positional()[0]},
                        {"format", "jacquard"},
                        {"input", toString(eo.predictor.input)},
                        {"predictor", toString(eo.predictor.predictor)},
                        {"top_k", eo.top_k},
                        {"summary", summaryJson(sum)},
                        {"parameters", set.toJson()}};
    j["views"] = nlohmann::json::array();
    for (const ViewEvaluation& r : rows) j["views"].push_back(rowJson(r));
    writeOutput(opt.get("json"), j.dump(2) + "\n");
  }
  if (opt.has("csv")) writeOutput(opt.get("csv"), csvText(rows));
  if (opt.has("failures")) writeFailures(opt.get("failures"), views, rows, eo);
  return 0;
}

const Registration reg{
    "eval",
    "DATASET --format jacquard [--input rgb|mask] [--predictor workbench|naive] [--top-k 5] "
    "[--jobs N] [--json FILE|-] [--csv FILE] [--failures DIR] [--preset default|thesis] "
    "[--param NAME=VALUE]... [--params FILE.json] [--quiet]",
    "grasp benchmark on a dataset: success top-1/top-k (rectangle metric), IoU, segmentation", &runEval};

}  // namespace
}  // namespace gw::cli
