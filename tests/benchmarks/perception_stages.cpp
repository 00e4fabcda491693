// Stage breakdown of the primary visual perception filter (thesis 4.2) on the
// image of gw_bench_grasp_search (640x480, ~1000-point contour, mild noise):
// histogram, valley analysis, full binarization, OpenCV findContours alone,
// object extraction, and the whole perceiveInto() (buffers reused, as in a
// frame loop) against perceive() (fresh buffers every call).
//
//   ./gw_bench_perception_stages
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include "perception/border_following.hpp"
#include "perception/perception.hpp"

#include "bench_images.hpp"

namespace {

using gw::bench::testImage;

void BM_Histogram(benchmark::State& st) {
  const int step = static_cast<int>(st.range(0));
  for (auto _ : st) benchmark::DoNotOptimize(gw::grayHistogram(testImage(), step).data());
}

void BM_ValleyAnalysis(benchmark::State& st) {
  const auto h = gw::grayHistogram(testImage(), 2);
  gw::ValleyAnalysis a;
  for (auto _ : st) {
    a = gw::analyzeValley(h, {});
    benchmark::DoNotOptimize(a.threshold);
  }
  st.counters["iterations"] = a.iterations;
}

void BM_Binarize(benchmark::State& st) {
  gw::BinarizationResult r;
  for (auto _ : st) {
    gw::binarizeInto(testImage(), {}, r);
    benchmark::DoNotOptimize(r.mask.data);
  }
  st.counters["threshold"] = r.threshold;
}

void BM_FindContoursOnly(benchmark::State& st) {
  const gw::BinarizationResult b = gw::binarize(testImage());
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  for (auto _ : st) {
    cv::findContours(b.mask, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
    benchmark::DoNotOptimize(contours.data());
  }
}

// The same borders by the project's own border following (core/perception/border_following.hpp).
void BM_FollowBorders(benchmark::State& st) {
  const gw::BinarizationResult b = gw::binarize(testImage());
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  for (auto _ : st) {
    gw::followBorders(b.mask, contours, hierarchy);
    benchmark::DoNotOptimize(contours.data());
  }
}

void BM_ExtractObjects(benchmark::State& st) {
  const gw::BinarizationResult b = gw::binarize(testImage());
  std::vector<gw::ObjectDescription> objs;
  for (auto _ : st) {
    objs = gw::extractObjects(b.mask);
    benchmark::DoNotOptimize(objs.data());
  }
  if (!objs.empty()) st.counters["contour_points"] = static_cast<double>(objs[0].external().size());
}

void BM_PerceiveInto(benchmark::State& st) {
  gw::PerceptionResult r;
  for (auto _ : st) {
    gw::perceiveInto(testImage(), {}, r);
    benchmark::DoNotOptimize(r.objects.data());
  }
}

void BM_Perceive(benchmark::State& st) {
  for (auto _ : st) {
    const gw::PerceptionResult r = gw::perceive(testImage());
    benchmark::DoNotOptimize(r.objects.data());
  }
}

}  // namespace

BENCHMARK(BM_Histogram)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_ValleyAnalysis)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Binarize)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_FindContoursOnly)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_FollowBorders)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_ExtractObjects)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_PerceiveInto)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Perceive)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_MAIN();
