// Per-frame cost of grasp translation and tracking (thesis 5.3-5.4) on a
// contour of about 1000 points, next to the perception cost of the same image.
//   gw_bench_tracking [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "perception/perception.hpp"
#include "tracking/grasp_tracker.hpp"

namespace {

// A 400 x 100 px bar with a bump (perimeter ~1000 px), posed at (u, v, angle).
cv::Mat image(double u, double v, double angle_deg) {
  const std::vector<cv::Point2d> shape{{-200, -50}, {-40, -50}, {-20, -80}, {40, -80},
                                       {60, -50},   {200, -50}, {200, 50},  {-200, 50}};
  const double a = angle_deg * CV_PI / 180;
  std::vector<cv::Point> pts;
  for (const auto& p : shape)
    pts.emplace_back(cvRound(16 * (u + std::cos(a) * p.x - std::sin(a) * p.y)),
                     cvRound(16 * (v + std::sin(a) * p.x + std::cos(a) * p.y)));
  cv::Mat img(480, 640, CV_8UC1, cv::Scalar(200));
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(40), cv::LINE_AA, 4);
  return img;
}

struct Frames {
  gw::PerceptionResult a, b;
  Frames() : a(gw::perceive(image(320, 240, 5))), b(gw::perceive(image(326, 236, 8))) {}
  const gw::ObjectDescription& A() const { return *a.selectedObject(); }
  const gw::ObjectDescription& B() const { return *b.selectedObject(); }
};
const Frames& frames() {
  static const Frames f;
  return f;
}

void BM_Perception(benchmark::State& st) {
  const cv::Mat img = image(320, 240, 5);
  for (auto _ : st) benchmark::DoNotOptimize(gw::perceive(img));
  st.counters["contour_points"] = static_cast<double>(frames().A().external().size());
}
BENCHMARK(BM_Perception)->Unit(benchmark::kMillisecond);

void BM_GraspSearch(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(gw::searchGrasps(frames().A()));
}
BENCHMARK(BM_GraspSearch)->Unit(benchmark::kMillisecond);

gw::GraspPoints refGrasp() {
  const auto s = gw::searchGrasps(frames().A());
  const gw::Grasp& g = *s.selectedGrasp();
  return gw::GraspPoints{g.p1_loc, g.p2_loc, g.p1_px, g.p2_px};
}

void translate(benchmark::State& st, const gw::GraspTranslator& tr) {
  const auto g = refGrasp();
  for (auto _ : st) benchmark::DoNotOptimize(tr.translate(g, frames().A(), frames().B()));
  st.counters["ok"] = tr.translate(g, frames().A(), frames().B()).ok;
}

void BM_TranslateMoments(benchmark::State& st) { translate(st, gw::MomentsTranslator()); }
BENCHMARK(BM_TranslateMoments)->Unit(benchmark::kMillisecond);

void BM_TranslateHomography4(benchmark::State& st) { translate(st, gw::HomographyTranslator()); }
BENCHMARK(BM_TranslateHomography4)->Unit(benchmark::kMillisecond);

void BM_TranslateHomography12Ransac(benchmark::State& st) {
  gw::HomographyTranslatorParams p;
  p.matching.count = 12;
  p.ransac = true;
  p.refine_iterations = 2;
  translate(st, gw::HomographyTranslator(p));
}
BENCHMARK(BM_TranslateHomography12Ransac)->Unit(benchmark::kMillisecond);

/// Whole tracker step on a tracked frame (translation + evaluation), alternating two poses.
void trackerStep(benchmark::State& st, gw::TranslationMethod m, gw::HomographyReference r) {
  gw::TrackingParams tp;
  tp.method = m;
  tp.homography_reference = r;
  gw::GraspTracker tracker(tp);
  tracker.update(frames().A());
  bool flip = false;
  int tracked = 0, n = 0;
  for (auto _ : st) {
    const auto res = tracker.update(flip ? frames().A() : frames().B());
    tracked += res.status == gw::TrackingStatus::Tracked;
    ++n;
    flip = !flip;
  }
  st.counters["tracked_fraction"] = n ? static_cast<double>(tracked) / n : 0.0;
}
void BM_TrackerMoments(benchmark::State& st) {
  trackerStep(st, gw::TranslationMethod::Moments, gw::HomographyReference::First);
}
void BM_TrackerHomographyFirst(benchmark::State& st) {
  trackerStep(st, gw::TranslationMethod::Homography, gw::HomographyReference::First);
}
void BM_TrackerHomographyPrevious(benchmark::State& st) {
  trackerStep(st, gw::TranslationMethod::Homography, gw::HomographyReference::Previous);
}
BENCHMARK(BM_TrackerMoments)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrackerHomographyFirst)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrackerHomographyPrevious)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
