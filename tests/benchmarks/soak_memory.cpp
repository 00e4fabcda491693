// Soak: the closed loop of the product (Engine on a simulated scene, as
// `grasp-cli servo` runs it) for many frames with a scripted motion that never
// ends, recording the resident memory (/proc/self/statm) after the warm-up and
// at the end. The motion script of samples/scenes/wrench_moving.json is
// replaced by a repeating closed cycle (translate forth and back, yaw forth and
// back) so the object keeps moving in the images for the whole run.
//   ./gw_bench_soak_memory [frames=100000] [warmup_frames=2000] [scene=wrench_moving.json]
// Prints the resident memory every 10% and exits 1 if the end is more than 1%
// above the warm-up figure.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "pipeline/engine.hpp"
#include "simulation/scene.hpp"

namespace {

std::string scenePath(const std::string& name) {
  std::vector<std::string> roots;
  if (const char* src = std::getenv("GW_SOURCE_DIR")) roots.push_back(src);
  std::string f = __FILE__;
  roots.push_back(f.substr(0, f.rfind("/tests/benchmarks/")));
  roots.push_back(".");
  for (const auto& r : roots)
    if (std::filesystem::exists(r + "/samples/scenes/" + name)) return r + "/samples/scenes/" + name;
  return "samples/scenes/" + name;  // loadScene reports the missing file
}

double residentMiB() {
  std::ifstream statm("/proc/self/statm");
  long size_pages = 0, resident_pages = 0;
  statm >> size_pages >> resident_pages;
  return static_cast<double>(resident_pages) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// The scene with a closed, repeating motion cycle (the pose comes back every 8 s).
std::string soakScene(const std::string& name) {
  gw::Scene scene = gw::loadScene(scenePath(name));
  auto seg = [](double dur, Eigen::Vector3d v, Eigen::Vector3d w_deg) {
    gw::ScriptSegment s;
    s.duration_s = dur;
    s.screw.v_mps = v;
    s.screw.w_radps = w_deg * (M_PI / 180.0);
    return s;
  };
  scene.motion.repeat = true;
  scene.motion.segments = {seg(2.0, {0.01, 0.005, 0.0}, {0, 0, 0}), seg(2.0, {-0.01, -0.005, 0.0}, {0, 0, 0}),
                           seg(2.0, {0, 0, 0}, {0, 0, 10}), seg(2.0, {0, 0, 0}, {0, 0, -10})};
  const std::string path =
      (std::filesystem::temp_directory_path() / ("gw_soak_scene_" + std::to_string(getpid()) + ".json"))
          .string();
  gw::saveScene(scene, path);
  return path;
}

}  // namespace

int main(int argc, char** argv) {
  const long frames = argc > 1 ? std::atol(argv[1]) : 100000;
  const long warmup = argc > 2 ? std::atol(argv[2]) : 2000;
  const std::string name = argc > 3 ? argv[3] : "wrench_moving.json";
  if (frames <= warmup || warmup < 1) {
    std::fprintf(stderr, "usage: %s [frames > warmup_frames] [warmup_frames >= 1] [scene]\n", argv[0]);
    return 2;
  }
  const std::string path = soakScene(name);
  gw::Engine engine;
  engine.openScene(path);
  std::filesystem::remove(path);
  double rss_warm = 0, rss_max_after_warm = 0;
  long restarts = 0, tracked = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 1; i <= frames; ++i) {
    auto r = engine.step();
    if (!r) {  // converged or stopped for good: start the loop again, as a user would
      engine.reset();
      ++restarts;
      r = engine.step();
    }
    tracked += r && r->left_tracking.has_value();
    if (i == warmup) rss_warm = residentMiB();
    if (i > warmup) rss_max_after_warm = std::max(rss_max_after_warm, residentMiB());
    if (i % (frames / 10) == 0 || i == warmup) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("frame %7ld  resident %.2f MiB  %.1f s\n", i, residentMiB(), s);
      std::fflush(stdout);
    }
  }
  const double rss_end = residentMiB();
  const double growth_pct = 100.0 * (rss_end - rss_warm) / rss_warm;
  std::printf(
      "soak: %ld frames (%ld warm-up), resident after warm-up %.2f MiB, at the end %.2f MiB (%+.3f%%), "
      "highest after warm-up %.2f MiB; %ld frames tracked, %ld restarts\n",
      frames, warmup, rss_warm, rss_end, growth_pct, rss_max_after_warm, tracked, restarts);
  const bool flat = std::abs(growth_pct) <= 1.0;
  std::printf("soak: resident memory %s within 1%%\n", flat ? "flat" : "NOT flat");
  return flat ? 0 : 1;
}
