#include "experiment_runner.hpp"

#include <QMetaObject>

#include "simulation/scene.hpp"

namespace gw::app {

std::string ExperimentResult::runsCsv() const {
  return search ? searchRunsCsv(search_runs) : robustnessRunsCsv(loop_runs);
}

std::string ExperimentResult::tableText() const {
  return search ? searchTable(search_table) : robustnessTable(loop_table);
}

ExperimentRunner::ExperimentRunner(QObject* parent) : QObject(parent) {}

ExperimentRunner::~ExperimentRunner() {
  cancel_ = true;
  if (thread_.joinable()) thread_.join();
}

bool ExperimentRunner::begin(const std::string& invalid) {
  if (running_) {
    emit failed(tr("an experiment is already running"));
    return false;
  }
  if (!invalid.empty()) {
    emit failed(tr("experiment: %1").arg(QString::fromStdString(invalid)));
    return false;
  }
  if (thread_.joinable()) thread_.join();
  cancel_ = false;
  running_ = true;
  return true;
}

void ExperimentRunner::deliver(std::shared_ptr<ExperimentResult> r) {
  QMetaObject::invokeMethod(
      this,
      [this, r] {
        running_ = false;
        last_ = *r;
        if (!r->error.isEmpty()) emit failed(r->error);
        emit finished();
      },
      Qt::QueuedConnection);
}

namespace {
auto progressTo(ExperimentRunner* self) {
  return [self](int done, int total) {
    QMetaObject::invokeMethod(
        self, [self, done, total] { emit self->progress(done, total); }, Qt::QueuedConnection);
  };
}
}  // namespace

bool ExperimentRunner::startClosedLoop(const RobustnessOptions& o) {
  if (!begin(o.validate())) return false;
  emit started(static_cast<int>(o.noise_gray.size() * o.lambdas_per_s.size()) * o.runs);
  thread_ = std::thread([this, o] {
    auto r = std::make_shared<ExperimentResult>();
    r->loop = o;
    try {
      const Eigen::Vector3d t0 = loadScene(o.scene_path).wMe0.translation();
      r->start_x_m = t0.x(), r->start_y_m = t0.y();
      r->loop_runs = runRobustness(o, &cancel_, progressTo(this));
      r->loop_table = summarizeRobustness(o, r->loop_runs);
    } catch (const std::exception& e) {
      r->error = QString::fromStdString(e.what());
    }
    r->cancelled = cancel_;
    deliver(r);
  });
  return true;
}

bool ExperimentRunner::startSearch(const SearchRobustnessOptions& o, const ParameterSet& params) {
  if (!begin(o.validate())) return false;
  emit started(static_cast<int>(o.noise_gray.size() * o.blur_px.size()) * o.runs);
  thread_ = std::thread([this, o, params] {
    auto r = std::make_shared<ExperimentResult>();
    r->search = true;
    r->search_options = o;
    try {
      r->search_runs = runSearchRobustness(o, params, &cancel_, progressTo(this));
      r->search_table = summarizeSearch(o, r->search_runs);
    } catch (const std::exception& e) {
      r->error = QString::fromStdString(e.what());
    }
    r->cancelled = cancel_;
    deliver(r);
  });
  return true;
}

}  // namespace gw::app
