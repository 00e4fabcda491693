#include "session.hpp"

#include "teaching_model.hpp"

#include <QFileInfo>
#include <nlohmann/json.hpp>
#include <variant>

#include "camera/calibration_io.hpp"
#include "common/error.hpp"
#include "parameter_command.hpp"
#include "robot_host.hpp"
#include "target/landmark.hpp"

namespace gw::app {

namespace {
nlohmann::json toJsonValue(const ParamValue& v) {
  return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}
}  // namespace

Session::Session(QObject* parent)
    : QObject(parent), playback_(&engine_), params_(engine_.defaultParameters()) {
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
  // Before any dock's connection: a dock reading the selection on frameChanged sees it reset.
  connect(&playback_, &PlaybackController::frameChanged, this, [this] { selected_grasp_ = -1; });
  teaching_ = new TeachingModel(this);
  registerPanelState(
      "teaching", [this] { return teaching_->saveState(); },
      [this](const nlohmann::json& j) { teaching_->restoreState(j); });
}

Session::~Session() { engine_.cancel(); }

void Session::log(LogLevel level, const QString& message) { emit logMessage(level, message); }

void Session::onSourceOpened(const SourceSpec& spec, const QString& description, int frames, bool stereo,
                             const nlohmann::json& calibration) {
  source_ = spec;
  source_calibration_ = calibration;
  source_description_ = description;
  source_frames_ = frames;
  source_stereo_ = stereo;
  if (!bench_path_.isEmpty() && spec.path != bench_path_) {  // another source: the benchmark view is gone
    bench_path_.clear();
    bench_truths_.clear();
    bench_predictions_.clear();
    emit benchmarkViewChanged();
  }
  playback_.sourceOpened(frames);
  emit sourceChanged();
  log(LogLevel::Info, tr("opened %1").arg(description));
}

nlohmann::json Session::effectiveCalibrationJson() const {
  return calibration_.is_null() ? source_calibration_ : calibration_;
}

// ---------------------------------------------------------------- parameters

void Session::applyParameterValues(const nlohmann::json& values) {
  ParameterSet copy = params_;
  copy.fromJson(values);  // throws ParameterError, nothing changed
  params_ = std::move(copy);
  nlohmann::json engine_values = nlohmann::json::object();
  for (const auto& [name, value] : values.items())
    if (engine_.defaultParameters().has(name)) engine_values[name] = value;
  if (!engine_values.empty()) engine_.setParameters(engine_values);
  emit parametersChanged();
  playback_.inputsChanged();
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

bool Session::editParameters(const nlohmann::json& values, const QString& text) {
  ParameterSet copy = params_;
  try {
    copy.fromJson(values);
  } catch (const std::exception& e) {
    log(LogLevel::Error, QString::fromStdString(e.what()));
    emit parametersChanged();
    return false;
  }
  nlohmann::json before = nlohmann::json::object(), after = nlohmann::json::object();
  for (const auto& [name, value] : values.items()) {
    before[name] = toJsonValue(params_.value(name));
    after[name] = toJsonValue(copy.value(name));
  }
  if (before == after) return true;
  undo_.push(new ParameterEditCommand(this, before, after, text, false));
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
  engine_.setLandmark(landmark);
  emit landmarkChanged();
  playback_.inputsChanged();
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
  engine_.setCalibration(calib);
  playback_.inputsChanged();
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
  if (source_.kind == SourceSpec::Kind::Scene) openSource(source_);
  return true;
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
