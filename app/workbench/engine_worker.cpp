#include "engine_worker.hpp"

#include <exception>

#include "camera/calibration_io.hpp"
#include "target/landmark.hpp"

namespace gw::app {

EngineWorker::EngineWorker(std::unique_ptr<Engine> engine) : engine_(std::move(engine)) {
  qRegisterMetaType<QVector<double>>();
  progress_clock_.start();
  engine_->setContourProgress([this](int contour, const GaResult& r) {
    if (r.generations > 1 && progress_clock_.elapsed() < 50) return true;  // the frame brings the rest
    progress_clock_.restart();
    QVector<double> best, mean;
    best.reserve(static_cast<qsizetype>(r.history.size()));
    mean.reserve(static_cast<qsizetype>(r.history.size()));
    for (const GaGeneration& g : r.history) best.push_back(g.best), mean.push_back(g.mean);
    emit contourProgress(contour, best, mean);
    return true;
  });
}
EngineWorker::~EngineWorker() = default;

namespace {
template <class F>
bool guarded(EngineWorker* w, quint64 request, F&& f, void (EngineWorker::*fail)(const QString&, quint64)) {
  try {
    f();
    return true;
  } catch (const std::exception& e) {
    emit(w->*fail)(QString::fromStdString(e.what()), request);
  } catch (...) {
    emit(w->*fail)(QStringLiteral("unknown error in the engine"), request);
  }
  return false;
}
}  // namespace

void EngineWorker::open(const SourceSpec& spec, quint64 request) {
  guarded(
      this, request,
      [&] {
        robot_.open(*engine_, spec);
        const FrameSource* src = engine_->source();
        std::optional<StereoCalibration> calib;
        if (src && src->calibration()) calib = src->calibration();
        if (robot_.remote() && engine_->calibration())  // the scene's head, in another process
          calib = engine_->calibration();
        const RobotLinkInfo info = robot_.poll();
        QString description = src ? QString::fromStdString(src->description()) : spec.describe();
        if (robot_.remote())
          description = QStringLiteral("%1 with %2").arg(spec.describe(), info.description);
        emit robotStatus(info);
        emit sourceOpened(spec, description, src ? src->frameCount() : -1, src && src->isStereo(), calib,
                          request);
      },
      &EngineWorker::failed);
  emit idle(request);
}

void EngineWorker::setParameters(const ParamValues& values, quint64 request) {
  guarded(
      this, request,
      [&] {
        ParameterSet& p = engine_->parameters();
        for (const auto& [name, value] : values) p.spec(name).validate(value);  // all or nothing
        for (const auto& [name, value] : values) p.set(name, value);
      },
      &EngineWorker::failed);
  emit idle(request);
}

void EngineWorker::setCalibration(const StereoCalibration& calibration, quint64 request) {
  guarded(
      this, request, [&] { engine_->setCalibration(calibration); }, &EngineWorker::failed);
  emit idle(request);
}

void EngineWorker::runFrames(int count, quint64 request) {
  cancel_ = false;
  for (int i = 0; i < count && !cancel_; ++i) {
    FramePtr r;
    if (!guarded(
            this, request, [&] { r = engine_->step(); }, &EngineWorker::failed))
      break;
    if (!r) {
      emit sourceFinished(request);
      break;
    }
    emit frameReady(r, request);
    if (pollRobot()) break;
    if (engine_->finished()) {
      emit sourceFinished(request);
      break;
    }
  }
  emit idle(request);
}

void EngineWorker::reprocess(quint64 request) {
  FramePtr r;
  if (guarded(
          this, request, [&] { r = engine_->reprocess(); }, &EngineWorker::failed) &&
      r)
    emit frameReady(r, request);
  emit idle(request);
}

void EngineWorker::reprocessFrame(int frame_index, quint64 request) {
  FramePtr r;
  if (guarded(
          this, request, [&] { r = engine_->reprocessFrame(frame_index); }, &EngineWorker::failed)) {
    if (r)
      emit frameReady(r, request);
    else
      emit failed(QStringLiteral(
                      "frame %1 is no longer kept by the engine: it cannot be re-run (step to a newer frame)")
                      .arg(frame_index),
                  request);
  }
  emit idle(request);
}

void EngineWorker::setKeptFrames(int frames, quint64 request) {
  engine_->setKeptFrames(frames);
  emit idle(request);
}

void EngineWorker::setLandmark(const std::optional<LandmarkSegment>& landmark, quint64 request) {
  guarded(
      this, request, [&] { engine_->setLandmark(landmark); }, &EngineWorker::failed);
  emit idle(request);
}

void EngineWorker::setRobot(const RobotChoice& choice, quint64 request) {
  robot_.setChoice(choice);
  if (!robot_timer_) {
    robot_timer_ = new QTimer(this);
    robot_timer_->setInterval(200);
    connect(robot_timer_, &QTimer::timeout, this, [this] {
      if (robot_.remote()) pollRobot();
    });
  }
  if (choice.dds)
    robot_timer_->start();
  else
    robot_timer_->stop();
  emit idle(request);
}

bool EngineWorker::pollRobot() {
  std::optional<QString> stop;
  const RobotLinkInfo info = robot_.poll(&stop);
  emit robotStatus(info);
  if (stop) emit robotStopped(*stop);
  return info.stopped();
}

void EngineWorker::reset(quint64 request) {
  guarded(
      this, request, [&] { engine_->reset(); }, &EngineWorker::failed);
  emit idle(request);
}

}  // namespace gw::app
