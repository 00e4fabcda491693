// Cost of the control law and of the whole closed-loop behavior per stereo frame
// (640x480), with the share of each stage, against OpenCV's threshold (Otsu) +
// findContours on both images alone (the floor any contour-based behavior pays).
//   ./gw_bench_closed_loop [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include "bench_paths.hpp"
#include "control/control_law.hpp"
#include "pipeline/engine.hpp"
#include "simulation/simulated_world.hpp"

namespace gw {
namespace {

/// The control step the two benchmarks below time: a stereo head, a law at `dof` d.o.f. with
/// stall detection off (the same error every iteration: else the law stops as stalled after
/// 250), and one fixed input.
struct ControlStep {
  std::array<ControlCamera, 2> cams;
  ControlLaw law;
  ControlInput in;
  explicit ControlStep(int dof)
      : cams(controlCameras(
            StereoCalibration::symmetric(CameraIntrinsics::ideal({640, 480}, 800), 0.12, 0.05))),
        law(params(dof)) {
    in.grasp_valid = in.target_valid = in.target_feasible = true;
    in.current_px[0] = {cv::Point2d(300, 200), cv::Point2d(380, 230)};
    in.current_px[1] = {cv::Point2d(180, 200), cv::Point2d(260, 230)};
    in.target_px[0] = {cv::Point2d(310, 300), cv::Point2d(390, 300)};
    in.target_px[1] = {cv::Point2d(190, 300), cv::Point2d(270, 300)};
    in.current_Z_m = {{{0.45, 0.45}, {0.45, 0.45}}};
    in.target_Z_m = {{{0.4, 0.4}, {0.4, 0.4}}};
  }
  static ControlParams params(int dof) {
    ControlParams p;
    p.dof = dof;
    p.stall_frames = 0;
    return p;
  }
};

void BM_ControlLaw(benchmark::State& state) {
  ControlStep step(static_cast<int>(state.range(0)));
  auto& [cams, law, in] = step;
  ControlOutput o;  // the loop's form: the output written in place (no allocation per step)
  for (auto _ : state) {
    law.compute(in, cams, o);
    benchmark::DoNotOptimize(o.velocity);
  }
}
BENCHMARK(BM_ControlLaw)->Arg(4)->Arg(6)->Unit(benchmark::kMicrosecond);

/// The same step returning a fresh ControlOutput (at 6 d.o.f. its rank note and d.o.f.
/// warning are new strings every step).
void BM_ControlLawReturned(benchmark::State& state) {
  ControlStep step(static_cast<int>(state.range(0)));
  auto& [cams, law, in] = step;
  for (auto _ : state) {
    ControlOutput o = law.compute(in, cams);
    benchmark::DoNotOptimize(o.velocity);
  }
}
BENCHMARK(BM_ControlLawReturned)->Arg(4)->Arg(6)->Unit(benchmark::kMicrosecond);

/// The behavior on a tracked frame: step 30 frames into the loop, then re-run the
/// current frame (reprocess restores the state, so every iteration is the same frame).
/// Arg 30: a tracked frame; arg 1: the first frame (includes the grasp search).
void closedLoopFrame(benchmark::State& state, const char* window_threshold) {
  Engine e;
  e.parameters().setFromText("window_threshold", window_threshold);
  e.openScene(bench::scenePath("default.json"));
  for (int i = 0; i < state.range(0); ++i) e.step();
  StageTimings sum;
  double n = 0;
  for (auto _ : state) {
    auto r = e.reprocess();
    const StageTimings& t = r->timings;
    sum.perception_left_ms += t.perception_left_ms;
    sum.perception_right_ms += t.perception_right_ms;
    sum.tracking_ms += t.tracking_ms;
    sum.external_ms += t.external_ms;
    sum.target_ms += t.target_ms;
    sum.control_ms += t.control_ms;
    sum.total_ms += t.total_ms;
    n += 1;
  }
  auto pct = [&](double v) { return 100.0 * v / sum.total_ms; };
  state.counters["perception_L_%"] = pct(sum.perception_left_ms);
  state.counters["perception_R_%"] = pct(sum.perception_right_ms);
  state.counters["tracking_%"] = pct(sum.tracking_ms);
  state.counters["external_%"] = pct(sum.external_ms);
  state.counters["target_%"] = pct(sum.target_ms);
  state.counters["control_%"] = pct(sum.control_ms);
  state.counters["total_ms"] = sum.total_ms / n;
}
void BM_ClosedLoopFrame(benchmark::State& state) { closedLoopFrame(state, "image"); }
BENCHMARK(BM_ClosedLoopFrame)->Arg(30)->Arg(1)->Unit(benchmark::kMillisecond);

/// The same tracked frame with window_threshold = carried (the last full frame's threshold,
/// histogram of the window only).
void BM_ClosedLoopFrameCarried(benchmark::State& state) { closedLoopFrame(state, "carried"); }
BENCHMARK(BM_ClosedLoopFrameCarried)->Arg(30)->Unit(benchmark::kMillisecond);

/// Baseline: Otsu threshold + findContours on the same two images.
void BM_OpenCvThresholdContoursStereo(benchmark::State& state) {
  SimulatedWorld w(loadScene(bench::scenePath("default.json")));
  const auto f = w.next();
  cv::Mat bin;
  std::vector<std::vector<cv::Point>> contours;
  for (auto _ : state) {
    for (const cv::Mat* img : {&f->left, &f->right}) {
      cv::threshold(*img, bin, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
      cv::findContours(bin, contours, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
      benchmark::DoNotOptimize(contours.data());
    }
  }
}
BENCHMARK(BM_OpenCvThresholdContoursStereo)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gw

BENCHMARK_MAIN();
