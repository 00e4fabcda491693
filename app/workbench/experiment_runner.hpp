#pragma once
// Runs a robustness experiment (core/pipeline/robustness_sweep.hpp: closed loops per
// noise x lambda; search_robustness.hpp: the grasp search per noise x blur) in a worker
// thread of its own, off the engine's thread: progress(done, total) while it runs,
// cancel() between runs, finished() with the results (the runs done so far when
// cancelled). The Session owns one; the Experiments dock only listens to it.
#include <QString>

#include "background_job.hpp"
#include "common/parameters.hpp"
#include "pipeline/robustness_sweep.hpp"
#include "pipeline/search_robustness.hpp"

namespace gw::app {

struct ExperimentResult {
  bool search = false;  ///< grasp search (else closed loop)
  bool cancelled = false;
  QString error;  ///< a bad input (unreadable scene ...), empty when it ran
  RobustnessOptions loop;
  std::vector<SweepRun> loop_runs;
  std::vector<RobustnessSetting> loop_table;
  double start_x_m = 0, start_y_m = 0;  ///< the scene's start (the start plot's origin)
  SearchRobustnessOptions search_options;
  std::vector<SearchRun> search_runs;
  std::vector<SearchSetting> search_table;

  /// The per-run CSV (robustnessRunsCsv / searchRunsCsv) and the per-setting table text.
  std::string runsCsv() const;
  std::string tableText() const;
};

class ExperimentRunner : public BackgroundJob {
  Q_OBJECT
 public:
  explicit ExperimentRunner(QObject* parent = nullptr);

  /// Starts a closed-loop experiment; false (and failed()) when one runs or `o` is invalid.
  bool startClosedLoop(const RobustnessOptions& o);
  /// Starts a grasp-search experiment with `params` (perception + grasp parameters).
  bool startSearch(const SearchRobustnessOptions& o, const ParameterSet& params);
  const ExperimentResult& last() const { return last_; }

 private:
  /// Runs `body` (which fills the result) on the job's thread and delivers the result.
  void run(int total, ExperimentResult seed, std::function<void(ExperimentResult&)> body);

  ExperimentResult last_;
};

}  // namespace gw::app
