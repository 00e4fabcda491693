// Benchmarks of the real-image methods (issue 13) on the 1024x1024 Jacquard
// dev views (../shared/data/jacquard_dev; skipped when absent):
//   BM_BorderModel      border-model segmentation alone (auto polarity: both tried)
//   BM_PerceiveAuto     the perception filter with segmentation auto
//   BM_SearchDefault / BM_SearchThesis   grasp search on the true mask's object,
//                       quality preset default vs thesis
//
//   ./gw_bench_real_images            (median of 5 repetitions each)
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "common/image_file.hpp"
#include "grasp/grasp_search.hpp"
#include "perception/perception.hpp"

namespace {

std::string devView(const char* suffix) {
  const char* env = std::getenv("GW_SHARED_DATA");
  const std::string base =
      std::string(env ? env : "../shared/data") +
      "/jacquard_dev/1a9fa4c269cfcc1b738e43095496b061/0_1a9fa4c269cfcc1b738e43095496b061";
  const std::string p = base + suffix;
  return std::filesystem::exists(p) ? p : "";
}

bool load(benchmark::State& st, const char* suffix, cv::Mat& out) {
  const std::string p = devView(suffix);
  if (p.empty()) {
    st.SkipWithError("jacquard_dev absent (set GW_SHARED_DATA)");
    return false;
  }
  out = gw::readImageFile(p);
  return true;
}

void BM_BorderModel(benchmark::State& st) {
  cv::Mat img;
  if (!load(st, "_RGB.png", img)) return;
  gw::BorderModelResult r;
  for (auto _ : st) {
    r = gw::segmentByBorderModel(img, gw::BorderModelParams{});
    benchmark::DoNotOptimize(r.mask.data);
  }
  st.counters["mask_px"] = cv::countNonZero(r.mask);
}

void BM_PerceiveAuto(benchmark::State& st) {
  cv::Mat img;
  if (!load(st, "_RGB.png", img)) return;
  gw::PerceptionResult r;
  for (auto _ : st) {
    gw::perceiveInto(img, gw::PerceptionParams{}, r);
    benchmark::DoNotOptimize(r.objects.data());
  }
  st.counters["border_model"] = r.segmentation.used != gw::SegmentationMethod::Threshold;
}

void search(benchmark::State& st, gw::QualityPreset preset) {
  cv::Mat img;
  if (!load(st, "_mask.png", img)) return;
  const gw::PerceptionResult per = gw::perceive(img);
  if (!per.selectedObject()) {
    st.SkipWithError("no object");
    return;
  }
  gw::GraspParams p;
  p.quality_preset = preset;
  p.setWeights(gw::presetWeights(preset));
  gw::GraspSearchResult r;
  for (auto _ : st) {
    r = gw::GraspSearch(p).search(*per.selectedObject());
    benchmark::DoNotOptimize(r.grasps.data());
  }
  st.counters["grasps"] = static_cast<double>(r.grasps.size());
}

void BM_SearchDefault(benchmark::State& st) { search(st, gw::QualityPreset::Default); }
void BM_SearchThesis(benchmark::State& st) { search(st, gw::QualityPreset::Thesis); }

}  // namespace

BENCHMARK(BM_BorderModel)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_PerceiveAuto)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SearchDefault)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SearchThesis)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_MAIN();
