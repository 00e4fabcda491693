// BM_PhotoStage*: the stages of the 6000 x 4000 photo's default perception (bench_images.hpp)
// one at a time, on the calling thread: the reduction to the working resolution, the floor
// model at the working resolution, its graph cut, and the object extraction.
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "perception/floor_segmentation.hpp"
#include "perception/object_extraction.hpp"
#include "perception/perception.hpp"
#include "perception/working_resolution.hpp"

#include "bench_images.hpp"

namespace {

struct OneThread {
  int saved = cv::getNumThreads();
  OneThread() { cv::setNumThreads(1); }
  ~OneThread() { cv::setNumThreads(saved); }
};

const cv::Mat& reducedPhoto() {
  static const cv::Mat m = [] {
    cv::Mat r;
    cv::resize(gw::bench::photoImage(), r, cv::Size(), 0.2, 0.2, cv::INTER_AREA);
    return r;
  }();
  return m;
}

void BM_PhotoStageReduce(benchmark::State& st) {
  const OneThread one;
  const cv::Mat3b& img = gw::bench::photoImage();
  cv::Mat r;
  for (auto _ : st) {
    gw::reduceByBlocks(img, 5, r);
    benchmark::DoNotOptimize(r.data);
  }
}

void BM_PhotoStageFloorModel(benchmark::State& st) {
  const OneThread one;
  const cv::Mat& img = reducedPhoto();
  for (auto _ : st) {
    gw::FloorModel m = gw::fitFloorModel(img, gw::FloorModelParams{}, 2.5);
    benchmark::DoNotOptimize(m.distance.data);
  }
}

void BM_PhotoStageCut(benchmark::State& st) {
  const OneThread one;
  const gw::FloorModel m = gw::fitFloorModel(reducedPhoto(), gw::FloorModelParams{}, 2.5);
  gw::FloorCutParams p;
  p.coarse_resolution_mp = static_cast<double>(st.range(0)) / 10000.0;
  for (auto _ : st) {
    cv::Mat1b mask = gw::cutObjects(m.distance, m.lab, p);
    benchmark::DoNotOptimize(mask.data);
  }
}

void BM_PhotoStageLab(benchmark::State& st) {
  const OneThread one;
  cv::Mat f, lab;
  reducedPhoto().convertTo(f, CV_32F, 1.0 / 255.0);
  for (auto _ : st) {
    cv::cvtColor(f, lab, cv::COLOR_BGR2Lab);
    benchmark::DoNotOptimize(lab.data);
  }
}

void BM_PhotoStagePerceive(benchmark::State& st) {
  const OneThread one;
  const cv::Mat& img = reducedPhoto();
  gw::PerceptionParams p;
  p.working_resolution_mp = 0;
  for (auto _ : st) {
    gw::PerceptionResult r = gw::perceive(img, p);
    benchmark::DoNotOptimize(r.objects.data());
  }
}

}  // namespace

BENCHMARK(BM_PhotoStageReduce)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PhotoStageFloorModel)->Unit(benchmark::kMillisecond);
// Arg: the coarse level, 1e-4 MP (0 = one level).
BENCHMARK(BM_PhotoStageCut)->Arg(0)->Arg(2500)->Arg(625)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PhotoStageLab)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PhotoStagePerceive)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
