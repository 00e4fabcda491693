// Benchmark: perception + grasp search from scratch on a
// 640x480 image with a ~1000-point contour, against the floor of OpenCV's
// threshold + findContours alone on the same image. The aim: within 3x.
//
//   ./gw_bench_grasp_search            (prints the median of 9 repetitions each)
// BM_Photo*: a 6000 x 4000 colour photo (bench_images.hpp): OpenCV's gray conversion,
// threshold and findContours on the full image against perception at the default working
// resolution (about 1 MP) + search + the grasp points' refinement on the full image
// (GW_BENCH_WRITE_PHOTO=out.png writes it, for grasp-cli search).
// BM_Silhouette*: the same on an MPEG-7 silhouette at 640x480 (bench_images.hpp), the
// image grasp-cli search --repeat is timed on (GW_BENCH_WRITE_SILHOUETTE=out.png writes it).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "grasp/full_resolution.hpp"
#include "grasp/grasp_search.hpp"
#include "perception/perception.hpp"

#include "bench_images.hpp"

namespace {

using gw::bench::testImage;

/// OpenCV's thread count for one benchmark: range(0) = -1 keeps OpenCV's default
/// (its pool on every core), 1 runs OpenCV on the calling thread only.
struct OpenCvThreads {
  int saved = cv::getNumThreads();
  explicit OpenCvThreads(const benchmark::State& st) {
    if (st.range(0) > 0) cv::setNumThreads(static_cast<int>(st.range(0)));
  }
  ~OpenCvThreads() { cv::setNumThreads(saved); }
};

void BM_ThresholdFindContours(benchmark::State& st) {
  const OpenCvThreads threads(st);
  const cv::Mat1b& img = testImage();
  cv::Mat1b bin;
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  for (auto _ : st) {
    cv::threshold(img, bin, 120, 255, cv::THRESH_BINARY_INV);
    cv::findContours(bin, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
    benchmark::DoNotOptimize(contours.data());
  }
  std::size_t most = 0;
  for (const auto& c : contours) most = std::max(most, c.size());
  st.counters["contour_points"] = static_cast<double>(most);
}

void BM_Perception(benchmark::State& st) {
  const OpenCvThreads threads(st);
  const cv::Mat1b& img = testImage();
  gw::PerceptionResult r;
  for (auto _ : st) {
    r = gw::perceive(img);
    benchmark::DoNotOptimize(r.objects.data());
  }
  if (const auto* o = r.selectedObject())
    st.counters["contour_points"] = static_cast<double>(o->external().size());
}

void BM_GraspSearch(benchmark::State& st) {
  const gw::PerceptionResult per = gw::perceive(testImage());
  const gw::ObjectDescription* obj = per.selectedObject();
  if (!obj) {
    st.SkipWithError("no object");
    return;
  }
  gw::GraspSearchResult r;
  for (auto _ : st) {
    r = gw::searchGrasps(*obj);
    benchmark::DoNotOptimize(r.grasps.data());
  }
  st.counters["regions"] = static_cast<double>(r.regions.size());
  st.counters["pairs"] = static_cast<double>(r.pairs.size());
  st.counters["selected"] = r.selected;
}

void BM_PerceptionAndSearch(benchmark::State& st) {
  const OpenCvThreads threads(st);
  const cv::Mat1b& img = testImage();
  gw::GraspSearchResult r;
  for (auto _ : st) {
    const gw::PerceptionResult per = gw::perceive(img);
    if (const auto* o = per.selectedObject()) r = gw::searchGrasps(*o);
    benchmark::DoNotOptimize(r.grasps.data());
  }
  st.counters["stable"] = r.selected >= 0;
}

/// The MPEG-7 silhouette of the grasp-cli measurement (bench_images.hpp: 640x480, its
/// external contour ~1000 points): GW_BENCH_SILHOUETTE names it, default "apple-1".
const cv::Mat1b& silhouette() {
  static const cv::Mat1b img = [] {
    const char* name = std::getenv("GW_BENCH_SILHOUETTE");
    return gw::bench::silhouetteImage(name ? name : "apple-1");
  }();
  return img;
}

void BM_SilhouetteThresholdFindContours(benchmark::State& st) {
  const OpenCvThreads threads(st);
  const cv::Mat1b& img = silhouette();
  if (img.empty()) {
    st.SkipWithError("no MPEG-7 data (GW_SHARED_DATA)");
    return;
  }
  cv::Mat1b bin;
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  for (auto _ : st) {
    cv::threshold(img, bin, 120, 255, cv::THRESH_BINARY_INV);
    cv::findContours(bin, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
    benchmark::DoNotOptimize(contours.data());
  }
  std::size_t most = 0;
  for (const auto& c : contours) most = std::max(most, c.size());
  st.counters["contour_points"] = static_cast<double>(most);
}

void BM_SilhouettePerceptionAndSearch(benchmark::State& st) {
  const OpenCvThreads threads(st);
  const cv::Mat1b& img = silhouette();
  if (img.empty()) {
    st.SkipWithError("no MPEG-7 data (GW_SHARED_DATA)");
    return;
  }
  gw::GraspSearchResult r;
  for (auto _ : st) {
    const gw::PerceptionResult per = gw::perceive(img);
    if (const auto* o = per.selectedObject()) r = gw::searchGrasps(*o);
    benchmark::DoNotOptimize(r.grasps.data());
  }
  st.counters["regions"] = static_cast<double>(r.regions.size());
  st.counters["pairs"] = static_cast<double>(r.pairs.size());
  st.counters["stable"] = r.selected >= 0;
}

void BM_PhotoThresholdFindContours(benchmark::State& st) {
  const OpenCvThreads threads(st);
  const cv::Mat3b& img = gw::bench::photoImage();
  cv::Mat1b gray, bin;
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  for (auto _ : st) {
    cv::cvtColor(img, gray, cv::COLOR_BGR2GRAY);
    cv::threshold(gray, bin, 110, 255, cv::THRESH_BINARY_INV);
    cv::findContours(bin, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
    benchmark::DoNotOptimize(contours.data());
  }
  std::size_t most = 0;
  for (const auto& c : contours) most = std::max(most, c.size());
  st.counters["contour_points"] = static_cast<double>(most);
}

void BM_PhotoPerceptionAndSearch(benchmark::State& st) {
  const OpenCvThreads threads(st);
  const cv::Mat3b& img = gw::bench::photoImage();
  const gw::PerceptionParams pp;
  const gw::GraspParams gp;
  gw::GraspSearchResult r;
  double scale = 0;
  for (auto _ : st) {
    const gw::PerceptionResult per = gw::perceive(img, pp);
    scale = per.working_scale;
    if (per.selectedObject()) {
      r = gw::searchSelected(per, gp);
      gw::refineAtFullResolution(img, per, pp, gp, r);
    }
    benchmark::DoNotOptimize(r.grasps.data());
  }
  st.counters["working_scale"] = scale;
  st.counters["stable"] = r.selected >= 0;
}

}  // namespace

// Arg: OpenCV threads (-1 = OpenCV's default pool, 1 = the calling thread only).
BENCHMARK(BM_ThresholdFindContours)
    ->Arg(-1)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_Perception)
    ->Arg(-1)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_GraspSearch)->Unit(benchmark::kMicrosecond)->Repetitions(9)->ReportAggregatesOnly(true);
BENCHMARK(BM_PerceptionAndSearch)
    ->Arg(-1)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_SilhouetteThresholdFindContours)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_SilhouettePerceptionAndSearch)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_PhotoThresholdFindContours)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_PhotoPerceptionAndSearch)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK_MAIN();
