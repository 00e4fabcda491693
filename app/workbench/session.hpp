#pragma once
// The workbench session: one object the docks get (setSession) that holds three models
// and the subsystems they drive.
//   SessionDocument  the parameters, the loaded calibration and the landmark, and the undo
//                    stack of their edits (session_document.hpp)
//   SourceModel      the source the engine opened and its own calibration (source_model.hpp)
//   SelectionModel   view state: the highlighted contour point, the selected grasp
//                    (selection_model.hpp)
// The Session mirrors every document change into the engine (typed values, never JSON,
// between the threads) and re-runs the shown frame, each in one handler, in a fixed order.
// Processing lives in the EngineClient (worker thread requests) and the
// PlaybackController (history, playback, jumps and batch runs). The functions below
// that read or edit a model forward to it (kept so that docks written against the
// Session go on working).
#include <QObject>
#include <QUndoStack>
#include <functional>
#include <map>
#include <optional>

#include "benchmark_runner.hpp"
#include "common/log_level.hpp"
#include "common/parameters.hpp"
#include "engine_client.hpp"
#include "experiment_runner.hpp"
#include "playback_controller.hpp"
#include "robot_choice.hpp"
#include "selection_model.hpp"
#include "session_document.hpp"
#include "source_model.hpp"

namespace gw::app {

class TeachingModel;

class Session : public QObject {
  Q_OBJECT
 public:
  explicit Session(QObject* parent = nullptr);
  ~Session() override;

  EngineClient* engine() { return &engine_; }
  PlaybackController* playback() { return &playback_; }
  /// Robustness experiments (their own thread; the Experiments dock shows them).
  ExperimentRunner* experiments() { return &experiments_; }
  /// The grasp benchmark (its own thread; the Benchmark dock shows it).
  BenchmarkRunner* benchmark() { return &benchmark_; }
  const PlaybackController* playback() const { return &playback_; }
  /// Teaching mode's object and grasp points (teaching_model.hpp).
  TeachingModel* teaching() const { return teaching_; }

  /// The document (parameters, calibration, landmark, undo), the source and the view state.
  SessionDocument* document() { return &document_; }
  const SessionDocument* document() const { return &document_; }
  const SourceModel* sourceModel() const { return &source_model_; }
  SelectionModel* selection() { return &selection_; }

  // --- parameters (the document's, mirrored into the engine) ---
  const ParameterSet& parameters() const { return document_.parameters(); }
  QUndoStack* undoStack() { return document_.undoStack(); }
  /// Pushes an undoable edit; a bad value is logged and refused (returns false).
  bool editParameter(const QString& name, const ParamValue& value);
  /// Several parameters as one undoable edit (e.g. a gripper profile's four fields);
  /// all-or-nothing: a bad value is logged and refused (returns false).
  bool editParameters(const nlohmann::json& values, const QString& text);
  bool resetParameter(const QString& name);
  void resetAllParameters();
  /// Loads / saves a parameter set (JSON). Loading is one undoable edit.
  bool loadParameterFile(const QString& path);
  bool saveParameterFile(const QString& path);
  /// Applies values without undo (used by the undo commands and session loading).
  /// All-or-nothing; throws ParameterError.
  void applyParameterValues(const nlohmann::json& values);

  // --- source ---
  /// Opens a source in the engine (pauses playback); sourceChanged() once it opened,
  /// a logged error (and the old source kept) when it cannot be opened.
  void openSource(const SourceSpec& spec);
  const SourceSpec& source() const { return source_model_.spec(); }
  QString sourceDescription() const { return source_model_.description(); }
  int sourceFrameCount() const { return source_model_.frameCount(); }
  bool sourceStereo() const { return source_model_.stereo(); }
  void loadCalibration(const QString& path);
  /// The loaded calibration in its file form (null: none loaded); setting null forgets it.
  /// Throws InputError on bad content.
  void setCalibrationJson(const nlohmann::json& calib);
  nlohmann::json calibrationJson() const;
  /// The calibration the engine uses: the loaded one, else the source's own (simulated
  /// head, rendered sequence); nullopt / null when neither exists.
  std::optional<StereoCalibration> effectiveCalibration() const;
  nlohmann::json effectiveCalibrationJson() const;
  /// Sets the landmark segment (JSON of target/landmark.hpp; null = the default
  /// landmark of the "target" parameters) and re-runs the shown frame. No undo
  /// (used by the undo command and session loading); throws InputError on bad content.
  void setLandmarkJson(const nlohmann::json& landmark);
  /// The user's landmark change (wizard, calibration file): one undoable edit.
  /// A bad landmark is logged and refused (returns false).
  bool editLandmark(const nlohmann::json& landmark, const QString& text);
  nlohmann::json landmarkJson() const;

