#include "pipeline/closed_loop_sweep.hpp"

#include "pipeline/sweep_status.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <random>
#include <sstream>

#include "pipeline/engine.hpp"
#include "pipeline/sweep_stats.hpp"
#include "pipeline/sweep_status.hpp"
#include "pipeline/work_pool.hpp"
#include "simulation/simulated_world.hpp"

namespace gw {

const std::vector<std::string>& sweepKinds() {
  static const std::vector<std::string> k = {"default",    "connector", "plate_with_hole",
                                             "silhouette", "landmark",  "random_polygon"};
  return k;
}

std::string SweepRun::reason() const { return sweepReasonText(*this); }

SweepCase sweepCase(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  SweepCase c;
  c.seed = seed;
  c.kind = sweepKinds()[std::uniform_int_distribution<std::size_t>(0, sweepKinds().size() - 1)(rng)];
  c.dof = U(0, 1) < 0.5 ? 4 : 6;
  c.lambda_per_s = U(0.6, 1.5);
  c.start_x_m = U(-0.05, 0.05), c.start_y_m = U(-0.05, 0.05), c.start_z_m = U(-0.03, 0.03);
  c.start_yaw_deg = U(-150, 150);
  c.object_dx_m = U(-0.01, 0.01), c.object_dy_m = U(-0.01, 0.01), c.object_dyaw_deg = U(-30, 30);
  c.object_ddepth_m = U(-0.03, 0.03);
  c.noise_sigma_gray = U(0, 3), c.blur_sigma_px = U(0, 1);
  c.frame_budget = static_cast<int>(std::ceil(200 + 300 / c.lambda_per_s));
  return c;
}

namespace {
/// Star-shaped polygon: n sorted angles, radii in [0.6, 1] R (metres, object frame).
Ring2d randomPolygon(std::mt19937_64& rng) {
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  const int n = std::uniform_int_distribution<int>(5, 12)(rng);
  const double R = U(0.025, 0.05);
  std::vector<double> a(static_cast<std::size_t>(n));
  for (double& x : a) x = U(0, 2 * M_PI);
  std::sort(a.begin(), a.end());
  Ring2d ring;
  for (double t : a) {
    const double r = R * U(0.6, 1.0);
    ring.emplace_back(r * std::cos(t), r * std::sin(t));
  }
  return ring;
}
}  // namespace

Scene sweepScene(const SweepCase& c, const std::string& scenes_dir) {
  const bool random = c.kind == "random_polygon";
  Scene s = loadScene(!c.scene_path.empty()
                          ? c.scene_path
                          : scenes_dir + "/" + (random ? std::string("default") : c.kind) + ".json");
  s.motion = MotionScript{};
  s.render.noise_sigma_gray = c.noise_sigma_gray;
  s.render.blur_sigma_px = c.blur_sigma_px;
  s.render.seed = c.seed;
  s.wMe0 = poseXyzYaw(c.start_x_m, c.start_y_m, c.start_z_m, c.start_yaw_deg * M_PI / 180);
  for (PlanarObject& o : s.objects) {
    if (o.role != ObjectRole::Object && !(c.kind == "landmark" && o.role == ObjectRole::Landmark)) continue;
    if (random) {
      std::mt19937_64 rng(c.seed ^ 0x9e3779b97f4a7c15ULL);
      o.outline_m = randomPolygon(rng);
      o.holes_m.clear();
    }
    o.x_m += c.object_dx_m, o.y_m += c.object_dy_m, o.yaw_rad += c.object_dyaw_deg * M_PI / 180;
    o.depth_m += c.object_ddepth_m;
  }
  return s;
}

namespace {
/// None when the command sent to the actuator this frame is admissible, else what is wrong
/// (the velocities in `detail` when over the limit).
SweepViolation actuatorViolation(const ControlOutput& o, const ControlParams& p, std::string& detail) {
  const double lin = o.velocity.head<3>().norm(), ang = o.velocity.tail<3>().norm();
  if (!o.velocity.allFinite()) return SweepViolation::NonFiniteVelocity;
  if (lin > p.max_linear_mps * (1 + 1e-9) || ang > p.max_angular_radps * (1 + 1e-9)) {
    detail = "(" + std::to_string(lin) + " m/s, " + std::to_string(ang) + " rad/s)";
    return SweepViolation::OverLimitVelocity;
  }
  if (o.state == ControlState::Stopped && (o.reason_text.empty() || !o.velocity.isZero(0)))
    return SweepViolation::StopWithoutReason;
  if (o.state == ControlState::Converged && !o.velocity.isZero(0)) return SweepViolation::ConvergedMoving;
  return SweepViolation::None;
}

/// The frame after convergence shows the closed grasp: keeps its outcome; a robot still
/// commanded or moving then is a Violation.
void recordExecution(Engine& e, SweepRun& run) {
  const auto r = e.step();
  const auto* world = dynamic_cast<const SimulatedWorld*>(e.source());
  if (!r || !r->execution) {
    run.outcome = SweepOutcome::Violation;
    run.violation = SweepViolation::NotExecuted;
    return;
  }
  const ExecutionResult& x = r->execution->result;
  run.execution = name(x.outcome);
  run.execution_reason =
      x.outcome == ExecutionOutcome::Blocked && !x.blocked_by.empty() ? x.blocked_by : x.message;
  if (!r->control.velocity.isZero(0) || !world || !world->robot().velocity().isZero()) {
    run.outcome = SweepOutcome::Violation;
    run.violation = SweepViolation::MovesAfterGrasp;
  }
}

SweepRun runCase(const SweepCase& c, const std::string& scenes_dir) {
  SweepRun run;
  run.c = c;
  Engine e;
  e.parameters().set("control_dof", std::to_string(c.dof));
  e.parameters().set("lambda_per_s", c.lambda_per_s);
  e.parameters().set("convergence_threshold_px", 1.5);  // contour-snapped points jitter with noise
  e.parameters().set("servo_execute", c.execute);
  for (const auto& [name, value] : c.params) e.parameters().set(name, value);
  e.setSource(std::make_unique<SimulatedWorld>(sweepScene(c, scenes_dir)));
  const ControlParams cp = ControlParams::fromParameters(e.parameters());
  int stopped = 0;
  while (run.frames < c.frame_budget) {
    const auto r = e.step();
    if (!r) break;
    ++run.frames;
    const ControlOutput& o = r->control;
    run.final_pixel_error_px = o.pixel_error_px;
    if (r->robot.desired_known) {
      run.final_position_error_m = r->robot.position_error_m;
      run.final_yaw_error_deg = r->robot.yaw_error_deg;
    }
    if (run.frames == 1) {
      run.start_outside_restrictions =
          o.reason == StopReason::ObjectOutOfImage || o.reason == StopReason::TargetInfeasible;
      run.no_stable_grasp = !run.start_outside_restrictions && r->search_ran && r->left_search.selected < 0;
    }
    if (const SweepViolation v = actuatorViolation(o, cp, run.detail); v != SweepViolation::None) {
      run.violation = v;
      return run;
    }
    if (o.state == ControlState::Converged) {
      run.outcome = SweepOutcome::Converged;
      if (c.execute) recordExecution(e, run);
      return run;
    }
    stopped = o.state == ControlState::Stopped ? stopped + 1 : 0;
    if (stopped >= kStopFrames) {
      run.outcome = SweepOutcome::Stopped;
      run.stop_reason = o.reason;
      run.detail = o.reason_text;
      return run;
    }
  }
  run.outcome = SweepOutcome::BudgetExhausted;
  return run;
}
}  // namespace

SweepRun runSweepCase(const SweepCase& c, const std::string& scenes_dir) {
  try {
    return runCase(c, scenes_dir);
  } catch (const std::exception& ex) {
    SweepRun run;
    run.c = c;
    run.violation = SweepViolation::Exception;
    run.detail = ex.what();
    return run;
  }
}

std::vector<SweepRun> runSweep(std::uint64_t first_seed, int n, int jobs, const std::string& scenes_dir,
                               const std::function<void(const SweepRun&)>& on_run,
                               const std::vector<std::pair<std::string, ParamValue>>& params) {
  std::vector<SweepRun> runs(static_cast<std::size_t>(std::max(0, n)));
  std::mutex report;
  runPool(n, jobs, [&](int i) {
    SweepCase c = sweepCase(first_seed + i);
    c.params = params;
    runs[static_cast<std::size_t>(i)] = runSweepCase(c, scenes_dir);
    if (!on_run) return;
    const std::lock_guard<std::mutex> lock(report);
    on_run(runs[static_cast<std::size_t>(i)]);
  });
  return runs;
}

std::string sweepSummary(const std::vector<SweepRun>& runs) {
  struct Row {
    int n = 0, outcome[4] = {0, 0, 0, 0}, inside = 0, inside_converged = 0, servoable = 0,
        servoable_converged = 0, executed = 0, holds = 0;
    std::map<std::string, int> failed;  ///< outcome of the executed grasps that do not hold
  };
  std::map<std::string, Row> rows;
  for (const SweepRun& r : runs)
    for (const std::string& key : {r.c.kind + " " + std::to_string(r.c.dof) + "dof",
                                   std::string("all ") + std::to_string(r.c.dof) + "dof"}) {
      Row& row = rows[key];
      ++row.n;
      ++row.outcome[static_cast<int>(r.outcome)];
      row.inside += !r.start_outside_restrictions;
      row.inside_converged += !r.start_outside_restrictions && r.outcome == SweepOutcome::Converged;
      row.servoable += r.servoable();
      row.servoable_converged += r.servoable() && r.outcome == SweepOutcome::Converged;
      if (r.outcome != SweepOutcome::Converged || r.execution.empty()) continue;
      ++row.executed;
      row.holds += r.holds();
      if (!r.holds()) ++row.failed[r.execution];
    }
  std::ostringstream ss;
  ss << "kind dof, runs, converged %, stopped, budget exhausted, violations, starts inside the "
        "restrictions, of which converged %, servoable starts (inside, with a stable grasp), of which "
        "converged %, converged runs that closed the grasp, of which hold %, the others\n";
  for (const auto& [key, row] : rows)
    ss << key << ", " << row.n << ", " << 100.0 * row.outcome[0] / row.n << ", " << row.outcome[1] << ", "
       << row.outcome[2] << ", " << row.outcome[3] << ", " << row.inside << ", "
       << (row.inside ? 100.0 * row.inside_converged / row.inside : 0.0) << ", " << row.servoable << ", "
       << (row.servoable ? 100.0 * row.servoable_converged / row.servoable : 0.0) << ", " << row.executed
       << ", " << (row.executed ? 100.0 * row.holds / row.executed : 0.0) << ", "
       << sweep_stats::countsText(row.failed) << "\n";
  return ss.str();
}

}  // namespace gw
