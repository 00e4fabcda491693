// grasp-cli landmark: learn the landmark segment (thesis alg. 6.1) from a stereo
// pair of images of the rectangular template and store it in the calibration file.
#include <iostream>
#include <nlohmann/json.hpp>

#include "camera/calibration_io.hpp"
#include "command.hpp"
#include "common/error.hpp"
#include "common/file_io.hpp"
#include "common/image_file.hpp"
#include "options.hpp"
#include "target/landmark_learning.hpp"

namespace gw::cli {
namespace {

cv::Mat readGray(const std::string& path) {
  return readImageFile(path, ImageReadMode::Gray8);  // InputError naming the file
}

struct LandmarkOptions {
  std::vector<std::string> images;
  std::string border = "bottom", out, calib;
  double depth_m = 0;
  CLI::Option* depth_opt = nullptr;
};

int runLandmark(const LandmarkOptions& opt) {
  if (opt.images.size() != 2) throw UsageError("expected LEFT and RIGHT image files");
  ImageBorder border = ImageBorder::Bottom;
  try {
    border = imageBorderFromString(opt.border);
  } catch (const ParameterError& e) {
    throw UsageError(std::string("--border: ") + e.what());
  }
  std::optional<double> depth;
  if (opt.depth_opt->count()) {
    depth = opt.depth_m;
    if (!(*depth > 0)) throw UsageError("--depth must be > 0 (metres)");
  }
  // Calibration: --calib, else the --out file when it exists, else the default head.
  StereoCalibration calib = StereoCalibration::symmetric(CameraIntrinsics{}, 0.12, 0.1);
  std::string calib_from = "default head (640x480, f 800 px, baseline 0.12 m)";
  if (!opt.calib.empty()) {
    calib = loadCalibration(opt.calib);
    calib_from = opt.calib;
  } else if (!opt.out.empty()) {
    try {
      calib = loadCalibration(opt.out);
      calib_from = opt.out;
    } catch (const InputError&) {
      // a new file: keep the default head
    }
  }
  const cv::Mat left = readGray(opt.images[0]), right = readGray(opt.images[1]);
  const LandmarkLearningResult r = learnLandmark(left, right, border, calib, depth);
  if (!r.ok) {
    std::cerr << "grasp-cli landmark: cannot learn the landmark: " << r.reason << "\n";
    return 2;  // unusable input (the template images)
  }
  std::cout << "calibration: " << calib_from << "\n";
  const char* cam[2] = {"left", "right"};
  for (int c = 0; c < 2; ++c)
    std::cout << cam[c] << ": corners " << r.images[c].corners.size() << ", landmark ("
              << r.landmark.p_px[c][0].x << ", " << r.landmark.p_px[c][0].y << ") - ("
              << r.landmark.p_px[c][1].x << ", " << r.landmark.p_px[c][1].y << ") px, "
              << r.images[c].side_distance_px << " px from the " << toString(border) << " border\n";
  std::cout << "depth: " << r.landmark.depth_m[0] << " m (left), " << r.landmark.depth_m[1] << " m (right)"
            << (depth ? " (given)" : " (triangulated)") << "; length " << r.length_m * 1000 << " mm\n";
  if (!opt.out.empty()) {
    saveCalibrationWithLandmark(calib, r.landmark, opt.out);
    std::cout << "written: " << opt.out << "\n";
  } else {
    std::cout << nlohmann::json{{"landmark", landmarkToJson(r.landmark)}}.dump(2) << "\n";
  }
  return 0;
}

Runner defineLandmark(CLI::App& app) {
  auto o = std::make_shared<LandmarkOptions>();
  app.add_option("IMAGES", o->images, "LEFT and RIGHT images of the rectangular template");
  app.add_option("--border", o->border,
                 "image border the finger border of the template faces (default bottom)")
      ->type_name("bottom|top|left|right");
  o->depth_opt = app.add_option("--depth", o->depth_m, "known template depth, m (default: triangulated)")
                     ->type_name("M")
                     ->check(numberText());
  app.add_option("--calib", o->calib,
                 "stereo calibration to use (default: the --out file, else the default head)")
      ->type_name("CALIB");
  app.add_option("--out", o->out,
                 "write the calibration with the landmark to this file (default: JSON on stdout)")
      ->type_name("CALIB");
  return [o] { return runLandmark(*o); };
}

const Registration landmarkCommand{
    "landmark", "learn the landmark segment (alg. 6.1) from a stereo pair of the rectangular template",
    &defineLandmark};

}  // namespace
}  // namespace gw::cli
