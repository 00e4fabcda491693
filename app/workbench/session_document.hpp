#pragma once
// The workbench document: what the user edits and a session file saves — the parameter
// set, the loaded stereo calibration and the landmark segment — and the undo stack of those
// edits. Values are typed here (ParameterSet, StereoCalibration, LandmarkSegment); JSON is
// read and written only at files (parameter files, session files). Every change is reported
// by one signal per part, carrying what changed; the Session mirrors it into the engine.
#include <QObject>
#include <QUndoStack>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "camera/camera_model.hpp"
#include "common/log_level.hpp"
#include "common/parameters.hpp"
#include "param_values.hpp"
#include "target/landmark.hpp"

namespace gw::app {

class SessionDocument : public QObject {
  Q_OBJECT
 public:
  /// `defaults`: every parameter the workbench knows, at its default value.
  explicit SessionDocument(ParameterSet defaults, QObject* parent = nullptr);

  const ParameterSet& parameters() const { return params_; }
  QUndoStack* undoStack() { return &undo_; }

  /// One undoable edit; a bad value is reported (logMessage) and refused (false).
  bool editParameter(const std::string& name, const ParamValue& value);
  /// Several values as one undoable edit, all-or-nothing; a bad value is reported and refused.
  bool editParameters(const ParamValues& values, const QString& text);
  bool resetParameter(const std::string& name);
  void resetAllParameters();
  /// Loading is one undoable edit; errors name the file.
  bool loadParameterFile(const QString& path);
  bool saveParameterFile(const QString& path);
  /// Applies values without undo (the undo commands, session files); all-or-nothing,
  /// throws ParameterError naming the value.
  void applyParameterValues(const ParamValues& values);

  /// The loaded calibration (nullopt: the source's own is used).
  const std::optional<StereoCalibration>& calibration() const { return calibration_; }
  void setCalibration(std::optional<StereoCalibration> calibration);

  /// The landmark segment (nullopt: the default one of the "target" parameters).
  const std::optional<LandmarkSegment>& landmark() const { return landmark_; }
  /// Without undo (the undo command, session files).
  void setLandmark(std::optional<LandmarkSegment> landmark);
  /// The user's landmark change: one undoable edit (nothing when it is the same landmark).
  void editLandmark(std::optional<LandmarkSegment> landmark, const QString& text);

  /// The values of `names` now (an edit's "before").
  ParamValues valuesOf(const ParamValues& names) const;
  /// The values a JSON object of a file names ({"alpha_deg": 150, ...}), typed by their
  /// specs; ParameterError naming an unknown key or a bad value.
  ParamValues valuesFromJson(const nlohmann::json& j) const;
  /// Every value of a parameter set, by name.
  static ParamValues valuesOf(const ParameterSet& set);

 signals:
  /// `applied`: the values set (empty: nothing changed, an edit was refused and the views
  /// show the kept values again).
  void parametersChanged(const gw::app::ParamValues& applied);
  void calibrationChanged();
  void landmarkChanged();
  void logMessage(gw::LogLevel level, const QString& message);

 private:
  void refuse(const std::exception& e);
  ParameterSet params_;
  QUndoStack undo_;
  std::optional<StereoCalibration> calibration_;
  std::optional<LandmarkSegment> landmark_;
};

}  // namespace gw::app
