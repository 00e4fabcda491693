#include "session.hpp"

#include <QCoreApplication>
#include <QFileInfo>
#include <limits>
#include <nlohmann/json.hpp>
#include <utility>
#include <variant>

#include "camera/calibration_io.hpp"
#include "common/error.hpp"
#include "parameter_command.hpp"
#include "target/landmark.hpp"

namespace gw::app {

using widgets::LogLevel;

namespace {
nlohmann::json toJsonValue(const ParamValue& v) {
  return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}
std::size_t matBytes(const cv::Mat& m) { return m.empty() ? 0 : m.total() * m.elemSize(); }
std::size_t perceptionBytes(const PerceptionResult& p) {
  std::size_t n = matBytes(p.binarization.mask) + p.binarization.histogram.size() * 12;
  for (const auto& o : p.objects)
    for (const auto& c : o.contours)
      n += c.points.size() * sizeof(cv::Point2d) + c.reference.size() * sizeof(int);
  return n;
}
}  // namespace

Session::Session(QObject* parent) : QObject(parent) {
  qRegisterMetaType<FramePtr>("gw::app::FramePtr");
  qRegisterMetaType<SourceSpec>("gw::app::SourceSpec");
  qRegisterMetaType<nlohmann::json>("nlohmann::json");
  qRegisterMetaType<gw::widgets::LogLevel>("gw::widgets::LogLevel");
  auto engine = std::make_unique<Engine>();
  params_ = engine->parameters();
  worker_ = new EngineWorker(std::move(engine));
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(worker_, &EngineWorker::frameReady, this, &Session::onFrame);
  connect(worker_, &EngineWorker::idle, this, &Session::onIdle);
  connect(worker_, &EngineWorker::failed, this,
          [this](const QString& msg, quint64) { log(LogLevel::Error, msg); });
  connect(worker_, &EngineWorker::sourceFinished, this, [this](quint64) {
    source_ended_ = true;
    if (jump_target_ >= 0) {
      jump_target_ = -1;
      emit progress(0, 0);
    }
    emit sourceEnded();
    if (playing_) {
      if (loop_) {
        restart();
      } else {
        pause();
        log(LogLevel::Info, tr("end of the source"));
      }
    }
  });
  connect(worker_, &EngineWorker::sourceOpened, this,
          [this](const SourceSpec& spec, const QString& description, int frames, bool stereo,
                 const nlohmann::json& calibration, quint64) {
            source_ = spec;
            source_calibration_ = calibration;
            source_description_ = description;
            source_frames_ = frames;
            source_stereo_ = stereo;
            source_ended_ = false;
            clearHistory();
            emit sourceChanged();
            log(LogLevel::Info, tr("opened %1").arg(description));
            requestFrames(1);
          });
  thread_.setObjectName("engine");
  thread_.start();
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &Session::onTick);
  setFps(fps_);
  post([n = max_frames_](EngineWorker* w, quint64 id) { w->setKeptFrames(n, id); });
}

Session::~Session() {
  worker_->cancel();
  thread_.quit();
  thread_.wait();
}

quint64 Session::post(std::function<void(EngineWorker*, quint64)> call) {
  const quint64 id = next_request_++;
  if (pending_++ == 0) emit busyChanged(true);
  QMetaObject::invokeMethod(
      worker_, [w = worker_, call = std::move(call), id]() { call(w, id); }, Qt::QueuedConnection);
  return id;
}

void Session::log(LogLevel level, const QString& message) { emit logMessage(level, message); }

// ---------------------------------------------------------------- parameters

void Session::applyParameterValues(const nlohmann::json& values) {
  ParameterSet copy = params_;
  copy.fromJson(values);  // throws ParameterError, nothing changed
  params_ = std::move(copy);
  ++params_revision_;
  post([values](EngineWorker* w, quint64 id) { w->setParameters(values, id); });
  emit parametersChanged();
  edit_clock_.start();
  edit_timing_ = true;
  reprocess();
}

bool Session::editParameter(const QString& name, const ParamValue& value) {
  const std::string key = name.toStdString();
  ParamValue coerced;
  try {
    const ParamSpec& spec = params_.spec(key);
    spec.validate(value);
    coerced = spec.coerce(value);
  } catch (const std::exception& e) {
    log(LogLevel::Error, QString::fromStdString(e.what()));
    emit parametersChanged();  // the panel shows the kept value again
    return false;
  }
  if (coerced == params_.value(key)) return true;
  nlohmann::json before = {{key, toJsonValue(params_.value(key))}};
  nlohmann::json after = {{key, toJsonValue(coerced)}};
  undo_.push(new ParameterEditCommand(
      this, before, after, tr("Set %1 = %2").arg(name, QString::fromStdString(toString(coerced))), true));
  return true;
}

