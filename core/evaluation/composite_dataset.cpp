// writeCompositeDataset (composite_scene.hpp): composites written as a Jacquard-format dataset.
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "common/error.hpp"
#include "common/file_io.hpp"
#include "common/image_file.hpp"
#include "common/opencv_io.hpp"
#include "evaluation/composite_scene.hpp"

namespace gw {

namespace {

void writePng(const std::string& path, const cv::Mat& image) {
  std::vector<uchar> buf;
  if (!encodeImageBytes(".png", image, buf)) throw InputError(path, "cannot encode PNG");
  writeFileAtomic(path, std::string(buf.begin(), buf.end()));
}

/// The Jacquard lines x;y;theta;opening;jaw of `rects` (theta as the loader reads it back).
std::string jacquardLines(const std::vector<GraspRectangle>& rects) {
  std::ostringstream s;
  s.precision(10);
  for (const GraspRectangle& r : rects)
    s << r.center_px.x << ';' << r.center_px.y << ';' << r.angle_deg << ';' << r.opening_px << ';'
      << r.opening_px / 2 << '\n';
  return s.str();
}

}  // namespace

int writeCompositeDataset(const std::vector<std::string>& silhouette_paths,
                          const std::vector<cv::Mat3b>& floors, const std::string& out,
                          const CompositeDatasetOptions& options, const PredictorOptions& predictor) {
  namespace fs = std::filesystem;
  if (silhouette_paths.empty()) throw InputError(out, "no silhouette to paint");
  if (floors.empty()) throw InputError(out, "no floor to paint on");
  if (options.views < 1 || options.truth_grasps < 1)
    throw InputError(out, "views and truth grasps must be >= 1");
  std::error_code ec;
  fs::create_directories(out, ec);
  if (!fs::is_directory(out)) throw InputError(out, "cannot create the output folder");
  PredictorOptions on_mask = predictor;
  on_mask.input = PredictorInput::Mask;
  for (int i = 0; i < options.views; ++i) {
    const std::string& path = silhouette_paths[static_cast<std::size_t>(i) * 97 % silhouette_paths.size()];
    const cv::Mat1b shape = readImageFile(path, ImageReadMode::Gray8) > 127;
    if (cv::countNonZero(shape) == 0) throw InputError(path, "the silhouette is empty (no pixel above 127)");
    const auto paint = static_cast<CompositePaint>(i % 4);
    const Composite c = makeComposite(shape, floors[static_cast<std::size_t>(i) % floors.size()], paint,
                                      options.seed + static_cast<std::uint64_t>(i));
    const GraspPrediction truth = predictGrasps(c.truth, on_mask);
    std::vector<GraspRectangle> best = truth.ranked;
    if (best.size() > static_cast<std::size_t>(options.truth_grasps))
      best.resize(static_cast<std::size_t>(options.truth_grasps));
    const std::string base =
        (fs::path(out) / (std::to_string(i) + "_" + fs::path(path).stem().string())).string();
    writePng(base + "_RGB.png", c.image);
    writePng(base + "_mask.png", c.truth);
    writeFileAtomic(base + "_grasps.txt", jacquardLines(best));
  }
  return options.views;
}

}  // namespace gw
