#include "playback_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gw::app {

namespace {
constexpr int kChunk = 10;  ///< frames asked for at once during a long run
}

const char* stateName(PlaybackState s) {
  switch (s) {
    case PlaybackState::Paused:
      return "paused";
    case PlaybackState::Playing:
      return "playing";
    case PlaybackState::PlayingBehind:
      return "playing (behind)";
    case PlaybackState::Running:
      return "running";
  }
  return "?";
}

PlaybackController::PlaybackController(EngineClient* engine, QObject* parent)
    : QObject(parent), engine_(engine) {
  connect(engine_, &EngineClient::frameReady, this, &PlaybackController::onFrame);
  connect(engine_, &EngineClient::framesDone, this, &PlaybackController::onFramesDone);
  connect(engine_, &EngineClient::reprocessWanted, this, &PlaybackController::reprocess);
  connect(engine_, &EngineClient::sourceFinished, this, &PlaybackController::onSourceFinished);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &PlaybackController::onTick);
  setFps(fps_);
  engine_->setKeptFrames(history_.maxFrames());
}

void PlaybackController::setState(PlaybackState s) {
  if (s == state_) return;
  const bool was_playing = playing();
  state_ = s;
  if (playing() == was_playing) return;
  if (playing())
    timer_.start();
  else
    timer_.stop();
  emit playingChanged(playing());
}

FramePtr PlaybackController::currentFrame() const {
  return current_ >= 0 && current_ < historySize() ? history_.at(current_) : nullptr;
}

bool PlaybackController::currentFrameStale() const {
  return current_ >= 0 && current_ < historySize() && history_.revisionAt(current_) != revision_;
}

void PlaybackController::setHistoryBudget(std::size_t bytes, int max_frames) {
  history_.setBudget(bytes, max_frames);
  engine_->setKeptFrames(history_.maxFrames());
}

void PlaybackController::setCurrent(int i) {
  current_ = i;
  ++shown_serial_;
  emit frameChanged(currentFrame());
}

void PlaybackController::clearHistory() {
  history_.clear();
  current_ = -1;
  emit historyChanged();
}

void PlaybackController::sourceOpened(int frame_count) {
  source_frames_ = frame_count;
  source_ended_ = false;
  clearHistory();
  engine_->requestFrames(1);
}

void PlaybackController::inputsChanged() {
  ++revision_;
  edit_clock_.start();
  edit_timing_ = true;
  reprocess();
}

void PlaybackController::onFrame(const FramePtr& f) {
  const int shown = history_.add(f, revision_);
  for (const std::string& m : f->messages)
    emit logMessage(LogLevel::Warning, tr("frame %1: %2").arg(f->frame_index).arg(QString::fromStdString(m)));
  emit historyChanged();
  setCurrent(shown);
  if (f->reprocessed && edit_timing_ && !engine_->reprocessQueued()) {
    last_edit_latency_ms_ = static_cast<double>(edit_clock_.nsecsElapsed()) / 1e6;
    edit_timing_ = false;
  }
  if (running() && !f->reprocessed) {
    emit progress(f->frame_index - run_.first, run_.unbounded ? -1 : run_.target - run_.first);
    if (f->frame_index >= run_.target) finishRun();
  }
}

void PlaybackController::onFramesDone() {
  if (state_ == PlaybackState::PlayingBehind) {
    setState(PlaybackState::Playing);
    if (!source_ended_) engine_->requestFrames(1);
  } else if (running()) {
    if (!source_ended_ && !history_.empty())
      engine_->requestFrames(std::min(kChunk, run_.target - lastFrameIndex()));
    else
      finishRun();
  }
}

void PlaybackController::onSourceFinished() {
  source_ended_ = true;
  if (running()) finishRun();
  emit sourceEnded();
  if (!playing()) return;
  if (loop_) {
    restart();
  } else {
    pause();
    emit logMessage(LogLevel::Info, tr("end of the source"));
  }
}

void PlaybackController::onTick() {
  if (current_ < historySize() - 1) {
    setCurrent(current_ + 1);  // replaying kept frames
  } else if (!engine_->framesPending() && !source_ended_) {
    engine_->requestFrames(1);
  } else if (engine_->framesPending()) {
    setState(PlaybackState::PlayingBehind);
  }
}

