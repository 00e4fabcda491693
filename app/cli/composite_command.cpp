// grasp-cli composite --silhouettes DIR --floors DATASET --out DIR: a Jacquard-format dataset of
// silhouettes painted onto real floors (core/evaluation/composite_scene.hpp), for
// `grasp-cli eval` on shapes and colours nobody tuned on.
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "common/error.hpp"
#include "common/image_file.hpp"
#include "evaluation/composite_scene.hpp"
#include "evaluation/jacquard_dataset.hpp"
#include "options.hpp"
#include "sources/image_sources.hpp"

namespace gw::cli {
namespace {

struct CompositeCliOptions {
  std::string silhouettes, floors, floors_matching, out;
  long views = 60, seed = 1, truth_grasps = 5;
  bool quiet = false;
  std::unique_ptr<ParameterOptions> params;
};

/// The folder's image files (listImageFiles: natural order, GIF included).
std::vector<std::string> silhouetteFiles(const std::string& dir) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir, "not a folder of silhouette images");
  std::vector<std::string> files = listImageFiles(dir);
  if (files.empty()) throw InputError(dir, "holds no image file (png, jpg, bmp, tif, pgm, ppm, webp, gif)");
  return files;
}

/// The floors of the dataset's views that have a mask (and whose name holds `matching`).
std::vector<cv::Mat3b> floorsOf(const std::string& dataset, const std::string& matching) {
  std::vector<cv::Mat3b> floors;
  for (const DatasetView& v : listJacquardViews(dataset)) {
    if (v.mask_path.empty() || v.name.find(matching) == std::string::npos) continue;
    const cv::Mat rgb = readImageFile(v.rgb_path);
    if (rgb.type() != CV_8UC3) throw InputError(v.rgb_path, "not an 8-bit colour image");
    floors.push_back(floorWithoutObject(rgb, readImageFile(v.mask_path, ImageReadMode::Gray8)));
  }
  if (floors.empty())
    throw InputError(dataset,
                     "no view with a mask" + (matching.empty() ? "" : " matching \"" + matching + "\""));
  return floors;
}

int runComposite(const CompositeCliOptions& o) {
  if (o.params->listRequested()) {
    o.params->print(std::cout);
    return 0;
  }
  if (o.silhouettes.empty() || o.floors.empty() || o.out.empty())
    throw UsageError("expected --silhouettes DIR, --floors DATASET and --out DIR");
  if (o.views < 1 || o.views > 100000) throw UsageError("--views must be in [1, 100000]");
  if (o.seed < 0) throw UsageError("--seed must be >= 0");
  if (o.truth_grasps < 1 || o.truth_grasps > 100) throw UsageError("--truth-grasps must be in [1, 100]");
  ParameterSet set = perceptionGraspParameters();
  o.params->apply(set);
  PredictorOptions predictor;
  predictor.perception = PerceptionParams::fromParameters(set);
  predictor.grasp = GraspParams::fromParameters(set);
  CompositeDatasetOptions co;
  co.views = static_cast<int>(o.views);
  co.seed = static_cast<std::uint64_t>(o.seed);
  co.truth_grasps = static_cast<int>(o.truth_grasps);
  const std::vector<cv::Mat3b> floors = floorsOf(o.floors, o.floors_matching);
  const int n = writeCompositeDataset(silhouetteFiles(o.silhouettes), floors, o.out, co, predictor);
  if (!o.quiet)
    std::cout << "wrote " << n << " composite views (" << floors.size() << " floors) to " << o.out
              << "; score them with: grasp-cli eval " << o.out << " --format jacquard\n";
  return 0;
}

Runner defineComposite(CLI::App& app) {
  auto o = std::make_shared<CompositeCliOptions>();
  app.add_option("--silhouettes", o->silhouettes,
                 "folder of binary silhouette images (GIF, PNG, ...; object > 127)")
      ->type_name("DIR");
  app.add_option("--floors", o->floors, "Jacquard-format dataset whose views (with masks) give the floors")
      ->type_name("DATASET");
  app.add_option("--floors-matching", o->floors_matching, "only the floor views whose name holds TEXT")
      ->type_name("TEXT");
  app.add_option("--out", o->out, "output folder (created)")->type_name("DIR");
  app.add_option("--views", o->views, "views to write (default 60)")->type_name("N")->check(integerText());
  app.add_option("--seed", o->seed, "view i uses seed + i (default 1)")->type_name("S")->check(integerText());
  app.add_option("--truth-grasps", o->truth_grasps,
                 "ground truth per view: the K best grasps found from the true mask (default 5)")
      ->type_name("K")
      ->check(integerText());
  app.add_flag("--quiet", o->quiet, "no summary line");
  o->params = std::make_unique<ParameterOptions>(app, perceptionGraspParameters().specs());
  return [o] { return runComposite(*o); };
}

const Registration compositeCommand{"composite",
                                    "write a Jacquard-format dataset of silhouettes painted onto real floors "
                                    "(for grasp-cli eval)",
                                    &defineComposite};

}  // namespace
}  // namespace gw::cli
