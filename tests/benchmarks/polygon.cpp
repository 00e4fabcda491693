// Polygonal approximation (thesis 4.3): the Teh-Chin table (GA, optimal DP and
// Douglas-Peucker at the same vertex budget on ../shared/data/tehchin_curves;
// skipped when absent) and the GA's time against the contour length.
//   gw_bench_polygon [--benchmark_filter=TehChin|GaLength]
// GaLength/N/0: the thesis's GA, GaLength/N/1: with the local improvement.
// Counters: n_d, E2 (px^2), Einf (px), E2/E2_optimal at the same n_d.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "polygon/points_file.hpp"
#include "polygon/polygon_baselines.hpp"

namespace {

std::string curvePath(const std::string& name) {
  const char* env = std::getenv("GW_SHARED_DATA");
  const std::string dir = env ? env : GW_BENCH_SHARED_DATA;
  return dir + "/tehchin_curves/" + name + ".dat";
}

/// "ga": the default setting (repair + vertex shift, table 4.5's 500 individuals and 100
/// generations); "ga_thesis": the thesis's plain GA, seeded, 200 individuals, 400 generations.
gw::PolygonGaParams gaParams(int n_vertices, bool thesis) {
  gw::PolygonGaParams p = thesis ? gw::PolygonGaParams::thesisSetting() : gw::PolygonGaParams{};
  p.error = gw::PolygonErrorFunction::E2;
  p.evaluation = gw::PolygonEvaluation::ErrorNd;
  p.nd_threshold = n_vertices;
  if (thesis) {
    p.initial = gw::GaInitialPopulation::Seed;
    p.ga.max_generations = 400;
    p.ga.population = 200;
  }
  p.ga.seed = 1;
  return p;
}

void report(benchmark::State& st, const gw::PolygonApprox& a, const std::vector<cv::Point2d>& pts) {
  st.counters["n_d"] = a.errors.n_d;
  st.counters["E2"] = a.errors.e2_px2;
  st.counters["Einf"] = a.errors.einf_px;
  const double opt = gw::optimalPolygon(pts, a.errors.n_d).errors.e2_px2;
  st.counters["E2_over_opt"] = opt > 0 ? a.errors.e2_px2 / opt : 1.0;
}

void BM_TehChin(benchmark::State& st, const std::string& curve, const std::string& method, int n_vertices) {
  const std::string path = curvePath(curve);
  if (!std::filesystem::exists(path)) {
    st.SkipWithError("tehchin_curves absent");
    return;
  }
  const auto pts = gw::loadPointsFile(path);
  gw::PolygonApprox a;
  for (auto _ : st) {
    if (method == "ga" || method == "ga_thesis")
      a = gw::approximatePolygonGa(pts, gaParams(n_vertices, method == "ga_thesis"));
    if (method == "optimal") a = gw::optimalPolygon(pts, n_vertices);
    if (method == "dp") a = gw::douglasPeuckerVertices(pts, n_vertices);
    benchmark::DoNotOptimize(a);
  }
  report(st, a, pts);
}

// Vertex budgets of the dominant-point literature for these curves.
const struct {
  const char* curve;
  int n;
} kCurves[] = {{"chromosome", 12}, {"leaf", 22}, {"semicircle", 18}};

const int kRegister = [] {
  for (const auto& c : kCurves)
    for (const char* m : {"ga", "ga_thesis", "optimal", "dp"})
      benchmark::RegisterBenchmark((std::string("TehChin/") + c.curve + "/" + m).c_str(), BM_TehChin, c.curve,
                                   m, c.n)
          ->Unit(benchmark::kMillisecond)
          ->MeasureProcessCPUTime()  // CPU of both evaluation threads
          ->Iterations(3);
  return 0;
}();

/// A seeded star-shaped contour of n points (radius ~ n / 2pi px, 1 px spacing).
std::vector<cv::Point2d> contour(int n) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> noise(-0.4, 0.4);
  std::vector<cv::Point2d> v;
  const double r0 = n / (2 * M_PI);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n,
                 r = r0 * (1 + 0.2 * std::cos(3 * t) + 0.1 * std::cos(7 * t)) + noise(rng);
    v.emplace_back(r * std::cos(t), r * std::sin(t));
  }
  return v;
}

/// Table 4.5 defaults (500 individuals, 100 generations, Eo, error()); arg 1: 0 = the thesis's
/// plain GA, 1 = with the local improvement (vertex shift), both on 2 threads where it pays.
void BM_GaLength(benchmark::State& st) {
  const auto pts = contour(static_cast<int>(st.range(0)));
  gw::PolygonGaParams p = st.range(1) ? gw::PolygonGaParams{} : gw::PolygonGaParams::thesisSetting();
  p.ga.threads = 2;
  for (auto _ : st) benchmark::DoNotOptimize(gw::approximatePolygonGa(pts, p));
  st.SetComplexityN(st.range(0));
}
BENCHMARK(BM_GaLength)
    ->ArgsProduct({{100, 200, 400, 800, 1600, 3200}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
