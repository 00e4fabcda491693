#pragma once
// The workbench state (Tiled/PlotJuggler style): the Engine (in a worker
// thread), the parameters, the source, a bounded history of processed frames,
// the current frame, calibration/landmark, cross-highlighting and the undo
// stack of parameter edits. Docks only listen to its signals and call its
// slots; no dock talks to another.
#include <QElapsedTimer>
#include <QObject>
#include <QThread>
#include <QTimer>
#include <QUndoStack>
#include <deque>
#include <functional>
#include <map>

#include "common/parameters.hpp"
#include "engine_worker.hpp"
#include "widgets/log_view.hpp"

namespace gw::app {

class Session : public QObject {
  Q_OBJECT
 public:
  explicit Session(QObject* parent = nullptr);
  ~Session() override;

  // --- parameters (GUI-side copy, mirrored into the engine) ---
  const ParameterSet& parameters() const { return params_; }
  QUndoStack* undoStack() { return &undo_; }
  /// Pushes an undoable edit; a bad value is logged and refused (returns false).
  bool editParameter(const QString& name, const ParamValue& value);
  bool resetParameter(const QString& name);
  void resetAllParameters();
  /// Loads / saves a parameter set (JSON). Loading is one undoable edit.
  bool loadParameterFile(const QString& path);
  bool saveParameterFile(const QString& path);
  /// Applies values without undo (used by the undo commands and session loading).
  /// All-or-nothing; throws ParameterError.
  void applyParameterValues(const nlohmann::json& values);

  // --- source ---
  void openSource(const SourceSpec& spec);
  const SourceSpec& source() const { return source_; }
  QString sourceDescription() const { return source_description_; }
  int sourceFrameCount() const { return source_frames_; }
  bool sourceStereo() const { return source_stereo_; }
  void loadCalibration(const QString& path);
  void setCalibrationJson(const nlohmann::json& calib);
  const nlohmann::json& calibrationJson() const { return calibration_; }
  /// The calibration the engine uses: the loaded one, else the source's own (simulated
  /// head, rendered sequence); null when neither exists.
  nlohmann::json effectiveCalibrationJson() const;
  /// Sets the landmark segment (JSON of target/landmark.hpp; null = the default
  /// landmark of the "target" parameters) and re-runs the shown frame. No undo
  /// (used by the undo command and session loading); throws InputError on bad content.
  void setLandmarkJson(const nlohmann::json& landmark);
  /// The user's landmark change (wizard, calibration file): one undoable edit.
  /// A bad landmark is logged and refused (returns false).
  bool editLandmark(const nlohmann::json& landmark, const QString& text);
  const nlohmann::json& landmarkJson() const { return landmark_; }

  // --- history and playback ---
  FramePtr currentFrame() const;
  int currentHistoryIndex() const { return current_; }
  int historySize() const { return static_cast<int>(history_.size()); }
  FramePtr historyAt(int i) const { return history_.at(static_cast<std::size_t>(i)); }
  /// True when the shown frame was computed with parameters older than the current
  /// ones (frames after a past frame that was re-run); F5 re-runs it.
  bool currentFrameStale() const;
  const std::deque<FramePtr>& history() const { return history_; }
  std::size_t historyBytes() const { return history_bytes_; }
  void setHistoryBudget(std::size_t bytes, int max_frames);
  bool playing() const { return playing_; }
  bool busy() const { return pending_ > 0; }
  bool loop() const { return loop_; }
  double speed() const { return speed_; }
  double fps() const { return fps_; }

  // --- cross-highlighting ---
  int highlightContour() const { return hl_contour_; }
  int highlightIndex() const { return hl_index_; }
  /// -1 = the search's own selection.
  int selectedGraspIndex() const { return selected_grasp_; }

  // --- per-panel state saved in session files ---
  using StateSave = std::function<nlohmann::json()>;
  using StateRestore = std::function<void(const nlohmann::json&)>;
  void registerPanelState(const QString& key, StateSave save, StateRestore restore);
  nlohmann::json savePanelStates() const;
  void restorePanelStates(const nlohmann::json& j);

