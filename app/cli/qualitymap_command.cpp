// grasp-cli qualitymap IMAGE|SCENE [--json FILE|-] [--png FILE]: the quality
// of every pair of contour points of the selected object (grasp/quality_map.hpp),
// the exhaustive optimum over all pairs, the grasp search's choice and the
// ratio of their qualities and times.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgproc.hpp>

#include "command.hpp"
#include "common/error.hpp"
#include "common/file_io.hpp"
#include "common/image_file.hpp"
#include "common/opencv_io.hpp"
#include "grasp/quality_map_drawing.hpp"
#include "grasp_json.hpp"
#include "options.hpp"
#include "perception/perception.hpp"
#include "result_json.hpp"
#include "simulation/simulated_world.hpp"

namespace gw::cli {
namespace {

struct QualityMapOptionsCli {
  std::vector<std::string> inputs;
  std::string json, png;
  long max_samples = 300, cell_px = 2, max_side_px = 0;
  std::unique_ptr<ParameterOptions> params;
};

bool isScene(const std::string& path) {
  return path == "builtin" || std::filesystem::path(path).extension() == ".json";
}

/// The image to perceive: the file, or the left image of the scene's first frame.
cv::Mat loadInput(const std::string& path) {
  if (isScene(path)) {
    SimulatedWorld world(path == "builtin" ? builtinScene() : loadScene(path));
    return world.renderCurrent().left;
  }
  return readImageFile(path, ImageReadMode::Gray8);  // names the file and the problem; GIF too
}

int runQualityMap(const QualityMapOptionsCli& opt) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  if (opt.params->listRequested()) {
    opt.params->print(std::cout);
    return 0;
  }
  requirePositionals(opt.inputs, 1, "missing IMAGE or SCENE", "one IMAGE or SCENE");
  if (opt.max_samples < 2 || opt.max_samples > 4000)
    throw UsageError("--max-samples expects 2..4000, got " + std::to_string(opt.max_samples));
  if (opt.cell_px < 1 || opt.cell_px > 16)
    throw UsageError("--cell expects 1..16, got " + std::to_string(opt.cell_px));
  if (opt.max_side_px < 0 || opt.max_side_px > 100000)
    throw UsageError("--max-side expects 0..100000 px, got " + std::to_string(opt.max_side_px));
  const std::string& path = opt.inputs[0];
  ParameterSet set = perceptionGraspParameters();
  opt.params->apply(set);
  const GraspParams gp = GraspParams::fromParameters(set);
  cv::Mat input = loadInput(path);
  const int side = std::max(input.cols, input.rows);
  if (opt.max_side_px > 0 && side > opt.max_side_px) {  // area-averaged, as a thumbnail
    const double f = static_cast<double>(opt.max_side_px) / side;
    cv::resize(input, input, cv::Size(), f, f, cv::INTER_AREA);
  }
  const PerceptionResult per = perceive(input, PerceptionParams::fromParameters(set));
  const ObjectDescription* obj = per.selectedObject();
  if (!obj) throw InputError(path, "no object found" + (per.message.empty() ? "" : ": " + per.message));
  QualityMapOptions mo;
  mo.max_samples = static_cast<int>(opt.max_samples);
  const QualityMap m = computeQualityMap(*obj, gp, mo);
  nlohmann::json j = qualityMapJson(m, *obj, gp);
  j["file"] = path;
  if (!opt.json.empty()) writeOutput(opt.json, j.dump(2) + "\n");
  if (!opt.png.empty()) {
    std::vector<uchar> buf;
    if (!encodeImageBytes(".png", renderQualityMap(m, static_cast<int>(opt.cell_px)), buf))
      throw InputError(opt.png, "cannot encode the map as PNG");
    writeFileAtomic(opt.png, std::string(buf.begin(), buf.end()));
  }
  if (opt.json != "-") {
    const Grasp* s = m.search.selectedGrasp();
    std::cout << path << ": " << m.samples.size() << " samples (step " << m.step << "), " << m.pairs_evaluated
              << " pairs; optimum "
              << (m.optimum.found ? std::to_string(m.optimum.eval.quality) : std::string("none"))
              << ", search " << (s ? std::to_string(s->eval.quality) : std::string("none")) << " (ratio "
              << m.qualityRatio() << "); exhaustive " << m.exhaustive_ms << " ms, search " << m.search_ms
              << " ms\n";
  }
  return 0;
}

Runner defineQualityMap(CLI::App& app) {
  auto o = std::make_shared<QualityMapOptionsCli>();
  app.add_option("INPUT", o->inputs, "an image (PNG, PGM, ...) or a scene (SCENE.json or \"builtin\")");
  app.add_option("--json", o->json, "write the map summary as JSON to FILE (- for stdout)")
      ->type_name("FILE|-");
  app.add_option("--png", o->png, "write the heat map as PNG")->type_name("FILE.png");
  app.add_option("--max-samples", o->max_samples, "map rows/columns at most (the step follows)")
      ->type_name("N")
      ->check(integerText());
  app.add_option("--max-side", o->max_side_px,
                 "shrink the image so that its longer side is at most PX (0: as is)")
      ->type_name("PX")
      ->check(integerText());
  app.add_option("--cell", o->cell_px, "pixels per map cell in the PNG")
      ->type_name("PX")
      ->check(integerText());
  o->params = std::make_unique<ParameterOptions>(app, perceptionGraspParameters().specs());
  return [o] { return runQualityMap(*o); };
}

const Registration qualitymapCommand{
    "qualitymap", "quality of every pair of contour points, exhaustive optimum vs the grasp search",
    &defineQualityMap};

}  // namespace
}  // namespace gw::cli
