#include "session_document.hpp"

#include <QFileInfo>

#include "parameter_command.hpp"

namespace gw::app {

SessionDocument::SessionDocument(ParameterSet defaults, QObject* parent)
    : QObject(parent), params_(std::move(defaults)) {}

namespace {
/// Sets `values` in `set`, each validated by its spec (ParameterError naming it).
void setChecked(ParameterSet& set, const ParamValues& values) {
  for (const auto& [name, value] : values) {
    set.spec(name).validate(value);
    set.set(name, value);
  }
}
}  // namespace

void SessionDocument::refuse(const std::exception& e) {
  emit logMessage(LogLevel::Error, QString::fromStdString(e.what()));
  emit parametersChanged({});  // the views show the kept values again
}

ParamValues SessionDocument::valuesOf(const ParamValues& names) const {
  ParamValues v;
  for (const auto& [name, value] : names) v[name] = params_.value(name);
  return v;
}

ParamValues SessionDocument::valuesFromJson(const nlohmann::json& j) const {
  ParameterSet copy = params_;
  copy.fromJson(j);  // ParameterError naming an unknown key or a bad value
  ParamValues v;
  for (const auto& [name, value] : j.items()) v[name] = copy.value(name);
  return v;
}

ParamValues SessionDocument::valuesOf(const ParameterSet& set) {
  ParamValues v;
  for (const ParamSpec& s : set.specs()) v[s.name] = set.value(s.name);
  return v;
}

void SessionDocument::applyParameterValues(const ParamValues& values) {
  ParameterSet copy = params_;
  setChecked(copy, values);  // throws, nothing changed
  params_ = std::move(copy);
  emit parametersChanged(values);
}

bool SessionDocument::editParameter(const std::string& name, const ParamValue& value) {
  ParamValue coerced;
  try {
    const ParamSpec& spec = params_.spec(name);
    spec.validate(value);
    coerced = spec.coerce(value);
  } catch (const std::exception& e) {
    refuse(e);
    return false;
  }
  if (coerced == params_.value(name)) return true;
  undo_.push(new ParameterEditCommand(
      this, {{name, params_.value(name)}}, {{name, coerced}},
      tr("Set %1 = %2").arg(QString::fromStdString(name), QString::fromStdString(toString(coerced))), true));
  return true;
}

bool SessionDocument::editParameters(const ParamValues& values, const QString& text) {
  ParameterSet copy = params_;
  try {
    setChecked(copy, values);
  } catch (const std::exception& e) {
    refuse(e);
    return false;
  }
  ParamValues before = valuesOf(values), after;
  for (const auto& [name, value] : values) after[name] = copy.value(name);
  if (before == after) return true;
  undo_.push(new ParameterEditCommand(this, std::move(before), std::move(after), text, false));
  return true;
}

bool SessionDocument::resetParameter(const std::string& name) {
  if (!params_.has(name)) return false;
  return editParameter(name, params_.spec(name).default_value);
}

void SessionDocument::resetAllParameters() {
  ParameterSet copy = params_;
  copy.resetAll();
  ParamValues before = valuesOf(params_), after = valuesOf(copy);
  if (before == after) return;
  undo_.push(
      new ParameterEditCommand(this, std::move(before), std::move(after), tr("Reset all parameters"), false));
}

bool SessionDocument::loadParameterFile(const QString& path) {
  ParameterSet copy = params_;
  try {
    copy.loadFile(path.toStdString());
  } catch (const std::exception& e) {
    emit logMessage(LogLevel::Error, QString::fromStdString(e.what()));
    return false;
  }
  undo_.push(new ParameterEditCommand(this, valuesOf(params_), valuesOf(copy),
                                      tr("Load parameters %1").arg(QFileInfo(path).fileName()), false));
  emit logMessage(LogLevel::Info, tr("parameters loaded from %1").arg(path));
  return true;
}

bool SessionDocument::saveParameterFile(const QString& path) {
  try {
    params_.saveFile(path.toStdString());
  } catch (const std::exception& e) {
    emit logMessage(LogLevel::Error, QString::fromStdString(e.what()));
    return false;
  }
  emit logMessage(LogLevel::Info, tr("parameters saved to %1").arg(path));
  return true;
}

void SessionDocument::setCalibration(std::optional<StereoCalibration> calibration) {
  calibration_ = std::move(calibration);
  emit calibrationChanged();
}

void SessionDocument::setLandmark(std::optional<LandmarkSegment> landmark) {
  landmark_ = std::move(landmark);
  emit landmarkChanged();
}

void SessionDocument::editLandmark(std::optional<LandmarkSegment> landmark, const QString& text) {
  if (landmark == landmark_) return;
  undo_.push(new LandmarkEditCommand(this, landmark_, std::move(landmark), text));
}

}  // namespace gw::app
