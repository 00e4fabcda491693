// The closed-loop property sweep (pipeline/closed_loop_sweep.hpp) over many
// seeded random scenes; prints the outcome per scene kind and d.o.f., and every run
// that did not converge. Not a Google Benchmark: a plain seeded program.
//   gw_bench_closed_loop_sweep [--runs 10000] [--seed 1] [--jobs 2] [--scenes samples/scenes]
//                              [--dump DIR]
// --dump DIR: the scene of every run that did not converge is written to DIR/seed_N.json,
// with the grasp-cli servo command that replays it (same parameters, --csv per frame).
// Each run that did not converge is printed as soon as it ends, and a progress line
// (runs done, converged so far, elapsed time) goes to stderr every 100 runs.
// Exit status 1 when any run violated a property (see closed_loop_sweep.hpp).
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "pipeline/closed_loop_sweep.hpp"
#include "simulation/scene.hpp"

namespace {

void printRun(const gw::SweepRun& r) {
  std::cout << "seed " << r.c.seed << " " << r.c.kind << " " << r.c.dof << "dof lambda " << r.c.lambda_per_s
            << " start (" << r.c.start_x_m << ", " << r.c.start_y_m << ", " << r.c.start_z_m << " m, "
            << r.c.start_yaw_deg << " deg): " << gw::toString(r.outcome) << " after " << r.frames
            << " frames: " << r.reason()
            << (r.start_outside_restrictions ? " [start outside the restrictions]" : "")
            << (r.no_stable_grasp ? " [no stable grasp on the object]" : "") << "\n";
}

void dumpRun(const gw::SweepRun& r, const std::string& dir, const std::string& scenes) {
  const std::string path = dir + "/seed_" + std::to_string(r.c.seed) + ".json";
  gw::saveScene(gw::sweepScene(r.c, scenes), path);
  std::cout << "  replay: grasp-cli servo " << path << " --dof " << r.c.dof << " --lambda "
            << r.c.lambda_per_s << " --param convergence_threshold_px=1.5 --frames " << r.c.frame_budget
            << " --csv -\n";
}

}  // namespace

int main(int argc, char** argv) {
  long runs = 10000, seed = 1, jobs = 2;
  const char* src = std::getenv("GW_SOURCE_DIR");
  std::string scenes = std::string(src ? src : ".") + "/samples/scenes", dump;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--runs")
      runs = std::atol(argv[i + 1]);
    else if (k == "--seed")
      seed = std::atol(argv[i + 1]);
    else if (k == "--jobs")
      jobs = std::atol(argv[i + 1]);
    else if (k == "--scenes")
      scenes = argv[i + 1];
    else if (k == "--dump")
      dump = argv[i + 1];
    else {
      std::cerr << "unknown option " << k << "\n";
      return 2;
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  int violations = 0, done = 0, converged = 0;
  long frames = 0;
  auto report = [&](const gw::SweepRun& r) {
    ++done;
    frames += r.frames;
    violations += r.outcome == gw::SweepOutcome::Violation;
    converged += r.outcome == gw::SweepOutcome::Converged;
    if (done % 100 == 0)
      std::cerr << done << "/" << runs << " runs, " << converged << " converged, " << elapsed_s() << " s\n";
    if (r.outcome == gw::SweepOutcome::Converged) return;
    printRun(r);
    if (!dump.empty()) dumpRun(r, dump, scenes);
    std::cout.flush();
  };
  const auto res = gw::runSweep(static_cast<std::uint64_t>(seed), static_cast<int>(runs),
                                static_cast<int>(jobs), scenes, report);
  const double s = elapsed_s();
  std::cout << gw::sweepSummary(res) << runs << " runs, " << frames << " frames, " << s << " s wall, jobs "
            << jobs << ", first seed " << seed << "\n";
  return violations > 0 ? 1 : 0;
}
