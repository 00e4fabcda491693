// Soak: the closed loop of the product (Engine on a simulated scene, as
// `grasp-cli servo` runs it) for many frames while the object moves on a
// script (MovingObjectWorld below), recording the resident memory
// (/proc/self/statm) after the warm-up and at the end. When the loop ends
// (converged, or stopped for good) it is reset and started again.
//   ./gw_bench_soak_memory [frames=100000] [warmup_frames=2000] [scene=wrench_moving.json]
// Prints the resident memory every 10% and exits 1 if the end is more than 1%
// above the warm-up figure.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench_paths.hpp"
#include "pipeline/engine.hpp"
#include "simulation/scene.hpp"
#include "simulation/simulated_world.hpp"

namespace {

double residentMiB() {
  std::ifstream statm("/proc/self/statm");
  long size_pages = 0, resident_pages = 0;
  statm >> size_pages >> resident_pages;
  return static_cast<double>(resident_pages) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// The simulated world with the object moving on a script: every frame the
// object to grasp (role Object) is placed at x0 + 2 cm sin(2 pi t / 8 s),
// y0 + 1 cm sin(2 pi t / 11 s), yaw0 + 15 deg sin(2 pi t / 13 s) and the stereo
// pair is rendered with it. Everything else is the product's world: the Engine
// sees a SimulatedWorld, drives its robot with the control law (closed loop).
class MovingObjectWorld : public gw::SimulatedWorld {
 public:
  explicit MovingObjectWorld(gw::Scene scene) : SimulatedWorld(scene), objects_(scene.objects) {}

  std::optional<gw::StereoFrame> next() override {
    std::optional<gw::StereoFrame> f = SimulatedWorld::next();  // the robot moves, the static scene is drawn
    if (!f) return f;
    const double t = f->time_s;
    std::vector<gw::PlanarObject> moved = objects_;
    for (gw::PlanarObject& o : moved) {
      if (o.role != gw::ObjectRole::Object) continue;
      o.x_m += 0.02 * std::sin(2 * M_PI * t / 8.0);
      o.y_m += 0.01 * std::sin(2 * M_PI * t / 11.0);
      o.yaw_rad += (15.0 * M_PI / 180.0) * std::sin(2 * M_PI * t / 13.0);
    }
    const auto index = static_cast<std::uint64_t>(f->index);
    f->left = renderer().render(gw::CameraSide::Left, moved, robot().pose(), index);
    f->right = renderer().render(gw::CameraSide::Right, moved, robot().pose(), index);
    return f;
  }

 private:
  std::vector<gw::PlanarObject> objects_;
};

}  // namespace

int main(int argc, char** argv) {
  const long frames = argc > 1 ? std::atol(argv[1]) : 100000;
  const long warmup = argc > 2 ? std::atol(argv[2]) : 2000;
  const std::string name = argc > 3 ? argv[3] : "wrench_moving.json";
  if (frames <= warmup || warmup < 1) {
    std::fprintf(stderr, "usage: %s [frames > warmup_frames] [warmup_frames >= 1] [scene]\n", argv[0]);
    return 2;
  }
  gw::Engine engine;
  engine.setSource(std::make_unique<MovingObjectWorld>(gw::loadScene(gw::bench::scenePath(name))));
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
