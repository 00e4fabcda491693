#pragma once
// Runs the built-in grasp benchmark (core/evaluation/grasp_evaluation.hpp, the same
// evaluateViews() as `grasp-cli eval`) on a Jacquard-format dataset in a worker thread
// of its own, off the engine's thread: progress(done, total) after each view, cancel()
// (no further view starts), finished() with the rows evaluated so far and their
// summary. The Session owns one; the Benchmark dock only listens to it.
#include <QString>

#include "background_job.hpp"
#include "evaluation/grasp_evaluation.hpp"

namespace gw::app {

struct BenchmarkResult {
  QString dataset;
  bool cancelled = false;
  QString error;  ///< empty when it ran
  EvaluationOptions options;
  std::vector<ViewEvaluation> rows;  ///< the views evaluated, in dataset order
  std::vector<DatasetView> views;    ///< views[i] is the view of rows[i]
  EvaluationSummary summary;         ///< summarize(rows)
};

class BenchmarkRunner : public BackgroundJob {
  Q_OBJECT
 public:
  explicit BenchmarkRunner(QObject* parent = nullptr);

  /// Lists the dataset's views and starts; false (and failed()) when one runs or the
  /// folder holds no Jacquard view (the message names the folder).
  bool start(const QString& dataset, const EvaluationOptions& options, int jobs);
  const BenchmarkResult& last() const { return last_; }

 private:
  BenchmarkResult last_;
};

}  // namespace gw::app
