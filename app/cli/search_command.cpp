// grasp-cli search IMAGE [options]: primary visual perception + grasp search
// (thesis 4.2 and 5.2) on one image; JSON result, overlay, timing.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <opencv2/core/utils/logger.hpp>
#include <thread>

#include "command.hpp"
#include "common/error.hpp"
#include "common/file_io.hpp"
#include "common/image_file.hpp"
#include "common/opencv_io.hpp"
#include "evaluation/batch_search.hpp"
#include "evaluation/image_search.hpp"
#include "grasp/grasp_drawing.hpp"
#include "grasp/grasp_search.hpp"
#include "grasp_json.hpp"
#include "options.hpp"
#include "perception/perception.hpp"

namespace gw::cli {
namespace {

/// Short option -> parameter name.
const std::map<std::string, std::string>& aliases() {
  static const std::map<std::string, std::string> a = {
      {"alpha", "alpha_deg"},
      {"beta", "beta_deg"},
      {"gamma", "gamma_px"},
      {"finger-width", "finger_width_px"},
      {"min-opening", "min_opening_px"},
      {"max-opening", "max_opening_px"},
      {"curvature", "curvature_function"},
      {"method", "threshold_method"},
      {"polarity", "object_polarity"},
      {"sigma", "smoothing_sigma_px"},
      {"m", "sampling_m"},
      {"min-area", "min_object_area_px2"},
      {"select", "object_selection"},
  };
  return a;
}

struct SearchOptions {
  std::vector<std::string> images;
  std::string json, overlay, mask;
  long repeat = 1, jobs = 0, top_k = 5;
  bool repeat_given = false, exhaustive = false, no_holes = false, all_grasps = false;
  std::unique_ptr<ParameterOptions> params;
};

void writeOverlay(const std::string& path, const cv::Mat& image, const PerceptionResult& per,
                  const GraspSearchResult& search, bool all_grasps) {
  cv::Mat canvas = toBgrCanvas(image);
  if (const ObjectDescription* o = per.selectedObject()) {
    GraspDrawOptions opt;
    opt.all_grasps = all_grasps;
    drawGraspSearch(canvas, *o, search, opt);
  }
  std::string ext = std::filesystem::path(path).extension().string();
  if (ext.empty()) ext = ".png";
  std::vector<uchar> buf;
  bool ok = false;
  try {
    ok = encodeImageBytes(ext, canvas, buf);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw InputError(path, "cannot encode the overlay as '" + ext + "' (use .png)");
  writeFileAtomic(path, std::string(buf.begin(), buf.end()));
}

/// The segmentation's binary mask (255 = object class), as the binary viewer shows it.
void writeMask(const std::string& path, const PerceptionResult& per) {
  if (per.binarization.mask.empty()) throw InputError(path, "no mask to write: the image was not segmented");
  std::vector<uchar> buf;
  if (!encodeImageBytes(".png", per.binarization.mask, buf))
    throw InputError(path, "cannot encode the mask as PNG");
  writeFileAtomic(path, std::string(buf.begin(), buf.end()));
}

/// The parameter set of a search command line.
ParameterSet commandParameters(const SearchOptions& opt) {
  ParameterSet set = rankingParameters();
  opt.params->apply(set);
  if (opt.exhaustive) set.set("exhaustive_refinement", true);
  if (opt.no_holes) set.set("use_holes", false);
  return set;
}

/// Several images or folders: one JSON line per image, in order, computed on --jobs threads.
int runBatchSearch(const SearchOptions& opt) {
  if (!opt.overlay.empty()) throw UsageError("--overlay takes one IMAGE, not a batch");
  if (!opt.mask.empty()) throw UsageError("--mask takes one IMAGE, not a batch");
  if (opt.top_k < 0 || opt.top_k > 1000000)
    throw UsageError("--top-k expects an integer >= 0, got " + std::to_string(opt.top_k));
  const ParameterSet set = commandParameters(opt);
  BatchSearchOptions bo;
  bo.settings = ImageSearchSettings::fromParameters(set);
  bo.jobs = opt.jobs > 0 ? static_cast<int>(opt.jobs)
                         : std::min(2, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  const std::vector<std::string> files = expandImageArguments(opt.images);
  // Each result is formatted on the worker thread that computed it.
  std::vector<std::string> rows(files.size());
  const std::size_t max_grasps =
      opt.all_grasps ? static_cast<std::size_t>(-1) : static_cast<std::size_t>(opt.top_k);
  bo.on_result = [&rows, &bo, max_grasps](std::size_t i, const BatchSearchResult& r) {
    nlohmann::json j;
    if (!r.error.empty()) {
      j = {{"file", r.file}, {"status", "input_error"}, {"message", r.error}};
    } else {
      j = searchJson(r.perception, r.search, bo.settings.grasp, false, max_grasps);
      j["objects_found"] = objectGraspsJson(r.objects, bo.settings.grasp);
      j["file"] = r.file;
      j["time_us"] = r.time_us;
    }
    rows[i] = j.dump() + "\n";
  };
  const std::vector<BatchSearchResult> results = searchImages(files, bo);
  std::string lines;
  int bad = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (!results[i].error.empty()) {
      ++bad;
      std::cerr << "grasp-cli search: " << results[i].error << "\n";
    }
    lines += rows[i];
  }
  writeOutput(opt.json.empty() ? "-" : opt.json, lines);
  return bad > 0 ? 2 : 0;
}

int runSearch(const SearchOptions& opt) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  if (opt.params->listRequested()) {
    opt.params->print(std::cout);
    return 0;
  }
  if (opt.images.size() > 1 || (opt.images.size() == 1 && std::filesystem::is_directory(opt.images[0])))
    return runBatchSearch(opt);
  requirePositionals(opt.images, 1, "missing IMAGE", "one IMAGE");
  const std::string image_path = opt.images[0];
  const ParameterSet set = commandParameters(opt);
  if (opt.repeat < 1 || opt.repeat > 1000000)
    throw UsageError("--repeat expects an integer >= 1, got " + std::to_string(opt.repeat));
  const long repeat = opt.repeat;
  const ImageSearchSettings settings = ImageSearchSettings::fromParameters(set);
  const GraspParams& gp = settings.grasp;

  const cv::Mat image = readImageFile(image_path);
  PerceptionResult per;
  GraspSearchResult search;
  std::vector<double> times_us;
  times_us.reserve(static_cast<std::size_t>(repeat));
  for (long i = 0; i < repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    per = perceive(image, settings.perception);
    search = searchPerceived(image, per, settings);
    times_us.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  std::vector<double> sorted = times_us;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
  const double median_us = sorted[sorted.size() / 2];

  nlohmann::json j = searchJson(per, search, gp);
  j["file"] = image_path;
  j["parameters"] = set.toJson();
  j["time_us"] = median_us;
  if (!opt.json.empty()) writeOutput(opt.json, j.dump(2) + "\n");
  if (!opt.overlay.empty()) writeOverlay(opt.overlay, image, per, search, opt.all_grasps);
  if (!opt.mask.empty()) writeMask(opt.mask, per);
  if (opt.json.empty()) {
    std::cout << image_path << ": " << j["status"].get<std::string>() << " ("
              << j["grasp_status"].get<std::string>() << "), " << per.objects.size() << " objects, "
              << search.grasps.size() << " grasps";
    if (const Grasp* g = search.selectedGrasp())
      std::cout << ", selected " << name(g->type) << " (" << g->p1_px.x << ", " << g->p1_px.y << ") - ("
                << g->p2_px.x << ", " << g->p2_px.y << ") quality " << g->eval.quality;
    std::cout << "\n";
  }
  if (opt.repeat_given) std::cerr << "median_us: " << median_us << "\n";
  return 0;
}

Runner defineSearch(CLI::App& app) {
  auto o = std::make_shared<SearchOptions>();
  app.add_option("IMAGE", o->images,
                 "the image (PNG, JPEG, PGM, GIF, ...); several images or folders: one JSON line per image");
  app.add_option("--jobs", o->jobs, "batch: threads over the images (default: min(2, cores))")
      ->check(integerText());
  app.add_option("--json", o->json, "write the result as JSON to FILE (- for stdout)")->type_name("FILE|-");
  app.add_option("--overlay", o->overlay, "draw the contours and the selected grasp on the image, write PNG")
      ->type_name("FILE.png");
  app.add_option("--mask", o->mask, "write the segmentation's binary mask (255 = object class) as PNG")
      ->type_name("FILE.png");
  app.add_flag("--all-grasps", o->all_grasps,
               "with --overlay: draw every candidate, not only the selected; batch: write every candidate");
  app.add_option("--top-k", o->top_k,
                 "batch: write the K best candidates per image (default 5; --all-grasps: all)")
      ->type_name("K")
      ->check(integerText());
  CLI::Option* rep = app.add_option("--repeat", o->repeat, "run N times, print the median time (median_us)")
                         ->type_name("N")
                         ->check(integerText());
  app.add_flag("--exhaustive", o->exhaustive, "same as --param exhaustive_refinement=true");
  app.add_flag("--no-holes", o->no_holes, "same as --param use_holes=false");
  o->params = std::make_unique<ParameterOptions>(app, rankingParameters().specs());
  for (const auto& [a, n] : aliases()) o->params->alias(a, n);
  o->params->alias("threshold", "manual_threshold",
                   [](ParameterSet& set) { set.set("threshold_method", std::string("manual")); });
  return [o, rep] {
    o->repeat_given = rep->count() > 0;
    return runSearch(*o);
  };
}

const Registration searchCommand{
    "search",
    "perception + grasp search (thesis 4.2, 5.2) on one image, or on several images / "
    "folders (JSON lines)",
    &defineSearch};

}  // namespace
}  // namespace gw::cli
