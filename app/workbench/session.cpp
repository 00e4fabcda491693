#include "session.hpp"

#include "teaching_model.hpp"

#include <QFileInfo>
#include <nlohmann/json.hpp>

#include "camera/calibration_io.hpp"
#include "common/error.hpp"
#include "robot_host.hpp"
#include "target/landmark.hpp"

namespace gw::app {

Session::Session(QObject* parent)
    : QObject(parent), playback_(&engine_), document_(engine_.defaultParameters()), selection_(&playback_) {
  qRegisterMetaType<gw::LogLevel>("gw::LogLevel");
  connect(&engine_, &EngineClient::failed, this, [this](const QString& msg) { log(LogLevel::Error, msg); });
  connect(&engine_, &EngineClient::sourceOpened, this, &Session::onSourceOpened);
  connect(&playback_, &PlaybackController::logMessage, this, &Session::logMessage);
  connect(&experiments_, &ExperimentRunner::failed, this,
          [this](const QString& m) { log(LogLevel::Error, m); });
  connect(&benchmark_, &BenchmarkRunner::failed, this, [this](const QString& m) { log(LogLevel::Error, m); });
  connect(&engine_, &EngineClient::robotStatus, this, [this](const RobotLinkInfo& info) {
    robot_status_ = info;
    emit robotStatusChanged();
  });
  connect(&engine_, &EngineClient::robotStopped, this, [this](const QString& reason) {
    playback_.pause();
    log(LogLevel::Error, tr("robot %1 stopped (zero velocity sent): %2").arg(robot_.ns, reason));
  });
  // One handler per document change: engine first, then the views, then the re-run.
  connect(&document_, &SessionDocument::parametersChanged, this, &Session::onParametersChanged);
  connect(&document_, &SessionDocument::calibrationChanged, this, &Session::onCalibrationChanged);
  connect(&document_, &SessionDocument::landmarkChanged, this, &Session::onLandmarkChanged);
  connect(&document_, &SessionDocument::logMessage, this, &Session::logMessage);
  connect(&source_model_, &SourceModel::changed, this, &Session::sourceChanged);
  connect(&selection_, &SelectionModel::highlightChanged, this, &Session::highlightChanged);
  connect(&selection_, &SelectionModel::selectedGraspChanged, this, &Session::selectedGraspChanged);
  teaching_ = new TeachingModel(this);
  registerPanelState(
      "teaching", [this] { return teaching_->saveState(); },
      [this](const nlohmann::json& j) { teaching_->restoreState(j); });
}

Session::~Session() { engine_.cancel(); }

void Session::log(LogLevel level, const QString& message) { emit logMessage(level, message); }

void Session::onSourceOpened(const SourceSpec& spec, const QString& description, int frames, bool stereo,
                             const std::optional<StereoCalibration>& calibration) {
  if (!bench_path_.isEmpty() && spec.path != bench_path_) {  // another source: the benchmark view is gone
    bench_path_.clear();
    bench_truths_.clear();
    bench_predictions_.clear();
    emit benchmarkViewChanged();
  }
  playback_.sourceOpened(frames);
  source_model_.setOpened({spec, description, frames, stereo, calibration});  // sourceChanged()
  log(LogLevel::Info, tr("opened %1").arg(description));
}

std::optional<StereoCalibration> Session::effectiveCalibration() const {
  return document_.calibration() ? document_.calibration() : source_model_.calibration();
}

nlohmann::json Session::effectiveCalibrationJson() const {
  const std::optional<StereoCalibration> c = effectiveCalibration();
  return c ? calibrationToJson(*c) : nlohmann::json();
}

nlohmann::json Session::calibrationJson() const {
  return document_.calibration() ? calibrationToJson(*document_.calibration()) : nlohmann::json();
}

nlohmann::json Session::landmarkJson() const {
  return document_.landmark() ? landmarkToJson(*document_.landmark()) : nlohmann::json();
}

// ---------------------------------------------------------------- document -> engine

void Session::onParametersChanged(const ParamValues& applied) {
  ParamValues engine_values;
  for (const auto& [name, value] : applied)
    if (engine_.defaultParameters().has(name)) engine_values[name] = value;
  if (!engine_values.empty()) engine_.setParameters(engine_values);
  emit parametersChanged();
  if (!applied.empty()) playback_.inputsChanged();
}

void Session::onCalibrationChanged() {
  if (!document_.calibration()) return;  // forgotten: the engine keeps what it has
  engine_.setCalibration(*document_.calibration());
  playback_.inputsChanged();
}

void Session::onLandmarkChanged() {
  engine_.setLandmark(document_.landmark());
  emit landmarkChanged();
  playback_.inputsChanged();
}

// ---------------------------------------------------------------- parameters (forwarders)

void Session::applyParameterValues(const nlohmann::json& values) {
  document_.applyParameterValues(document_.valuesFromJson(values));
}

bool Session::editParameter(const QString& name, const ParamValue& value) {
  return document_.editParameter(name.toStdString(), value);
}

bool Session::editParameters(const nlohmann::json& values, const QString& text) {
  ParamValues typed;
  try {
    typed = document_.valuesFromJson(values);
  } catch (const std::exception& e) {
    log(LogLevel::Error, QString::fromStdString(e.what()));
    emit parametersChanged();
    return false;
  }
  return document_.editParameters(typed, text);
}

bool Session::resetParameter(const QString& name) { return document_.resetParameter(name.toStdString()); }
void Session::resetAllParameters() { document_.resetAllParameters(); }
bool Session::loadParameterFile(const QString& path) { return document_.loadParameterFile(path); }
bool Session::saveParameterFile(const QString& path) { return document_.saveParameterFile(path); }

// ---------------------------------------------------------------- source

void Session::openSource(const SourceSpec& spec) {
  playback_.pause();
  if (playback_.running()) playback_.cancelWork();
  engine_.open(spec);
  // The first frame is requested when the source opened; on failure the old source goes on.
}

bool Session::openBenchmarkView(int row) {
  const BenchmarkResult& r = benchmark_.last();
  if (row < 0 || row >= static_cast<int>(r.rows.size())) {
    log(LogLevel::Error, tr("benchmark: no view %1 (%2 rows)").arg(row).arg(r.rows.size()));
    return false;
  }
  bench_path_ = QString::fromStdString(r.views[static_cast<std::size_t>(row)].rgb_path);
  bench_truths_ = r.rows[static_cast<std::size_t>(row)].truths;
  bench_predictions_ = r.rows[static_cast<std::size_t>(row)].top;
  emit benchmarkViewChanged();
  openSource({SourceSpec::Kind::Image, bench_path_});
  return true;
}

void Session::loadCalibration(const QString& path) {
  try {
    const StereoCalibration calib = gw::loadCalibration(path.toStdString());
    const std::optional<LandmarkSegment> lm =
        loadLandmark(path.toStdString());  // validated before anything changes
    document_.setCalibration(calib);
    log(LogLevel::Info, tr("calibration loaded from %1").arg(path));
    if (lm) {
      document_.editLandmark(*lm, tr("Landmark from %1").arg(QFileInfo(path).fileName()));
      log(LogLevel::Info, tr("landmark segment loaded from %1").arg(path));
    }
  } catch (const std::exception& e) {
    log(LogLevel::Error, QString::fromStdString(e.what()));
  }
}

void Session::setLandmarkJson(const nlohmann::json& landmark) {
  document_.setLandmark(landmark.is_null()
                            ? std::nullopt
                            : std::optional<LandmarkSegment>(landmarkFromJson(landmark, "landmark")));
}

bool Session::editLandmark(const nlohmann::json& landmark, const QString& text) {
  std::optional<LandmarkSegment> lm;
  try {
    if (!landmark.is_null()) lm = landmarkFromJson(landmark, "landmark");
  } catch (const std::exception& e) {
    log(LogLevel::Error, QString::fromStdString(e.what()));
    return false;
  }
  document_.editLandmark(lm, text);
  return true;
}

void Session::setCalibrationJson(const nlohmann::json& calib) {
  document_.setCalibration(calib.is_null()
                               ? std::nullopt
                               : std::optional<StereoCalibration>(calibrationFromJson(calib, "session")));
}

// ---------------------------------------------------------------- robot

bool Session::setRobotChoice(const RobotChoice& choice) {
  try {
    if (choice.dds && !ddsAvailable()) throw InputError("robot", ddsUnavailableReason().toStdString());
    RobotChoice::fromJson(choice.toJson());  // the same checks as a session file's
    if (choice.dds) {
      const QString security = checkRobotSecurity(choice);  // enforce: names the refused file
      if (!security.isEmpty() && !(choice == robot_))
        log(LogLevel::Info, QStringLiteral("Robot: ") + security);
    }
  } catch (const std::exception& e) {
    log(LogLevel::Error, QString::fromStdString(e.what()));
    emit robotChoiceChanged();  // the menu shows the kept choice again
    return false;
  }
  if (choice == robot_) return true;
  robot_ = choice;
  robot_status_ = RobotLinkInfo{};
  robot_status_.state = choice.dds ? RobotLinkInfo::State::NotUsed : RobotLinkInfo::State::InProcess;
  engine_.setRobot(choice);
  emit robotChoiceChanged();
  emit robotStatusChanged();
  log(LogLevel::Info, choice.dds
                          ? tr("robot: DDS %1 (staleness %2 s, domain %3)")
                                .arg(choice.ns)
                                .arg(choice.stale_s)
                                .arg(choice.domain < 0 ? tr("ROS_DOMAIN_ID") : QString::number(choice.domain))
                          : tr("robot: in-process (simulated)"));
  if (source().kind == SourceSpec::Kind::Scene) openSource(source());
  return true;
}

// ---------------------------------------------------------------- highlight / panels

void Session::setHighlightedPoint(int contour, int index) { selection_.setHighlightedPoint(contour, index); }
void Session::setSelectedGraspIndex(int index) { selection_.setSelectedGraspIndex(index); }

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
