#include "experiment_runner.hpp"

#include <memory>

#include "simulation/scene.hpp"

namespace gw::app {

std::string ExperimentResult::runsCsv() const {
  return search ? searchRunsCsv(search_runs) : robustnessRunsCsv(loop_runs);
}

std::string ExperimentResult::tableText() const {
  return search ? searchTable(search_table) : robustnessTable(loop_table);
}

ExperimentRunner::ExperimentRunner(QObject* parent) : BackgroundJob(tr("an experiment"), parent) {}

void ExperimentRunner::run(int total, ExperimentResult seed, std::function<void(ExperimentResult&)> body) {
  launch(total, [this, seed = std::move(seed), body = std::move(body)] {
    auto r = std::make_shared<ExperimentResult>(seed);
    try {
      body(*r);
    } catch (const std::exception& e) {
      r->error = QString::fromStdString(e.what());
    }
    r->cancelled = cancelRequested();
    deliver([this, r] {
      last_ = *r;
      return r->error;
    });
  });
}

bool ExperimentRunner::startClosedLoop(const RobustnessOptions& o) {
  const std::string invalid = o.validate();
  if (!begin(invalid.empty() ? invalid : "experiment: " + invalid)) return false;
  ExperimentResult seed;
  seed.loop = o;
  run(static_cast<int>(o.noise_gray.size() * o.lambdas_per_s.size()) * o.runs, seed,
      [this, o](ExperimentResult& r) {
        const Eigen::Vector3d t0 = loadScene(o.scene_path).wMe0.translation();
        r.start_x_m = t0.x(), r.start_y_m = t0.y();
        r.loop_runs = runRobustness(o, cancelFlag(), progressReporter());
        r.loop_table = summarizeRobustness(o, r.loop_runs);
      });
  return true;
}

bool ExperimentRunner::startSearch(const SearchRobustnessOptions& o, const ParameterSet& params) {
  const std::string invalid = o.validate();
  if (!begin(invalid.empty() ? invalid : "experiment: " + invalid)) return false;
  ExperimentResult seed;
  seed.search = true;
  seed.search_options = o;
  run(static_cast<int>(o.noise_gray.size() * o.blur_px.size()) * o.runs, seed,
      [this, o, params](ExperimentResult& r) {
        r.search_runs = runSearchRobustness(o, params, cancelFlag(), progressReporter());
        r.search_table = summarizeSearch(o, r.search_runs);
      });
  return true;
}

}  // namespace gw::app
