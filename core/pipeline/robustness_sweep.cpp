#include "pipeline/robustness_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <sstream>

#include "pipeline/sweep_stats.hpp"
#include "pipeline/sweep_status.hpp"
#include "pipeline/work_pool.hpp"
#include "simulation/scene.hpp"

namespace gw {

namespace {
using sweep_stats::num;
using sweep_stats::quantile;
}  // namespace

std::string RobustnessOptions::validate() const {
  if (scene_path.empty()) return "no scene given";
  if (runs < 1) return "--runs must be >= 1, got " + std::to_string(runs);
  if (noise_gray.empty()) return "--noise needs at least one level";
  for (double n : noise_gray)
    if (!(n >= 0 && n <= 100)) return "--noise: " + num(n) + " is outside 0..100 gray levels";
  if (lambdas_per_s.empty()) return "--lambda needs at least one gain";
  for (double l : lambdas_per_s)
    if (!(l > 0 && l <= 20)) return "--lambda: " + num(l) + " is outside (0, 20] 1/s";
  for (double r : {range_x_m, range_y_m, range_z_m})
    if (!(r >= 0 && r <= 0.5)) return "--start-range: " + num(r) + " m is outside 0..0.5 m";
  if (!(range_yaw_deg >= 0 && range_yaw_deg <= 180))
    return "--start-range: yaw " + num(range_yaw_deg) + " deg is outside 0..180 deg";
  if (dof != 4 && dof != 6) return "--dof must be 4 or 6, got " + std::to_string(dof);
  if (!(blur_sigma_px >= 0 && blur_sigma_px <= 10))
    return "--blur: " + num(blur_sigma_px) + " px is outside 0..10";
  if (jobs < 1) return "--jobs must be >= 1";
  if (frame_budget < 0) return "--frames must be >= 0";
  return {};
}

std::vector<SweepCase> robustnessCases(const RobustnessOptions& o) {
  const Scene scene = loadScene(o.scene_path);  // InputError naming the file
  const Eigen::Vector3d t0 = scene.wMe0.translation();
  const double yaw0_deg = std::atan2(scene.wMe0.linear()(1, 0), scene.wMe0.linear()(0, 0)) * 180 / M_PI;
  std::vector<SweepCase> cases;
  std::uint64_t s = 0;
  for (double noise : o.noise_gray)
    for (double lambda : o.lambdas_per_s) {
      for (int k = 0; k < o.runs; ++k) {
        SweepCase c;
        c.seed = o.seed + s * static_cast<std::uint64_t>(o.runs) + static_cast<std::uint64_t>(k);
        std::mt19937_64 rng(c.seed);
        auto U = [&](double r) { return r > 0 ? std::uniform_real_distribution<double>(-r, r)(rng) : 0.0; };
        c.kind = std::filesystem::path(o.scene_path).stem().string();
        c.scene_path = o.scene_path;
        c.dof = o.dof;
        c.lambda_per_s = lambda;
        c.start_x_m = t0.x() + U(o.range_x_m);
        c.start_y_m = t0.y() + U(o.range_y_m);
        c.start_z_m = t0.z() + U(o.range_z_m);
        c.start_yaw_deg = yaw0_deg + U(o.range_yaw_deg);
        c.noise_sigma_gray = noise;
        c.blur_sigma_px = o.blur_sigma_px;
        c.frame_budget =
            o.frame_budget > 0 ? o.frame_budget : static_cast<int>(std::ceil(200 + 300 / lambda));
        cases.push_back(c);
      }
      ++s;
    }
  return cases;
}

std::vector<RobustnessSetting> summarizeRobustness(const RobustnessOptions& o,
                                                   const std::vector<SweepRun>& runs) {
  std::vector<RobustnessSetting> out;
  for (double noise : o.noise_gray)
    for (double lambda : o.lambdas_per_s) {
      RobustnessSetting st;
      st.noise_gray = noise;
      st.lambda_per_s = lambda;
      std::vector<double> frames, px, pos, yaw;
      for (const SweepRun& r : runs) {
        if (r.c.noise_sigma_gray != noise || r.c.lambda_per_s != lambda) continue;
        ++st.runs;
        ++st.stop_reasons[sweepStatus(r)];
        px.push_back(r.final_pixel_error_px);
        pos.push_back(std::abs(r.final_position_error_m));
        yaw.push_back(std::abs(r.final_yaw_error_deg));
        if (r.outcome == SweepOutcome::Converged) {
          ++st.converged;
          frames.push_back(r.frames);
          st.executed += !r.execution.empty();
          st.holds += r.holds();
        }
      }
      st.convergence_rate = st.runs ? static_cast<double>(st.converged) / st.runs : 0;
      st.success_rate = st.executed ? static_cast<double>(st.holds) / st.executed : NAN;
      st.frames_median = quantile(frames, 0.5);
      st.frames_p90 = quantile(frames, 0.9);
      st.pixel_error_median_px = quantile(px, 0.5);
      st.position_error_median_m = quantile(pos, 0.5);
      st.yaw_error_median_deg = quantile(yaw, 0.5);
      out.push_back(st);
    }
  return out;
}

std::vector<SweepRun> runRobustness(const RobustnessOptions& o, const std::atomic<bool>* cancel,
                                    const std::function<void(int, int)>& progress) {
  const std::vector<SweepCase> cases = robustnessCases(o);
  const int n = static_cast<int>(cases.size());
  std::vector<SweepRun> runs(cases.size());
  const std::vector<char> done = runPool(
      n, o.jobs,
      [&](int i) {
        runs[static_cast<std::size_t>(i)] = runSweepCase(cases[static_cast<std::size_t>(i)], "");
      },
      cancel, progress);
  std::vector<SweepRun> kept;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (done[i]) kept.push_back(std::move(runs[i]));
  return kept;
}

std::string robustnessRunsCsv(const std::vector<SweepRun>& runs) {
  std::ostringstream ss;
  ss << "seed,noise_gray,lambda_per_s,dof,start_x_m,start_y_m,start_z_m,start_yaw_deg,outcome,frames,"
        "final_pixel_error_px,final_position_error_m,final_yaw_error_deg,reason,execution,execution_reason\n";
  for (const SweepRun& r : runs) {
    std::string reason = sweepReasonText(r), why = r.execution_reason;
    std::replace(reason.begin(), reason.end(), '"', '\'');
    std::replace(why.begin(), why.end(), '"', '\'');
    char buf[400];
    std::snprintf(buf, sizeof buf, "%llu,%g,%g,%d,%.6f,%.6f,%.6f,%.4f,%s,%d,%.4f,%.6f,%.4f,",
                  static_cast<unsigned long long>(r.c.seed), r.c.noise_sigma_gray, r.c.lambda_per_s, r.c.dof,
                  r.c.start_x_m, r.c.start_y_m, r.c.start_z_m, r.c.start_yaw_deg, toString(r.outcome),
                  r.frames, r.final_pixel_error_px, r.final_position_error_m, r.final_yaw_error_deg);
    ss << buf << '"' << reason << "\"," << r.execution << ",\"" << why << "\"\n";
  }
  return ss.str();
}

std::string robustnessTable(const std::vector<RobustnessSetting>& settings) {
  std::ostringstream ss;
  ss << "noise_gray lambda_per_s runs converged_% frames_median frames_p90 pixel_error_median_px "
        "position_error_median_mm yaw_error_median_deg holds_%_of_converged stop_reasons\n";
  for (const RobustnessSetting& s : settings) {
    char buf[300];
    std::snprintf(buf, sizeof buf, "%g %g %d %.1f %.1f %.1f %.3f %.3f %.3f %.1f ", s.noise_gray,
                  s.lambda_per_s, s.runs, 100 * s.convergence_rate, s.frames_median, s.frames_p90,
                  s.pixel_error_median_px, 1000 * s.position_error_median_m, s.yaw_error_median_deg,
                  100 * s.success_rate);
    ss << buf << sweep_stats::countsText(sweepStatusCountsText(s.stop_reasons)) << "\n";
  }
  return ss.str();
}

}  // namespace gw