bool Session::resetParameter(const QString& name) {
  const std::string key = name.toStdString();
  if (!params_.has(key)) return false;
  return editParameter(name, params_.spec(key).default_value);
}

void Session::resetAllParameters() {
  ParameterSet copy = params_;
  copy.resetAll();
  const nlohmann::json before = params_.toJson(), after = copy.toJson();
  if (before == after) return;
  undo_.push(new ParameterEditCommand(this, before, after, tr("Reset all parameters"), false));
}

bool Session::loadParameterFile(const QString& path) {
  ParameterSet copy = params_;
  try {
    copy.loadFile(path.toStdString());
  } catch (const std::exception& e) {
    log(LogLevel::Error, QString::fromStdString(e.what()));
    return false;
  }
  undo_.push(new ParameterEditCommand(this, params_.toJson(), copy.toJson(),
                                      tr("Load parameters %1").arg(QFileInfo(path).fileName()), false));
  log(LogLevel::Info, tr("parameters loaded from %1").arg(path));
  return true;
}

bool Session::saveParameterFile(const QString& path) {
  try {
    params_.saveFile(path.toStdString());
  } catch (const std::exception& e) {
    log(LogLevel::Error, QString::fromStdString(e.what()));
    return false;
  }
  log(LogLevel::Info, tr("parameters saved to %1").arg(path));
  return true;
}

// ---------------------------------------------------------------- source

void Session::openSource(const SourceSpec& spec) {
  pause();
  jump_target_ = -1;
  post([spec](EngineWorker* w, quint64 id) { w->open(spec, id); });
  // The first frame is requested when the source opened; on failure the old source goes on.
}

void Session::loadCalibration(const QString& path) {
  try {
    const StereoCalibration calib = gw::loadCalibration(path.toStdString());
    const std::optional<LandmarkSegment> lm =
        loadLandmark(path.toStdString());  // validated before anything changes
    setCalibrationJson(calibrationToJson(calib));
    log(LogLevel::Info, tr("calibration loaded from %1").arg(path));
    if (lm) {
      editLandmark(landmarkToJson(*lm), tr("Landmark from %1").arg(QFileInfo(path).fileName()));
      log(LogLevel::Info, tr("landmark segment loaded from %1").arg(path));
    }
  } catch (const std::exception& e) {
    log(LogLevel::Error, QString::fromStdString(e.what()));
  }
}

void Session::setLandmarkJson(const nlohmann::json& landmark) {
  if (!landmark.is_null()) landmarkFromJson(landmark, "landmark");  // throws InputError, nothing changed
  landmark_ = landmark;
  ++params_revision_;
  post([landmark](EngineWorker* w, quint64 id) { w->setLandmark(landmark, id); });
  emit landmarkChanged();
  reprocess();
}

bool Session::editLandmark(const nlohmann::json& landmark, const QString& text) {
  try {
    if (!landmark.is_null()) landmarkFromJson(landmark, "landmark");
  } catch (const std::exception& e) {
    log(LogLevel::Error, QString::fromStdString(e.what()));
    return false;
  }
  if (landmark == landmark_) return true;
  undo_.push(new LandmarkEditCommand(this, landmark_, landmark, text));
  return true;
}

void Session::setCalibrationJson(const nlohmann::json& calib) {
  calibration_ = calib;
  if (calib.is_null()) return;
  ++params_revision_;
  post([calib](EngineWorker* w, quint64 id) { w->setCalibration(calib, id); });
  reprocess();
}

// ---------------------------------------------------------------- history / playback

FramePtr Session::currentFrame() const {
  return current_ >= 0 && current_ < historySize() ? history_[static_cast<std::size_t>(current_)] : nullptr;
}

std::size_t Session::estimateBytes(const FrameResult& f) {
  std::size_t n = sizeof(FrameResult) + matBytes(f.left_gray) + matBytes(f.right_gray);
  n += perceptionBytes(f.left_perception) + perceptionBytes(f.right_perception);
  for (const auto& c : f.left_search.curvature_deg) n += c.size() * sizeof(double);
  n += f.left_search.grasps.size() * sizeof(Grasp);
  return n;
}

void Session::setHistoryBudget(std::size_t bytes, int max_frames) {
  budget_bytes_ = bytes;
  max_frames_ = std::max(1, max_frames);
  post([n = max_frames_](EngineWorker* w, quint64 id) { w->setKeptFrames(n, id); });
}

void Session::clearHistory() {
  history_.clear();
  history_revision_.clear();
  history_bytes_ = 0;
  current_ = -1;
  emit historyChanged();
}

nlohmann::json Session::effectiveCalibrationJson() const {
  return calibration_.is_null() ? source_calibration_ : calibration_;
}

