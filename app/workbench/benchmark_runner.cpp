#include "benchmark_runner.hpp"

#include <QMetaObject>

#include "common/error.hpp"

namespace gw::app {

BenchmarkRunner::BenchmarkRunner(QObject* parent) : QObject(parent) {}

BenchmarkRunner::~BenchmarkRunner() {
  cancel_ = true;
  if (thread_.joinable()) thread_.join();
}

bool BenchmarkRunner::start(const QString& dataset, const EvaluationOptions& options, int jobs) {
  if (running_) {
    emit failed(tr("a benchmark is already running"));
    return false;
  }
  std::vector<DatasetView> views;
  try {
    views = listJacquardViews(dataset.toStdString());
  } catch (const std::exception& e) {
    emit failed(tr("benchmark: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  if (thread_.joinable()) thread_.join();
  cancel_ = false;
  running_ = true;
  emit started(static_cast<int>(views.size()));
  thread_ = std::thread([this, dataset, options, jobs, views = std::move(views)] {
    auto r = std::make_shared<BenchmarkResult>();
    r->dataset = dataset;
    r->options = options;
    try {
      auto report = [this](int done, int total) {
        QMetaObject::invokeMethod(
            this, [this, done, total] { emit progress(done, total); }, Qt::QueuedConnection);
      };
      r->rows = evaluateViews(views, options, jobs, report, &cancel_);
      // Rows keep the dataset's order: walk both lists to pair each row with its view.
      for (std::size_t v = 0, i = 0; v < views.size() && i < r->rows.size(); ++v)
        if (views[v].name == r->rows[i].name) r->views.push_back(views[v]), ++i;
      r->summary = summarize(r->rows);
    } catch (const std::exception& e) {
      r->error = QString::fromStdString(e.what());
    }
    r->cancelled = cancel_ && r->rows.size() < views.size();
    QMetaObject::invokeMethod(
        this,
        [this, r] {
          running_ = false;
          last_ = *r;
          if (!r->error.isEmpty()) emit failed(r->error);
          emit finished();
        },
        Qt::QueuedConnection);
  });
  return true;
}

}  // namespace gw::app
