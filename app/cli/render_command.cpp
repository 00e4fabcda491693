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

#include "camera/calibration_io.hpp"
#include "command.hpp"
#include "common/error.hpp"
#include "common/file_io.hpp"
#include "common/opencv_io.hpp"
#include "options.hpp"
#include "simulation/scene.hpp"
#include "simulation/simulated_world.hpp"
#include "sources/pose_csv.hpp"

namespace gw::cli {
namespace {

void writePng(const std::string& path, const cv::Mat& img) {
  std::vector<uchar> buf;
  if (!encodeImageBytes(".png", img, buf)) throw InputError(path, "cannot encode PNG");
  writeFileAtomic(path, std::string(buf.begin(), buf.end()));
}

struct RenderOptions {
  std::vector<std::string> scenes;
  std::string out;
  long frames = 1, seed = 1;
  double noise = 0, blur = 0, dt = 0.04;
  CLI::Option *seed_opt = nullptr, *noise_opt = nullptr, *blur_opt = nullptr, *dt_opt = nullptr;
  bool no_script = false, quiet = false;
};

int runRender(const RenderOptions& o) {
  if (o.scenes.size() != 1) throw UsageError("expected exactly one SCENE.json (or \"builtin\")");
  if (o.out.empty()) throw UsageError("missing --out DIR");
  const long frames = o.frames;
  if (frames < 1 || frames > 1000000) throw UsageError("--frames must be in [1, 1000000]");
  const std::string spec = o.scenes[0];
  Scene scene = spec == "builtin" ? builtinScene() : loadScene(spec);
  if (o.seed_opt->count()) {
    if (o.seed < 0) throw UsageError("--seed must be >= 0");
    scene.render.seed = static_cast<std::uint64_t>(o.seed);
  }
  if (o.noise_opt->count()) {
    if (!(o.noise >= 0 && o.noise <= 100)) throw UsageError("--noise must be in [0, 100] gray levels");
    scene.render.noise_sigma_gray = o.noise;
  }
  if (o.blur_opt->count()) {
    if (!(o.blur >= 0 && o.blur <= 20)) throw UsageError("--blur must be in [0, 20] px");
    scene.render.blur_sigma_px = o.blur;
  }
  if (o.dt_opt->count()) {
    if (!(o.dt > 0 && o.dt <= 10)) throw UsageError("--dt must be in (0, 10] s");
    scene.frame_interval_s = o.dt;
  }
  const std::string& out = o.out;
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(out) / "left", ec);
  fs::create_directories(fs::path(out) / "right", ec);
  if (!fs::is_directory(fs::path(out) / "left") || !fs::is_directory(fs::path(out) / "right"))
    throw InputError(out, "cannot create the output folders left/ and right/");

  SimulatedWorld world(scene);
  world.setScriptEnabled(!o.no_script && !scene.motion.empty());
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
  if (!o.quiet)
    std::cout << "rendered " << poses.size() << " stereo frames of "
              << (spec == "builtin" ? scene.name : spec) << " to " << out
              << " (left/, right/, poses.csv, calibration.json, scene.json)\n";
  return 0;
}

Runner defineRender(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  app.add_option("SCENE", o->scenes, "a scene file (SCENE.json) or \"builtin\"");
  app.add_option("--out", o->out, "output folder (created)")->type_name("DIR");
  app.add_option("--frames", o->frames, "stereo frames to render (default 1)")
      ->type_name("N")
      ->check(integerText());
  o->seed_opt = app.add_option("--seed", o->seed, "noise seed (default: the scene's)")
                    ->type_name("S")
                    ->check(integerText());
  o->noise_opt = app.add_option("--noise", o->noise, "image noise sigma, gray levels [0, 100]")
                     ->type_name("SIGMA")
                     ->check(numberText());
  o->blur_opt =
      app.add_option("--blur", o->blur, "blur sigma, px [0, 20]")->type_name("PX")->check(numberText());
  o->dt_opt = app.add_option("--dt", o->dt, "frame interval, s (0, 10]")->type_name("S")->check(numberText());
  app.add_flag("--no-script", o->no_script, "ignore the scene's scripted robot motion");
  app.add_flag("--quiet", o->quiet, "no summary line");
  return [o] { return runRender(*o); };
}

const Registration renderCommand{
    "render",
    "render a simulated stereo sequence (left/, right/, poses.csv) that the sequence source "
    "reads back",
    &defineRender};

}  // namespace
}  // namespace gw::cli
