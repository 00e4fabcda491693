#pragma once
// Runs the gw::Engine in a worker thread: the Session posts requests (queued
// slot calls) and receives results as signals, so processing never blocks
// the GUI thread. Only this object (in its thread) touches the Engine.
#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <QVector>
#include <atomic>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "param_values.hpp"
#include "pipeline/engine.hpp"
#include "robot_host.hpp"
#include "source_spec.hpp"

namespace gw::app {

using FramePtr = std::shared_ptr<const FrameResult>;

class EngineWorker : public QObject {
  Q_OBJECT
 public:
  explicit EngineWorker(std::unique_ptr<Engine> engine);
  ~EngineWorker() override;
  /// Set from any thread; checked between frames of runFrames().
  void cancel() { cancel_ = true; }

 public slots:
  /// Opens a source (resets the behavior); answers sourceOpened or failed.
  void open(const gw::app::SourceSpec& spec, quint64 request);
  /// Applies parameter values, all-or-nothing; answers failed on a bad value.
  void setParameters(const gw::app::ParamValues& values, quint64 request);
  void setCalibration(const gw::StereoCalibration& calibration, quint64 request);
  /// Processes up to `count` new frames, emitting each (cancellable); then idle().
  void runFrames(int count, quint64 request);
  /// Re-runs the current frame with the current parameters.
  void reprocess(quint64 request);
  /// Re-runs an earlier kept frame (Engine::reprocessFrame); failed when it is no longer kept.
  void reprocessFrame(int frame_index, quint64 request);
  /// How many past frames the engine keeps for reprocessFrame().
  void setKeptFrames(int frames, quint64 request);
  /// Sets the landmark segment; nullopt = the default one.
  void setLandmark(const std::optional<gw::LandmarkSegment>& landmark, quint64 request);
  /// Rewinds the source and clears the behavior state.
  void reset(quint64 request);
  /// The robot for the next open() of a scene (in-process or DDS); polls a remote
  /// robot's state every 200 ms while idle (robotStatus).
  void setRobot(const gw::app::RobotChoice& choice, quint64 request);

 signals:
  /// `calibration`: the source's own calibration (simulated head, rendered sequence), if any.
  void sourceOpened(const gw::app::SourceSpec& spec, const QString& description, int frame_count, bool stereo,
                    const std::optional<gw::StereoCalibration>& calibration, quint64 request);
  void frameReady(const gw::app::FramePtr& frame, quint64 request);
  /// The GA polygon's fitness so far (best and mean evaluation per generation) of
  /// contour `contour`, while the GA runs in this thread (about every 50 ms and at its end).
  void contourProgress(int contour, const QVector<double>& best, const QVector<double>& mean);
  void sourceFinished(quint64 request);
  void failed(const QString& message, quint64 request);
  /// The remote robot's state: after each frame and every 200 ms while idle.
  void robotStatus(const gw::app::RobotLinkInfo& info);
  /// The remote robot went stale (or never answered): zero velocity was sent, the run
  /// stopped, and the controller sends nothing else until the scene is opened again.
  void robotStopped(const QString& reason);
  /// Every request ends with exactly one idle() (after its results).
  void idle(quint64 request);

 private:
  /// Polls the remote robot; true when the controller had to stop now.
  bool pollRobot();

  std::unique_ptr<Engine> engine_;
  std::atomic<bool> cancel_{false};
  QElapsedTimer progress_clock_;
  RobotHost robot_;
  QTimer* robot_timer_ = nullptr;  // created in the worker's thread (setRobot)
};

}  // namespace gw::app

Q_DECLARE_METATYPE(gw::app::FramePtr)
Q_DECLARE_METATYPE(gw::app::SourceSpec)
Q_DECLARE_METATYPE(nlohmann::json)
Q_DECLARE_METATYPE(std::optional<gw::StereoCalibration>)
