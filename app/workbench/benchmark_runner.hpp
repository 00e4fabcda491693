#pragma once
// Runs the built-in grasp benchmark (core/evaluation/grasp_evaluation.hpp, the same
// evaluateViews() as `grasp-cli eval`) on a Jacquard-format dataset in a worker thread
// of its own, off the engine's thread: progress(done, total) after each view, cancel()
// (no further view starts), finished() with the rows evaluated so far and their
// summary. The Session owns one; the Benchmark dock only listens to it.
#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <thread>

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

class BenchmarkRunner : public QObject {
  Q_OBJECT
 public:
  explicit BenchmarkRunner(QObject* parent = nullptr);
  ~BenchmarkRunner() override;  ///< cancels and joins

  bool running() const { return running_; }
  /// Lists the dataset's views and starts; false (and failed()) when one runs or the
  /// folder holds no Jacquard view (the message names the folder).
  bool start(const QString& dataset, const EvaluationOptions& options, int jobs);
  void cancel() { cancel_ = true; }
  const BenchmarkResult& last() const { return last_; }

 signals:
  void started(int total);
  void progress(int done, int total);
  void finished();
  void failed(const QString& message);

 private:
  std::thread thread_;
  std::atomic<bool> cancel_{false};
  bool running_ = false;
  BenchmarkResult last_;
};

}  // namespace gw::app
