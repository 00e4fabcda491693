#pragma once
// Robustness experiments on the closed loop (Monte-Carlo): for each setting
// (image noise sigma x gain lambda) N seeded closed loops on one scene, from start poses
// drawn uniformly in scene.wMe0 +- range (x, y, z in m, yaw in deg). Each run is a
// SweepCase of closed_loop_sweep.hpp (scene_path set, no object offset) run by
// runSweepCase(); its seed is first_seed + setting * runs + run, so a run is reproducible
// alone and the whole table is the same for the same options, whatever the job count.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "pipeline/closed_loop_sweep.hpp"
#include "pipeline/sweep_status.hpp"

namespace gw {

struct RobustnessOptions {
  std::string scene_path;                ///< the scene (SCENE.json)
  int runs = 20;                         ///< runs per setting (>= 1)
  std::vector<double> noise_gray{0, 2};  ///< image noise sigma levels (gray levels, >= 0)
  std::vector<double> lambdas_per_s{1};  ///< gains lambda (1/s, > 0)
  double range_x_m = 0.03, range_y_m = 0.03, range_z_m = 0.02, range_yaw_deg = 60;  ///< start +- range
  int dof = 4;                                                                      ///< 4 or 6
  double blur_sigma_px = 0.7;  ///< camera blur of every run (px)
  std::uint64_t seed = 1;
  int jobs = 1;
  int frame_budget = 0;  ///< per run; 0: 200 + 300 / lambda frames (as sweepCase)

  /// Empty when valid, else what is wrong ("--noise: -1 is below 0", "--runs must be >= 1"...).
  std::string validate() const;
};

/// The cases of the experiment, setting-major: setting s = (noise i, lambda j) with
/// s = i * lambdas + j; case k of setting s has seed first_seed + s * runs + k.
std::vector<SweepCase> robustnessCases(const RobustnessOptions& o);

struct RobustnessSetting {
  double noise_gray = 0, lambda_per_s = 0;
  int runs = 0, converged = 0;
  double convergence_rate = 0;                   ///< converged / runs (0..1)
  int executed = 0, holds = 0;                   ///< converged runs that closed the grasp, that held
  double success_rate = NAN;                     ///< holds / executed (0..1), NaN when none executed
  double frames_median = NAN, frames_p90 = NAN;  ///< frames to converge, converged runs only
  double pixel_error_median_px = NAN;            ///< final pixel error, all runs
  double position_error_median_m = NAN,
         yaw_error_median_deg = NAN;  ///< |final pose error|, runs with a target
  /// Runs per outcome, stopped runs per stop reason (sweepStatusText formats the keys).
  std::map<SweepStatus, int> stop_reasons;
};

/// Per setting, in robustnessCases() order. Runs of other settings are ignored.
std::vector<RobustnessSetting> summarizeRobustness(const RobustnessOptions& o,
                                                   const std::vector<SweepRun>& runs);

/// Runs the cases on o.jobs threads; `progress(done, total)` after each run (any thread);
/// stops early when `cancel` becomes true (the runs not done are absent from the result,
/// which is in case order).
std::vector<SweepRun> runRobustness(const RobustnessOptions& o, const std::atomic<bool>* cancel = nullptr,
                                    const std::function<void(int, int)>& progress = {});

/// One row per run: seed,noise_gray,lambda_per_s,dof,start_x_m,start_y_m,start_z_m,start_yaw_deg,
/// outcome,frames,final_pixel_error_px,final_position_error_m,final_yaw_error_deg,reason,execution
/// (the grasp closed at convergence: holds, slips, blocked, misses; empty when not executed),
/// execution_reason.
std::string robustnessRunsCsv(const std::vector<SweepRun>& runs);
/// One row per setting (text table, fixed precision: equal runs give equal text).
std::string robustnessTable(const std::vector<RobustnessSetting>& settings);

}  // namespace gw
