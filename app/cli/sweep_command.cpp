// grasp-cli sweep: robustness experiments. Closed loop: N seeded loops per
// setting (noise x lambda) over random start poses (core/pipeline/robustness_sweep.hpp);
// --search: the grasp search against noise x blur (core/pipeline/search_robustness.hpp).
// --property: the closed-loop property sweep over seeded random cases (closed_loop_sweep.hpp).
// Prints the per-setting table; --csv every run, --png the plots (sweep_plot.hpp).
#include <chrono>
#include <iostream>
#include <sstream>

#include "command.hpp"
#include "common/error.hpp"
#include "grasp/grasp.hpp"
#include "options.hpp"
#include "perception/perception.hpp"
#include "pipeline/grasp_readiness.hpp"
#include "pipeline/robustness_sweep.hpp"
#include "pipeline/search_robustness.hpp"
#include "sweep_plot.hpp"
#include "tracking/tracking_params.hpp"

namespace gw::cli {
namespace {

struct SweepOptions {
  std::vector<std::string> inputs;
  bool search = false, property = false;
  long runs = 20, dof = 4, jobs = 1, frames = 0;
  std::string noise = "0,2", lambda = "1", blur, start_range = "0.03,0.03,0.02,60", csv, png;
  long long seed = 1;
  std::unique_ptr<ParameterOptions> params;
};

int runClosedLoop(const SweepOptions& o) {
  RobustnessOptions r;
  r.scene_path = o.inputs[0];
  r.runs = static_cast<int>(o.runs);
  r.noise_gray = numberList("--noise", o.noise);
  r.lambdas_per_s = numberList("--lambda", o.lambda);
  const std::vector<double> range = numberList("--start-range", o.start_range);
  if (range.size() != 4) throw UsageError("--start-range expects x_m,y_m,z_m,yaw_deg (4 numbers)");
  r.range_x_m = range[0], r.range_y_m = range[1], r.range_z_m = range[2], r.range_yaw_deg = range[3];
  r.dof = static_cast<int>(o.dof);
  if (!o.blur.empty()) {
    const std::vector<double> b = numberList("--blur", o.blur);
    if (b.size() != 1) throw UsageError("--blur: the closed loop takes one camera blur (px)");
    r.blur_sigma_px = b[0];
  }
  r.seed = static_cast<std::uint64_t>(o.seed);
  r.jobs = static_cast<int>(o.jobs);
  r.frame_budget = static_cast<int>(o.frames);
  if (const std::string bad = r.validate(); !bad.empty()) throw UsageError(bad);
  const std::vector<SweepRun> runs = runRobustness(r);
  const std::vector<RobustnessSetting> table = summarizeRobustness(r, runs);
  std::cout << "scene: " << r.scene_path << ", " << r.dof << " d.o.f., " << r.runs
            << " runs per setting, seed " << r.seed << "\n"
            << robustnessTable(table);
  if (!o.csv.empty()) writeOutput(o.csv, robustnessRunsCsv(runs));
  if (!o.png.empty()) writeRobustnessPng(o.png, r, table, runs);
  return 0;
}

int runSearch(const SweepOptions& o) {
  SearchRobustnessOptions s;
  s.input_path = o.inputs[0];
  s.runs = static_cast<int>(o.runs);
  s.noise_gray = numberList("--noise", o.noise);
  s.blur_px = numberList("--blur", o.blur.empty() ? "0" : o.blur);
  s.seed = static_cast<std::uint64_t>(o.seed);
  s.jobs = static_cast<int>(o.jobs);
  if (const std::string bad = s.validate(); !bad.empty()) throw UsageError(bad);
  ParameterSet params(PerceptionParams::specs());
  params.add(GraspParams::specs());
  o.params->apply(params);
  const std::vector<SearchRun> runs = runSearchRobustness(s, params);
  const std::vector<SearchSetting> table = summarizeSearch(s, runs);
  std::cout << "grasp search on " << s.input_path << ", " << s.runs << " runs per setting, seed " << s.seed
            << "\n"
            << searchTable(table);
  if (!o.csv.empty()) writeOutput(o.csv, searchRunsCsv(runs));
  if (!o.png.empty()) writeSearchPng(o.png, s, table);
  return 0;
}

/// The parameters a sweep's --param can set: perception, grasp search, tracking and whether
/// convergence waits for a grasp that holds (converge_on_hold).
ParameterSet sweepParameters() {
  ParameterSet set(PerceptionParams::specs());
  set.add(GraspParams::specs());
  set.add(TrackingParams::specs());
  set.add(ReadinessParams::specs());
  return set;
}

/// The closed-loop property sweep (core/pipeline/closed_loop_sweep.hpp) over the scenes of
/// the folder o.inputs[0]: every run that did not converge or whose grasp did not hold is
/// printed as it ends, a progress line goes to stderr every 100 runs. Exit 1 on a violation.
int runProperty(const SweepOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  int done = 0, converged = 0, holds = 0, violations = 0;
  auto report = [&](const SweepRun& r) {
    ++done;
    converged += r.outcome == SweepOutcome::Converged;
    holds += r.outcome == SweepOutcome::Converged && r.holds();
    violations += r.outcome == SweepOutcome::Violation;
    if (done % 100 == 0)
      std::cerr << done << "/" << o.runs << " runs, " << converged << " converged, " << holds << " hold, "
                << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
    if (r.outcome == SweepOutcome::Converged && r.holds()) return;
    std::cout << "seed " << r.c.seed << " " << r.c.kind << " " << r.c.dof << "dof: " << toString(r.outcome)
              << " after " << r.frames << " frames" << (r.reason().empty() ? "" : ": " + r.reason())
              << (r.execution.empty() ? "" : "; grasp " + r.execution + ": " + r.execution_reason)
              << (r.servoable() ? "" : " [not servoable]") << "\n";
  };
  ParameterSet set = sweepParameters();  // --param: every case runs with these settings
  o.params->apply(set);
  std::vector<std::pair<std::string, ParamValue>> params;
  for (const ParamSpec& s : set.specs())
    if (!set.isDefault(s.name)) params.emplace_back(s.name, set.value(s.name));
  const std::vector<SweepRun> runs = runSweep(static_cast<std::uint64_t>(o.seed), static_cast<int>(o.runs),
                                              static_cast<int>(o.jobs), o.inputs[0], report, params);
  std::cout << sweepSummary(runs) << o.runs << " runs, first seed " << o.seed << ", jobs " << o.jobs << ", "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s wall\n";
  if (!o.csv.empty()) writeOutput(o.csv, robustnessRunsCsv(runs));
  return violations > 0 ? 1 : 0;
}

int runSweepCommand(const SweepOptions& o) {
  if (o.params->listRequested()) {
    o.params->print(std::cout);
    return 0;
  }
  requirePositionals(o.inputs, 1, "expected a scene (or, with --search, an image or scene)", "one input");
  if (o.runs < 1) throw UsageError("--runs must be >= 1, got " + std::to_string(o.runs));
  if (o.jobs < 1 || o.jobs > 64) throw UsageError("--jobs must be in 1..64, got " + std::to_string(o.jobs));
  if (o.seed < 0) throw UsageError("--seed must be >= 0");
  if (o.search && o.property) throw UsageError("--search and --property exclude each other");
  if (o.property) return runProperty(o);
  return o.search ? runSearch(o) : runClosedLoop(o);
}

Runner defineSweep(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  app.add_option("INPUT", o->inputs, "the scene (SCENE.json); with --search an image or a scene");
  app.add_flag("--search", o->search,
               "the grasp search against --noise and --blur instead of the closed loop");
  app.add_flag("--property", o->property,
               "the closed-loop property sweep: INPUT is the scenes folder (samples/scenes); --runs seeded "
               "random cases (kind, object pose, noise, start, lambda, 4/6 d.o.f.), each closing the grasp "
               "at convergence; the table per kind and d.o.f.");
  app.add_option("--runs", o->runs, "runs per setting (default 20)")->type_name("N")->check(integerText());
  app.add_option("--noise", o->noise, "image noise sigmas, gray levels (default 0,2)")->type_name("A,B,..");
  app.add_option("--lambda", o->lambda, "closed loop: gains, 1/s (default 1)")->type_name("L[,L2..]");
  app.add_option("--blur", o->blur,
                 "camera blur sigma, px (closed loop: one value, default 0.7; --search: levels)")
      ->type_name("B[,B2..]");
  app.add_option("--start-range", o->start_range,
                 "closed loop: start poses uniform in the scene's start +- this (default 0.03,0.03,0.02,60)")
      ->type_name("x_m,y_m,z_m,yaw_deg");
  app.add_option("--dof", o->dof, "closed loop: 4 or 6 d.o.f. (default 4)")
      ->type_name("4|6")
      ->check(integerText());
  app.add_option("--frames", o->frames, "closed loop: frame budget per run (default 200 + 300/lambda)")
      ->type_name("N")
      ->check(integerText());
  app.add_option("--jobs", o->jobs, "threads (default 1)")->type_name("N")->check(integerText());
  app.add_option("--seed", o->seed, "first seed (default 1)")->type_name("S")->check(integerText());
  app.add_option("--csv", o->csv, "every run, one row each, to FILE (- for stdout)")->type_name("FILE|-");
  app.add_option("--png", o->png, "the plots to FILE (PNG)")->type_name("FILE");
  o->params = std::make_unique<ParameterOptions>(app, sweepParameters().specs());
  return [o] { return runSweepCommand(*o); };
}

const Registration sweepCommand{
    "sweep",
    "robustness experiments: seeded closed loops per noise level and gain over random "
    "start poses, or (--search) the grasp search against noise and blur",
    &defineSweep};

}  // namespace
}  // namespace gw::cli
