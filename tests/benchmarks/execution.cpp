// Benchmark of the grasp-execution simulator (core/execution): one closing of the
// jaws on the benchmark image's selected grasp (~1000-point contour), and the
// robust success with N perturbed closings.
//
//   ./gw_bench_execution            (prints the median of 9 repetitions each)
#include <benchmark/benchmark.h>

#include "bench_images.hpp"
#include "execution/grasp_execution.hpp"
#include "grasp/grasp_search.hpp"
#include "perception/perception.hpp"

namespace {

struct Scene {
  gw::ObjectDescription obj;
  gw::ExecutionGrasp grasp;
  gw::GraspParams params;
  bool ok = false;
};

const Scene& scene() {
  static const Scene s = [] {
    Scene r;
    const gw::PerceptionResult per = gw::perceive(gw::bench::testImage());
    if (!per.selectedObject()) return r;
    r.obj = *per.selectedObject();
    const gw::GraspSearchResult res = gw::searchGrasps(r.obj);
    if (res.grasps.empty()) return r;
    r.grasp = gw::executionGraspOf(res.selectedGrasp() ? *res.selectedGrasp() : res.grasps.front(), r.params);
    r.ok = true;
    return r;
  }();
  return s;
}

void BM_Execute(benchmark::State& st) {
  const Scene& s = scene();
  if (!s.ok) {
    st.SkipWithError("no grasp");
    return;
  }
  gw::GraspExecution ex;
  for (auto _ : st) {
    ex = gw::executeGrasp(s.obj, s.grasp, s.params, gw::ExecutionParams{});
    benchmark::DoNotOptimize(ex.result.trace.data());
  }
  st.counters["holds"] = ex.result.outcome == gw::ExecutionOutcome::Holds;
  st.counters["steps"] = static_cast<double>(ex.result.trace.size());
  st.counters["contour_points"] = static_cast<double>(s.obj.external().size());
}

void BM_RobustSuccess(benchmark::State& st) {
  const Scene& s = scene();
  if (!s.ok) {
    st.SkipWithError("no grasp");
    return;
  }
  gw::ExecutionParams p;
  p.samples = static_cast<int>(st.range(0));
  gw::GraspExecution ex;
  for (auto _ : st) {
    ex = gw::executeGrasp(s.obj, s.grasp, s.params, p);
    benchmark::DoNotOptimize(ex.robust->holds);
  }
  st.counters["probability"] = ex.robust ? ex.robust->probability : -1;
}

}  // namespace

BENCHMARK(BM_Execute)->Unit(benchmark::kMicrosecond)->Repetitions(9)->ReportAggregatesOnly(true);
BENCHMARK(BM_RobustSuccess)
    ->Arg(10)
    ->Arg(100)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK_MAIN();