  // --- robot (robot_choice.hpp) ---
  /// Chooses the robot: in-process, or DDS (namespace, staleness time, domain). A scene
  /// that is open is opened again with it. A DDS choice in a build without Cyclone DDS,
  /// or with a bad namespace / staleness time, is logged and refused (returns false).
  bool setRobotChoice(const RobotChoice& choice);
  const RobotChoice& robotChoice() const { return robot_; }
  /// The remote robot's connection state as last reported by the engine's thread.
  const RobotLinkInfo& robotStatus() const { return robot_status_; }

  // --- benchmark view ---
  /// Opens row `row` of the last benchmark result: its RGB image becomes the source and,
  /// while it stays the source, its ground-truth rectangles and the benchmark's top-k
  /// predictions are benchmarkTruths() / benchmarkPredictions() (the "ground_truth" layer).
  /// False (logged) for a row that does not exist.
  bool openBenchmarkView(int row);
  /// True while the source is the benchmark view opened last.
  bool benchmarkViewShown() const { return !bench_path_.isEmpty() && source().path == bench_path_; }
  const std::vector<GraspRectangle>& benchmarkTruths() const { return bench_truths_; }
  const std::vector<GraspRectangle>& benchmarkPredictions() const { return bench_predictions_; }

  // --- cross-highlighting and selection (the SelectionModel's) ---
  int highlightContour() const { return selection_.highlightContour(); }
  int highlightIndex() const { return selection_.highlightIndex(); }
  /// -1 = the search's own selection (void once another frame is shown).
  int selectedGraspIndex() const { return selection_.selectedGraspIndex(); }

  // --- per-panel state saved in session files ---
  using StateSave = std::function<nlohmann::json()>;
  using StateRestore = std::function<void(const nlohmann::json&)>;
  void registerPanelState(const QString& key, StateSave save, StateRestore restore);
  nlohmann::json savePanelStates() const;
  void restorePanelStates(const nlohmann::json& j);

 public slots:
  void setHighlightedPoint(int contour, int index);
  void setSelectedGraspIndex(int index);
  void log(gw::LogLevel level, const QString& message);

 signals:
  void parametersChanged();
  void sourceChanged();
  void landmarkChanged();
  void highlightChanged(int contour, int index);
  void selectedGraspChanged(int index);
  void logMessage(gw::LogLevel level, const QString& message);
  void robotChoiceChanged();
  void robotStatusChanged();
  void benchmarkViewChanged();

 private:
  void onSourceOpened(const SourceSpec& spec, const QString& description, int frames, bool stereo,
                      const std::optional<StereoCalibration>& calibration);
  void onParametersChanged(const ParamValues& applied);
  void onCalibrationChanged();
  void onLandmarkChanged();

  EngineClient engine_;
  PlaybackController playback_;
  ExperimentRunner experiments_;
  BenchmarkRunner benchmark_;
  QString bench_path_;  ///< the benchmark view's image while it is (or is being opened as) the source
  std::vector<GraspRectangle> bench_truths_, bench_predictions_;
  SessionDocument document_;
  SourceModel source_model_;
  SelectionModel selection_;
  RobotChoice robot_;
  RobotLinkInfo robot_status_;
  TeachingModel* teaching_ = nullptr;
  std::map<QString, std::pair<StateSave, StateRestore>> panel_states_;
};

}  // namespace gw::app
