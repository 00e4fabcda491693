// Benchmarks of the real-image methods on the 1024x1024 Jacquard
// dev views (../shared/data/jacquard_dev; skipped when absent):
//   BM_FloorModel       the floor model + graph cut alone (perception/floor_segmentation.hpp)
//   BM_Perceive/M/V     the perception filter with segmentation method M (0 auto,
//                       1 threshold, 2 floor_model) on view V
//                       (0 the ladder 1a9fa4c2..., 1 the cap ffe702c0..., view 0 of each)
//   BM_Walls/V          the walls search (perception/object_walls.hpp) on view V's selected
//                       object alone (the ladder: walls found; the cap: none)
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

std::string devView(const char* suffix, int object = 0) {
  const char* env = std::getenv("GW_SHARED_DATA");
  const std::string id =
      object == 0 ? "1a9fa4c269cfcc1b738e43095496b061" : "ffe702c059d0fe5e6617a7fd9720002b";
  const std::string base = std::string(env ? env : "../shared/data") + "/jacquard_dev/" + id + "/0_" + id;
  const std::string p = base + suffix;
  return std::filesystem::exists(p) ? p : "";
}

bool load(benchmark::State& st, const char* suffix, cv::Mat& out, int object = 0) {
  const std::string p = devView(suffix, object);
  if (p.empty()) {
    st.SkipWithError("jacquard_dev absent (set GW_SHARED_DATA)");
    return false;
  }
  out = gw::readImageFile(p);
  return true;
}

void BM_FloorModel(benchmark::State& st) {
  cv::Mat img;
  if (!load(st, "_RGB.png", img)) return;
  gw::FloorSegmentationResult r;
  for (auto _ : st) {
    r = gw::segmentByFloorModel(img, gw::FloorSegmentationParams{});
    benchmark::DoNotOptimize(r.mask.data);
  }
  st.counters["mask_px"] = cv::countNonZero(r.mask);
}

void BM_Perceive(benchmark::State& st) {
  cv::Mat img;
  if (!load(st, "_RGB.png", img, static_cast<int>(st.range(1)))) return;
  gw::PerceptionParams p;
  p.segmentation.method = static_cast<gw::SegmentationMethod>(st.range(0));
  gw::PerceptionResult r;
  for (auto _ : st) {
    gw::perceiveInto(img, p, r);
    benchmark::DoNotOptimize(r.objects.data());
  }
  st.counters["floor_model"] = r.segmentation.used != gw::SegmentationMethod::Threshold;
  st.counters["objects"] = static_cast<double>(r.objects.size());
}

void BM_Walls(benchmark::State& st) {
  cv::Mat img;
  if (!load(st, "_RGB.png", img, static_cast<int>(st.range(0)))) return;
  gw::PerceptionParams p;
  p.walls.mode = gw::ObjectWallsMode::Off;
  const gw::PerceptionResult per = gw::perceive(img, p);
  if (!per.selectedObject()) {
    st.SkipWithError("no object");
    return;
  }
  gw::ObjectWallsResult w;
  for (auto _ : st) {
    w = gw::findObjectWalls(per.binarization.gray, per.binarization.mask, *per.selectedObject(), p.walls);
    benchmark::DoNotOptimize(w.evidence);
  }
  st.counters["applied"] = w.applied;
  st.counters["evidence_ratio"] = w.evidence_ratio;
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

BENCHMARK(BM_FloorModel)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Perceive)
    ->ArgsProduct({{0, 1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_Walls)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_SearchDefault)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SearchThesis)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_MAIN();
