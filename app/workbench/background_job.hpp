#pragma once
// The skeleton of a long job run off the GUI and engine threads (the grasp benchmark,
// the robustness experiments): one worker thread, a cancel flag the job polls,
// progress(done, total) and the result delivered on the GUI thread by queued calls.
// Signals: started(total) when it starts, progress while it runs, failed(message)
// when it cannot start or its input was bad, finished() once the result is stored
// (after a cancel too: the part done so far). The destructor cancels and joins (stop()).
#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <thread>

namespace gw::app {

class BackgroundJob : public QObject {
  Q_OBJECT
 public:
  /// `what`: the job's name in messages ("a benchmark", "an experiment").
  BackgroundJob(QString what, QObject* parent);
  ~BackgroundJob() override;

  bool running() const { return running_; }
  void cancel() { cancel_ = true; }

 signals:
  void started(int total);
  void progress(int done, int total);
  void finished();
  void failed(const QString& message);

 protected:
  /// False (and failed()) when a job runs or `invalid` (a validation message) is not empty.
  bool begin(const std::string& invalid = {});
  /// After begin(): emits started(total) and runs `work` on the job's thread.
  void launch(int total, std::function<void()> work);
  /// From the job's thread: `store` runs on the GUI thread (it stores the result and
  /// returns its error, empty if none), then failed(error) if any, then finished().
  void deliver(std::function<QString()> store);
  /// A progress callback for the core's loops (thread-safe: queued to the GUI thread).
  std::function<void(int, int)> progressReporter();
  const std::atomic<bool>* cancelFlag() const { return &cancel_; }
  bool cancelRequested() const { return cancel_; }
  /// Cancels and joins: for the destructor of a subclass whose members the job reads.
  void stop();

 private:
  QString what_;
  std::thread thread_;
  std::atomic<bool> cancel_{false};
  bool running_ = false;
};

}  // namespace gw::app
