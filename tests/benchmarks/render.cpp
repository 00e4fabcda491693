// Time to render one 640x480 stereo pair of the simulated head (aim
// well under 2 ms, so the simulation never limits the loop).
//   ./build/tests/benchmarks/gw_bench_render --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
// (the scenes from GW_SOURCE_DIR, else from the source folder it was built from)
// BM_RenderStereoPair/<scene>: both images of one frame (the default scene
// settings: gradient, vignetting, blur 0.7 px, noise 2 gray levels).
#include <benchmark/benchmark.h>

#include <string>

#include "bench_paths.hpp"
#include "simulation/scene.hpp"
#include "simulation/simulated_world.hpp"

namespace {

void renderPair(benchmark::State& state, gw::Scene scene) {
  gw::SimulatedWorld world(std::move(scene));
  world.setScriptEnabled(false);
  std::uint64_t k = 0;
  for (auto _ : state) {
    const Eigen::Isometry3d wMe = world.robot().pose();
    cv::Mat1b l = world.renderer().render(gw::CameraSide::Left, world.scene().objects, wMe, k);
    cv::Mat1b r = world.renderer().render(gw::CameraSide::Right, world.scene().objects, wMe, k);
    benchmark::DoNotOptimize(l.data);
    benchmark::DoNotOptimize(r.data);
    ++k;
  }
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_RenderStereoPair_Default(benchmark::State& s) {
  renderPair(s, gw::loadScene(gw::bench::scenePath("default.json")));
}
void BM_RenderStereoPair_Silhouette(benchmark::State& s) {
  renderPair(s, gw::loadScene(gw::bench::scenePath("silhouette.json")));
}
void BM_RenderStereoPair_NoNoiseNoBlur(benchmark::State& s) {
  gw::Scene sc = gw::loadScene(gw::bench::scenePath("default.json"));
  sc.render.noise_sigma_gray = 0;
  sc.render.blur_sigma_px = 0;
  renderPair(s, sc);
}
void BM_RenderStereoPair_NoiseOnly(benchmark::State& s) {
  gw::Scene sc = gw::loadScene(gw::bench::scenePath("default.json"));
  sc.render.blur_sigma_px = 0;
  renderPair(s, sc);
}
void BM_RenderStereoPair_BlurOnly(benchmark::State& s) {
  gw::Scene sc = gw::loadScene(gw::bench::scenePath("default.json"));
  sc.render.noise_sigma_gray = 0;
  renderPair(s, sc);
}
void BM_WorldNextFrame_Moving(benchmark::State& state) {
  gw::SimulatedWorld world(gw::loadScene(gw::bench::scenePath("wrench_moving.json")));
  for (auto _ : state) {
    auto f = world.next();
    benchmark::DoNotOptimize(f->left.data);
  }
}

BENCHMARK(BM_RenderStereoPair_Default)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RenderStereoPair_Silhouette)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RenderStereoPair_NoNoiseNoBlur)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RenderStereoPair_NoiseOnly)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RenderStereoPair_BlurOnly)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WorldNextFrame_Moving)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