bool Session::currentFrameStale() const {
  return current_ >= 0 && current_ < static_cast<int>(history_revision_.size()) &&
         history_revision_[static_cast<std::size_t>(current_)] != params_revision_;
}

void Session::setCurrent(int i) {
  current_ = i;
  selected_grasp_ = -1;
  emit frameChanged(currentFrame());
}

void Session::onFrame(const FramePtr& f, quint64) {
  if (!f) return;
  const std::size_t bytes = estimateBytes(*f);
  // A re-run replaces the kept result of its frame (the latest or, after stepping back, an earlier one).
  int shown = -1;
  if (f->reprocessed)
    for (int i = historySize() - 1; i >= 0; --i)
      if (history_[static_cast<std::size_t>(i)]->frame_index == f->frame_index) {
        shown = i;
        break;
      }
  if (shown >= 0) {
    history_bytes_ -= estimateBytes(*history_[static_cast<std::size_t>(shown)]);
    history_[static_cast<std::size_t>(shown)] = f;
    history_revision_[static_cast<std::size_t>(shown)] = params_revision_;
  } else {
    history_.push_back(f);
    history_revision_.push_back(params_revision_);
    shown = historySize() - 1;
  }
  history_bytes_ += bytes;
  while (history_.size() > 1 &&
         (static_cast<int>(history_.size()) > max_frames_ || history_bytes_ > budget_bytes_)) {
    history_bytes_ -= estimateBytes(*history_.front());
    history_.pop_front();
    history_revision_.pop_front();
    --shown;
  }
  shown = std::max(shown, 0);
  for (const std::string& m : f->messages)
    log(LogLevel::Warning, tr("frame %1: %2").arg(f->frame_index).arg(QString::fromStdString(m)));
  emit historyChanged();
  setCurrent(shown);
  if (f->reprocessed && edit_timing_ && !reprocess_dirty_) {
    last_edit_latency_ms_ = static_cast<double>(edit_clock_.nsecsElapsed()) / 1e6;
    edit_timing_ = false;
  }
  if (jump_target_ >= 0 && !f->reprocessed) {
    emit progress(f->frame_index - jump_first_, jump_unbounded_ ? -1 : jump_target_ - jump_first_);
    if (f->frame_index >= jump_target_) {
      jump_target_ = -1;
      emit progress(0, 0);
    }
  }
}

void Session::onIdle(quint64 request) {
  if (request == reprocess_request_) {
    reprocess_pending_ = false;
    if (reprocess_dirty_) {
      reprocess_dirty_ = false;
      reprocess();
    }
  }
  if (request == frames_request_) {
    frames_pending_ = false;
    const bool tick_waiting = std::exchange(tick_waiting_, false);
    if (tick_waiting && playing_ && jump_target_ < 0 && !source_ended_)
      requestFrames(1);
    else if (jump_target_ >= 0 && !source_ended_ && !history_.empty())
      requestFrames(std::min(10, jump_target_ - history_.back()->frame_index));
    else if (jump_target_ >= 0) {
      jump_target_ = -1;
      emit progress(0, 0);
    }
  }
  if (--pending_ == 0) emit busyChanged(false);
}

void Session::requestFrames(int n) {
  if (n <= 0) return;
  frames_pending_ = true;
  frames_request_ = post([n](EngineWorker* w, quint64 id) { w->runFrames(n, id); });
}

void Session::reprocess() {
  if (history_.empty()) {
    if (!frames_pending_) requestFrames(1);
    return;
  }
  if (reprocess_pending_) {
    reprocess_dirty_ = true;
    return;
  }
  reprocess_pending_ = true;
  const FramePtr shown = currentFrame();
  if (shown && current_ != historySize() - 1) {
    // Stepping back: re-run the frame on screen from the state it had then; the live loop is untouched.
    const int index = shown->frame_index;
    reprocess_request_ = post([index](EngineWorker* w, quint64 id) { w->reprocessFrame(index, id); });
  } else {
    reprocess_request_ = post([](EngineWorker* w, quint64 id) { w->reprocess(id); });
  }
}

void Session::play() {
  if (playing_) return;
  if (source_ended_ && current_ >= historySize() - 1) {
    if (!loop_) {
      log(LogLevel::Info, tr("end of the source: restart (Home) or enable loop"));
      return;
    }
    restart();
  }
  playing_ = true;
  timer_.start();
  emit playingChanged(true);
}

void Session::pause() {
  if (!playing_) return;
  playing_ = false;
  timer_.stop();
  emit playingChanged(false);
}

void Session::togglePlay() { playing_ ? pause() : play(); }

