#include "benchmark_runner.hpp"

#include <memory>

namespace gw::app {

BenchmarkRunner::BenchmarkRunner(QObject* parent) : BackgroundJob(tr("a benchmark"), parent) {}

bool BenchmarkRunner::start(const QString& dataset, const EvaluationOptions& options, int jobs) {
  std::vector<DatasetView> views;
  std::string invalid;
  try {
    views = listJacquardViews(dataset.toStdString());
  } catch (const std::exception& e) {
    invalid = std::string("benchmark: ") + e.what();
  }
  if (!begin(invalid)) return false;
  const int total = static_cast<int>(views.size());  // before the move below
  launch(total, [this, dataset, options, jobs, views = std::move(views)] {
    auto r = std::make_shared<BenchmarkResult>();
    r->dataset = dataset;
    r->options = options;
    try {
      r->rows = evaluateViews(views, options, jobs, progressReporter(), cancelFlag());
      // Rows keep the dataset's order: walk both lists to pair each row with its view.
      for (std::size_t v = 0, i = 0; v < views.size() && i < r->rows.size(); ++v)
        if (views[v].name == r->rows[i].name) r->views.push_back(views[v]), ++i;
      r->summary = summarize(r->rows);
    } catch (const std::exception& e) {
      r->error = QString::fromStdString(e.what());
    }
    r->cancelled = cancelRequested() && r->rows.size() < views.size();
    deliver([this, r] {
      last_ = *r;
      return r->error;
    });
  });
  return true;
}

}  // namespace gw::app
