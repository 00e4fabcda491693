#pragma once
// Playback of a source through the engine: the kept history of processed frames,
// the frame on screen, and what runs on its own, as a small state machine:
//
//   Paused         nothing runs on its own (stepping, re-runs and jumps still work)
//   Playing        each timer tick shows the next kept frame or asks for one new frame
//   PlayingBehind  a tick came while the frame was in work: the next one is asked for
//                  as soon as it is delivered (never two queued)
//   Running        a jump forward or a batch run: frames in chunks of 10 up to the
//                  target frame (or the end of the source), with progress(); Esc
//                  (cancelWork) or the end of the source go back to Paused
//
// play() / togglePlay(): Paused -> Playing (ignored while Running); pause(): Playing* ->
// Paused; jumpToFrame() / runBatch(): -> Running; the run's last frame -> Paused.
// The end of the source pauses playback (or restarts it with loop on).
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <cstdint>

#include "common/log_level.hpp"
#include "engine_client.hpp"
#include "pipeline/frame_history.hpp"

namespace gw::app {

enum class PlaybackState { Paused, Playing, PlayingBehind, Running };
const char* stateName(PlaybackState s);  ///< "paused", "playing", "playing (behind)", "running"

class PlaybackController : public QObject {
  Q_OBJECT
 public:
  explicit PlaybackController(EngineClient* engine, QObject* parent = nullptr);

  PlaybackState state() const { return state_; }
  bool playing() const { return state_ == PlaybackState::Playing || state_ == PlaybackState::PlayingBehind; }
  bool running() const { return state_ == PlaybackState::Running; }
  bool atSourceEnd() const { return source_ended_; }
  bool loop() const { return loop_; }
  double speed() const { return speed_; }
  double fps() const { return fps_; }
  int timerIntervalMs() const { return timer_.interval(); }

  const FrameHistory& history() const { return history_; }
  int historySize() const { return history_.size(); }
  FramePtr historyAt(int i) const { return history_.at(i); }
  FramePtr currentFrame() const;
  int currentHistoryIndex() const { return current_; }
  /// Counts the frames shown: one more each time frameChanged() is emitted (a step, a jump, a
  /// re-run replacing the shown frame). A view state made on a shown frame records it and is
  /// void once it changed, whatever order the frameChanged() receivers run in.
  std::uint64_t shownFrameSerial() const { return shown_serial_; }
  /// The shown frame was computed before the last inputsChanged() (F5 re-runs it).
  bool currentFrameStale() const;
  /// Bounds of the kept history; the engine keeps as many frames for re-runs.
  void setHistoryBudget(std::size_t bytes, int max_frames);
  /// Latency of the last edit: inputsChanged() -> its re-run delivered (ms), -1 if none yet.
  double lastEditLatencyMs() const { return last_edit_latency_ms_; }

  /// A new source opened (`frame_count` -1 when unknown): empty history, ask for its first frame.
  void sourceOpened(int frame_count);
  /// Parameters, calibration or landmark changed: kept frames become stale, the shown
  /// frame is re-run (and the edit latency clock starts).
  void inputsChanged();

 public slots:
  void play();
  void pause();
  void togglePlay();
  void stepForward();
  void stepBack();
  void jumpToFrame(int frame_index);  ///< the kept frame, else runs the engine forward to it
  void jumpToHistoryIndex(int i);
  void setLoop(bool on) { loop_ = on; }
  void setSpeed(double factor);  ///< clamped to [0.05, 20]
  void setFps(double fps);       ///< clamped to [0.5, 240]
  void cancelWork();             ///< stops a jump or batch run
  /// Processes `frames` new frames as fast as the engine goes (<= 0: to the end of the source).
  void runBatch(int frames);
  void reprocess();  ///< re-runs the shown frame (the first frame when there is none)
  void restart();    ///< rewinds the source and clears the history

 signals:
  void frameChanged(const gw::app::FramePtr& frame);
  void historyChanged();
  void playingChanged(bool playing);
  /// Long runs: frames done of total; total 0 = finished / none, -1 = unknown length.
  void progress(int done, int total);
  void sourceEnded();
  void logMessage(gw::LogLevel level, const QString& message);

 private:
  void setState(PlaybackState s);
  void onFrame(const FramePtr& f);
  void onFramesDone();
  void onSourceFinished();
  void onTick();
  void startRun(int target, int first, bool unbounded);
  void finishRun();
  void setCurrent(int i);
  void clearHistory();
  int lastFrameIndex() const { return history_.empty() ? -1 : history_.back()->frame_index; }

  EngineClient* engine_;
  FrameHistory history_;
  int revision_ = 0;  ///< inputs revision; the history records the one each frame was computed with
  int current_ = -1;
  std::uint64_t shown_serial_ = 0;
  PlaybackState state_ = PlaybackState::Paused;
  struct Run {
    int target = -1, first = 0;
    bool unbounded = false;  ///< to the end of the source, length unknown
  } run_;
  bool source_ended_ = false;
  int source_frames_ = -1;
  bool loop_ = false;
  double speed_ = 1.0, fps_ = 30.0;
  QTimer timer_;
  QElapsedTimer edit_clock_;
  bool edit_timing_ = false;
  double last_edit_latency_ms_ = -1;
};

}  // namespace gw::app