  /// Waits (processing events) until the worker is idle or timeout; for tests and batch.
  bool waitIdle(int timeout_ms = 10000);
  /// Latency of the last parameter edit: edit -> all viewers updated (ms), -1 if none yet.
  double lastEditLatencyMs() const { return last_edit_latency_ms_; }

 public slots:
  void play();
  void pause();
  void togglePlay();
  void stepForward();
  void stepBack();
  void jumpToFrame(int frame_index);  ///< history if kept, else runs the engine forward to it
  void jumpToHistoryIndex(int i);
  void setLoop(bool on) { loop_ = on; }
  void setSpeed(double factor);
  void setFps(double fps);
  void cancelWork();  ///< stops a long run (jump, batch)
  /// Batch run: processes `frames` new frames as fast as the engine goes (<= 0: to
  /// the end of the source or until the loop stops), with progress(); cancelWork() stops it.
  void runBatch(int frames);
  void reprocess();
  void restart();  ///< rewinds the source and clears the history
  void setHighlightedPoint(int contour, int index);
  void setSelectedGraspIndex(int index);
  void log(gw::widgets::LogLevel level, const QString& message);

 signals:
  void frameChanged(const gw::app::FramePtr& frame);
  void historyChanged();
  void parametersChanged();
  void sourceChanged();
  void playingChanged(bool playing);
  void busyChanged(bool busy);
  void highlightChanged(int contour, int index);
  void selectedGraspChanged(int index);
  void logMessage(gw::widgets::LogLevel level, const QString& message);
  /// Long runs (jump forward, batch): frames done of total; total 0 = finished / none,
  /// total -1 = unknown length (runs to the end of the source).
  void progress(int done, int total);
  void sourceEnded();
  void landmarkChanged();

 private:
  quint64 post(std::function<void(EngineWorker*, quint64)> call);
  void onFrame(const FramePtr& f, quint64 request);
  void onIdle(quint64 request);
  void onTick();
  void requestFrames(int n);
  void setCurrent(int i);
  void clearHistory();
  static std::size_t estimateBytes(const FrameResult& f);

  QThread thread_;
  EngineWorker* worker_ = nullptr;
  ParameterSet params_;
  QUndoStack undo_;
  SourceSpec source_;
  QString source_description_;
  int source_frames_ = -1;
  bool source_stereo_ = false;
  nlohmann::json calibration_;
  nlohmann::json source_calibration_;
  nlohmann::json landmark_;

  std::deque<FramePtr> history_;
  std::deque<int> history_revision_;  ///< params_revision_ each history entry was computed with
  int params_revision_ = 0;
  std::size_t history_bytes_ = 0;
  std::size_t budget_bytes_ = 512u << 20;
  int max_frames_ = 500;
  int current_ = -1;

  quint64 next_request_ = 1;
  int pending_ = 0;
  bool reprocess_pending_ = false, reprocess_dirty_ = false;
  quint64 reprocess_request_ = 0;
  bool frames_pending_ = false;
  bool tick_waiting_ = false;  ///< a playback tick came while a frame was in work
  quint64 frames_request_ = 0;
  bool source_ended_ = false;
  int jump_target_ = -1;
  int jump_first_ = 0;           ///< frame index the long run started from (progress)
  bool jump_unbounded_ = false;  ///< batch to the end of the source
  bool playing_ = false, loop_ = false;
  double speed_ = 1.0, fps_ = 30.0;
  QTimer timer_;

  int hl_contour_ = -1, hl_index_ = -1;
  int selected_grasp_ = -1;
  std::map<QString, std::pair<StateSave, StateRestore>> panel_states_;

  QElapsedTimer edit_clock_;
  bool edit_timing_ = false;
  double last_edit_latency_ms_ = -1;
};

}  // namespace gw::app
