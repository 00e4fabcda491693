// grasp-cli render SCENE.json --frames N --out DIR
// Renders a stereo sequence of a simulated scene in the layout the stereo
// sequence source reads back (sources/image_sources.hpp):
//   DIR/left/000000.png ...  DIR/right/000000.png ...   8-bit gray
//   DIR/poses.csv            ground-truth wMe per frame (sources/pose_csv.hpp)
//   DIR/calibration.json     the head's calibration (camera/calibration_io.hpp)
//   DIR/scene.json           the scene as rendered (objects as polygons)
// The robot follows the scene's scripted motion, if any (else it stays still).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "camera/calibration_io.hpp"
#include "command.hpp"
#include "common/error.hpp"
#include "common/file_io.hpp"
#include "simulation/scene.hpp"
#include "simulation/simulated_world.hpp"
#include "sources/pose_csv.hpp"

namespace gw::cli {
namespace {

void writePng(const std::string& path, const cv::Mat& img) {
  std::vector<uchar> buf;
  if (!cv::imencode(".png", img, buf)) throw InputError(path, "cannot encode PNG");
  writeFileAtomic(path, std::string(buf.begin(), buf.end()));
}

int runRender(const Args& args) {
  const Options o(args, {"no-script", "quiet"}, {"frames", "out", "seed", "noise", "blur", "dt"});
  if (o.positional().size() != 1) throw UsageError("expected exactly one SCENE.json (or \"builtin\")");
  if (!o.has("out")) throw UsageError("missing --out DIR");
  const long frames = o.getInt("frames", 1);
  if (frames < 1 || frames > 1000000) throw UsageError("--frames must be in [1, 1000000]");
  const std::string spec = o.positional()[0];
  Scene scene = spec == "builtin" ? builtinScene() : loadScene(spec);
  if (o.has("seed")) {
    const long seed = o.getInt("seed", 1);
    if (seed < 0) throw UsageError("--seed must be >= 0");
    scene.render.seed = static_cast<std::uint64_t>(seed);
  }
  if (o.has("noise")) {
    const double n = o.getDouble("noise", 0);
    if (!(n >= 0 && n <= 100)) throw UsageError("--noise must be in [0, 100] gray levels");
    scene.render.noise_sigma_gray = n;
  }
  if (o.has("blur")) {
    const double b = o.getDouble("blur", 0);
    if (!(b >= 0 && b <= 20)) throw UsageError("--blur must be in [0, 20] px");
    scene.render.blur_sigma_px = b;
  }
  if (o.has("dt")) {
    const double dt = o.getDouble("dt", 0.04);
    if (!(dt > 0 && dt <= 10)) throw UsageError("--dt must be in (0, 10] s");
    scene.frame_interval_s = dt;
  }
  const std::string out = o.get("out");
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(out) / "left", ec);
  fs::create_directories(fs::path(out) / "right", ec);
  if (!fs::is_directory(fs::path(out) / "left") || !fs::is_directory(fs::path(out) / "right"))
    throw InputError(out, "cannot create the output folders left/ and right/");

  SimulatedWorld world(scene);
  world.setScriptEnabled(!o.has("no-script") && !scene.motion.empty());
  std::vector<PoseRecord> poses;
  poses.reserve(static_cast<std::size_t>(frames));
  for (long k = 0; k < frames; ++k) {
    std::optional<StereoFrame> f = world.next();
    if (!f) break;
    char name[32];
    std::snprintf(name, sizeof name, "%06ld.png", k);
    writePng((fs::path(out) / "left" / name).string(), f->left);
    writePng((fs::path(out) / "right" / name).string(), f->right);
    poses.push_back({f->index, f->time_s, f->wMe_truth.value_or(Eigen::Isometry3d::Identity())});
  }
  writePoseCsv((fs::path(out) / "poses.csv").string(), poses);
  saveCalibration(scene.calibration, (fs::path(out) / "calibration.json").string());
  saveScene(scene, (fs::path(out) / "scene.json").string());
  if (!o.has("quiet"))
    std::cout << "rendered " << poses.size() << " stereo frames of "
              << (spec == "builtin" ? scene.name : spec) << " to " << out
              << " (left/, right/, poses.csv, calibration.json, scene.json)\n";
  return 0;
}

const Registration reg{
    "render",
    "SCENE.json|builtin --out DIR [--frames N] [--seed S] [--noise SIGMA] [--blur PX] [--dt S] [--no-script] "
    "[--quiet]",
    "render a simulated stereo sequence (left/, right/, poses.csv) that the sequence source reads back",
    &runRender};

}  // namespace
}  // namespace gw::cli
