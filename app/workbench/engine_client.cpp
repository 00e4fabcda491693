#include "engine_client.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>

namespace gw::app {

EngineClient::EngineClient(QObject* parent) : QObject(parent) {
  qRegisterMetaType<FramePtr>("gw::app::FramePtr");
  qRegisterMetaType<SourceSpec>("gw::app::SourceSpec");
  qRegisterMetaType<nlohmann::json>("nlohmann::json");
  qRegisterMetaType<std::optional<StereoCalibration>>("std::optional<gw::StereoCalibration>");
  qRegisterMetaType<RobotChoice>("gw::app::RobotChoice");
  qRegisterMetaType<RobotLinkInfo>("gw::app::RobotLinkInfo");
  auto engine = std::make_unique<Engine>();
  defaults_ = engine->parameters();
  worker_ = new EngineWorker(std::move(engine));
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(worker_, &EngineWorker::contourProgress, this, &EngineClient::contourProgress);
  connect(worker_, &EngineWorker::frameReady, this, [this](const FramePtr& f, quint64) {
    if (f) emit frameReady(f);
  });
  connect(worker_, &EngineWorker::idle, this, &EngineClient::onIdle);
  connect(worker_, &EngineWorker::failed, this, [this](const QString& msg, quint64) { emit failed(msg); });
  connect(worker_, &EngineWorker::robotStatus, this, &EngineClient::robotStatus);
  connect(worker_, &EngineWorker::robotStopped, this, &EngineClient::robotStopped);
  connect(worker_, &EngineWorker::sourceFinished, this, [this](quint64) { emit sourceFinished(); });
  connect(worker_, &EngineWorker::sourceOpened, this,
          [this](const SourceSpec& spec, const QString& description, int frames, bool stereo,
                 const std::optional<StereoCalibration>& calibration,
                 quint64) { emit sourceOpened(spec, description, frames, stereo, calibration); });
  thread_.setObjectName("engine");
  thread_.start();
}

EngineClient::~EngineClient() {
  worker_->cancel();
  thread_.quit();
  thread_.wait();
}

quint64 EngineClient::post(std::function<void(EngineWorker*, quint64)> call) {
  const quint64 id = next_request_++;
  if (pending_++ == 0) emit busyChanged(true);
  QMetaObject::invokeMethod(
      worker_, [w = worker_, call = std::move(call), id]() { call(w, id); }, Qt::QueuedConnection);
  return id;
}

void EngineClient::onIdle(quint64 request) {
  if (request == reprocess_request_) {
    reprocess_pending_ = false;
    if (reprocess_dirty_) {
      reprocess_dirty_ = false;
      emit reprocessWanted();
    }
  }
  if (request == frames_request_) {
    frames_pending_ = false;
    emit framesDone();
  }
  if (--pending_ == 0) emit busyChanged(false);
}

void EngineClient::open(const SourceSpec& spec) {
  post([spec](EngineWorker* w, quint64 id) { w->open(spec, id); });
}

void EngineClient::setParameters(const ParamValues& values) {
  post([values](EngineWorker* w, quint64 id) { w->setParameters(values, id); });
}

void EngineClient::setCalibration(const StereoCalibration& calibration) {
  post([calibration](EngineWorker* w, quint64 id) { w->setCalibration(calibration, id); });
}

void EngineClient::setLandmark(const std::optional<LandmarkSegment>& landmark) {
  post([landmark](EngineWorker* w, quint64 id) { w->setLandmark(landmark, id); });
}

void EngineClient::setKeptFrames(int frames) {
  post([frames](EngineWorker* w, quint64 id) { w->setKeptFrames(frames, id); });
}

void EngineClient::reset() {
  post([](EngineWorker* w, quint64 id) { w->reset(id); });
}

void EngineClient::setRobot(const RobotChoice& choice) {
  post([choice](EngineWorker* w, quint64 id) { w->setRobot(choice, id); });
}

void EngineClient::requestFrames(int n) {
  if (n <= 0) return;
  frames_pending_ = true;
  frames_request_ = post([n](EngineWorker* w, quint64 id) { w->runFrames(n, id); });
}

void EngineClient::reprocess(int frame_index) {
  if (reprocess_pending_) {
    reprocess_dirty_ = true;
    return;
  }
  reprocess_pending_ = true;
  if (frame_index >= 0)
    reprocess_request_ =
        post([frame_index](EngineWorker* w, quint64 id) { w->reprocessFrame(frame_index, id); });
  else
    reprocess_request_ = post([](EngineWorker* w, quint64 id) { w->reprocess(id); });
}

void EngineClient::cancel() { worker_->cancel(); }

bool EngineClient::waitIdle(int timeout_ms) {
  QElapsedTimer t;
  t.start();
  while (busy() && t.elapsed() < timeout_ms)
    QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 20);
  QCoreApplication::processEvents();
  return !busy();
}

}  // namespace gw::app