void PlaybackController::reprocess() {
  if (history_.empty()) {
    if (!engine_->framesPending()) engine_->requestFrames(1);
    return;
  }
  const FramePtr shown = currentFrame();
  // Stepping back: re-run the frame on screen from the state it had then; the live loop is untouched.
  engine_->reprocess(shown && current_ != historySize() - 1 ? shown->frame_index : -1);
}

void PlaybackController::play() {
  if (playing()) return;
  if (running()) {
    emit logMessage(LogLevel::Info, tr("a run to frame %1 is in progress (Esc cancels)").arg(run_.target));
    return;
  }
  if (source_ended_ && current_ >= historySize() - 1) {
    if (!loop_) {
      emit logMessage(LogLevel::Info, tr("end of the source: restart (Home) or enable loop"));
      return;
    }
    restart();
  }
  setState(PlaybackState::Playing);
}

void PlaybackController::pause() {
  if (playing()) setState(PlaybackState::Paused);
}

void PlaybackController::togglePlay() { playing() ? pause() : play(); }

void PlaybackController::stepForward() {
  pause();
  if (current_ < historySize() - 1)
    setCurrent(current_ + 1);
  else if (source_ended_)
    emit logMessage(LogLevel::Info, tr("end of the source"));
  else if (!engine_->framesPending())
    engine_->requestFrames(1);
}

void PlaybackController::stepBack() {
  pause();
  if (current_ > 0)
    setCurrent(current_ - 1);
  else
    emit logMessage(LogLevel::Info, tr("this is the oldest frame kept in the history"));
}

void PlaybackController::jumpToHistoryIndex(int i) {
  if (i >= 0 && i < historySize() && i != current_) setCurrent(i);
}

void PlaybackController::jumpToFrame(int frame_index) {
  pause();
  if (const int kept = history_.find(frame_index); kept >= 0) return setCurrent(kept);
  if (frame_index < 0) return;
  if (history_.empty() || frame_index < history_.front()->frame_index) {
    restart();
  } else if (source_ended_) {
    emit logMessage(LogLevel::Warning, tr("frame %1 is past the end of the source").arg(frame_index));
    return;
  }
  startRun(frame_index, history_.empty() ? 0 : lastFrameIndex(), false);
}

void PlaybackController::runBatch(int frames) {
  pause();
  if (source_ended_) {
    emit logMessage(LogLevel::Info, tr("end of the source: restart (Home) before a batch run"));
    return;
  }
  const int last = lastFrameIndex();
  const int source_frames = source_frames_;
  const bool unbounded = frames <= 0 && source_frames <= 0;
  const int target =
      frames > 0 ? last + frames : (source_frames > 0 ? source_frames - 1 : std::numeric_limits<int>::max());
  if (target <= last) return;
  emit logMessage(LogLevel::Info, unbounded ? tr("batch run to the end of the source (Esc cancels)")
                                            : tr("batch run of %1 frames (Esc cancels)").arg(target - last));
  startRun(target, std::max(0, last), unbounded);
}

void PlaybackController::startRun(int target, int first, bool unbounded) {
  run_ = Run{target, first, unbounded};
  setState(PlaybackState::Running);
  emit progress(0, unbounded ? -1 : target - first);
  if (!engine_->framesPending()) engine_->requestFrames(std::min(kChunk, target - lastFrameIndex()));
}

void PlaybackController::finishRun() {
  run_ = Run{};
  setState(PlaybackState::Paused);
  emit progress(0, 0);
}

void PlaybackController::cancelWork() {
  if (running()) {
    emit logMessage(LogLevel::Info, tr("cancelled"));
    run_ = Run{};
    setState(PlaybackState::Paused);
  }
  engine_->cancel();
  emit progress(0, 0);
}

void PlaybackController::restart() {
  clearHistory();
  source_ended_ = false;
  engine_->reset();
  engine_->requestFrames(1);
}

void PlaybackController::setSpeed(double factor) {
  speed_ = std::clamp(factor, 0.05, 20.0);
  setFps(fps_);
}

void PlaybackController::setFps(double fps) {
  fps_ = std::clamp(fps, 0.5, 240.0);
  timer_.setInterval(static_cast<int>(std::lround(1000.0 / (fps_ * speed_))));
}

}  // namespace gw::app
