#pragma once
// The GUI side of the engine's worker thread: owns the thread and the EngineWorker,
// posts requests to it (queued calls, each answered by exactly one idle()) and keeps
// their bookkeeping: how many are in work (busy), whether a frames request is in work,
// and re-runs of the shown frame coalesced to at most one in work plus one waiting.
// No other object talks to the worker.
#include <QObject>
#include <QThread>
#include <functional>
#include <memory>

#include "common/parameters.hpp"
#include "engine_worker.hpp"

namespace gw::app {

class EngineClient : public QObject {
  Q_OBJECT
 public:
  explicit EngineClient(QObject* parent = nullptr);
  ~EngineClient() override;  ///< cancels the work and joins the thread

  /// The engine's parameters as they were created (every stage's specs, defaults).
  const ParameterSet& defaultParameters() const { return defaults_; }

  bool busy() const { return pending_ > 0; }
  bool framesPending() const { return frames_pending_; }
  /// A re-run is waiting behind the one in work (its result is not the last word).
  bool reprocessQueued() const { return reprocess_dirty_; }

  void open(const SourceSpec& spec);
  void setParameters(const ParamValues& values);
  void setCalibration(const StereoCalibration& calibration);
  void setLandmark(const std::optional<LandmarkSegment>& landmark);  ///< nullopt: the default one
  void setKeptFrames(int frames);
  void reset();
  /// The robot for the next scene opened (in-process or DDS, robot_choice.hpp).
  void setRobot(const RobotChoice& choice);
  /// Asks for `n` (> 0) new frames; framesDone() when they are all delivered.
  void requestFrames(int n);
  /// Re-runs kept frame `frame_index` (-1: the live frame). While a re-run is in work the
  /// request waits; when that one ends, reprocessWanted() asks the caller for the re-run
  /// it wants now (so a burst of edits costs at most two re-runs).
  void reprocess(int frame_index);
  /// Stops a long runFrames() between two frames (from any thread).
  void cancel();
  /// Processes events until no request is in work or `timeout_ms` passed; true when idle.
  bool waitIdle(int timeout_ms = 10000);

 signals:
  void frameReady(const gw::app::FramePtr& frame);
  /// The running GA's fitness per generation (EngineWorker::contourProgress).
  void contourProgress(int contour, const QVector<double>& best, const QVector<double>& mean);
  void framesDone();
  void reprocessWanted();
  void sourceOpened(const gw::app::SourceSpec& spec, const QString& description, int frame_count, bool stereo,
                    const std::optional<gw::StereoCalibration>& calibration);
  void sourceFinished();
  void failed(const QString& message);
  void busyChanged(bool busy);
  void robotStatus(const gw::app::RobotLinkInfo& info);
  void robotStopped(const QString& reason);

 private:
  quint64 post(std::function<void(EngineWorker*, quint64)> call);
  void onIdle(quint64 request);

  QThread thread_;
  EngineWorker* worker_ = nullptr;
  ParameterSet defaults_;
  quint64 next_request_ = 1;
  int pending_ = 0;
  bool frames_pending_ = false;
  quint64 frames_request_ = 0;
  bool reprocess_pending_ = false, reprocess_dirty_ = false;
  quint64 reprocess_request_ = 0;
};

}  // namespace gw::app