void Session::onTick() {
  if (current_ < historySize() - 1) {
    setCurrent(current_ + 1);  // replaying kept frames
  } else if (!frames_pending_ && !source_ended_) {
    requestFrames(1);
  } else if (frames_pending_) {
    tick_waiting_ = true;  // never queued twice: the next frame is asked for as soon as this one is done
  }
}

void Session::stepForward() {
  pause();
  if (current_ < historySize() - 1)
    setCurrent(current_ + 1);
  else if (source_ended_)
    log(LogLevel::Info, tr("end of the source"));
  else if (!frames_pending_)
    requestFrames(1);
}

void Session::stepBack() {
  pause();
  if (current_ > 0)
    setCurrent(current_ - 1);
  else
    log(LogLevel::Info, tr("this is the oldest frame kept in the history"));
}

void Session::jumpToHistoryIndex(int i) {
  if (i >= 0 && i < historySize() && i != current_) setCurrent(i);
}

void Session::jumpToFrame(int frame_index) {
  pause();
  for (int i = 0; i < historySize(); ++i)
    if (history_[static_cast<std::size_t>(i)]->frame_index == frame_index) return setCurrent(i);
  if (frame_index < 0) return;
  if (history_.empty() || frame_index < history_.front()->frame_index) {
    restart();
  } else if (source_ended_) {
    log(LogLevel::Warning, tr("frame %1 is past the end of the source").arg(frame_index));
    return;
  }
  jump_target_ = frame_index;
  jump_unbounded_ = false;
  jump_first_ = history_.empty() ? 0 : history_.back()->frame_index;
  emit progress(0, frame_index - jump_first_);
  if (!frames_pending_)
    requestFrames(std::min(10, frame_index - (history_.empty() ? -1 : history_.back()->frame_index)));
}

void Session::cancelWork() {
  if (jump_target_ >= 0) log(LogLevel::Info, tr("cancelled"));
  jump_target_ = -1;
  worker_->cancel();
  emit progress(0, 0);
}

void Session::runBatch(int frames) {
  pause();
  if (source_ended_) {
    log(LogLevel::Info, tr("end of the source: restart (Home) before a batch run"));
    return;
  }
  const int last = history_.empty() ? -1 : history_.back()->frame_index;
  jump_unbounded_ = frames <= 0 && source_frames_ <= 0;
  jump_target_ = frames > 0 ? last + frames
                            : (source_frames_ > 0 ? source_frames_ - 1 : std::numeric_limits<int>::max());
  jump_first_ = std::max(0, last);
  if (jump_target_ <= last) {
    jump_target_ = -1;
    return;
  }
  log(LogLevel::Info, jump_unbounded_ ? tr("batch run to the end of the source (Esc cancels)")
                                      : tr("batch run of %1 frames (Esc cancels)").arg(jump_target_ - last));
  emit progress(0, jump_unbounded_ ? -1 : jump_target_ - jump_first_);
  if (!frames_pending_) requestFrames(std::min(10, jump_target_ - last));
}

void Session::restart() {
  clearHistory();
  source_ended_ = false;
  post([](EngineWorker* w, quint64 id) { w->reset(id); });
  requestFrames(1);
}

void Session::setSpeed(double factor) {
  speed_ = std::clamp(factor, 0.05, 20.0);
  setFps(fps_);
}

void Session::setFps(double fps) {
  fps_ = std::clamp(fps, 0.5, 240.0);
  timer_.setInterval(static_cast<int>(std::lround(1000.0 / (fps_ * speed_))));
}

bool Session::waitIdle(int timeout_ms) {
  QElapsedTimer t;
  t.start();
  while (busy() && t.elapsed() < timeout_ms)
    QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 20);
  QCoreApplication::processEvents();
  return !busy();
}

// ---------------------------------------------------------------- highlight / panels

void Session::setHighlightedPoint(int contour, int index) {
  if (contour == hl_contour_ && index == hl_index_) return;
  hl_contour_ = contour;
  hl_index_ = index;
  emit highlightChanged(contour, index);
}

void Session::setSelectedGraspIndex(int index) {
  if (index == selected_grasp_) return;
  selected_grasp_ = index;
  emit selectedGraspChanged(index);
}

void Session::registerPanelState(const QString& key, StateSave save, StateRestore restore) {
  panel_states_[key] = {std::move(save), std::move(restore)};
}

nlohmann::json Session::savePanelStates() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [key, fns] : panel_states_) j[key.toStdString()] = fns.first();
  return j;
}

void Session::restorePanelStates(const nlohmann::json& j) {
  if (!j.is_object()) return;
  for (const auto& [key, fns] : panel_states_) {
    auto it = j.find(key.toStdString());
    if (it != j.end()) fns.second(*it);
  }
}

}  // namespace gw::app
