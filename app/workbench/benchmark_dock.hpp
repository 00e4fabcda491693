#pragma once
// The Benchmark dock: the built-in grasp benchmark in the workbench. Form:
// a Jacquard-format dataset folder, what the predictor sees (RGB image or true mask), top-k
// and threads; Run / Cancel with a progress bar. The session's BenchmarkRunner runs the same
// core evaluation as `grasp-cli eval` with the session's perception and grasp parameters
// (its own thread); the dock shows one row per view (success top-1 / top-k, IoU, angle error,
// time, segmentation IoU, status) and the summary. A gripper profile (px, samples/grippers or
// any file; the same as `grasp-cli eval --gripper`) may replace the parameters' gripper fields
// for the run only (applyImageGripperProfile); the session's parameters are not edited. A click on a row
// opens that view as the image source with the "ground_truth" layer (Session::openBenchmarkView). The
// settings are saved in session files ("benchmark" panel).
#include <nlohmann/json.hpp>

#include "docks.hpp"
#include "evaluation/grasp_evaluation.hpp"

class QComboBox;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace gw::app {

class BenchmarkDock : public SessionDock {
  Q_OBJECT
 public:
  explicit BenchmarkDock(QWidget* parent);
  void setSession(Session* s) override;

  /// Starts the benchmark the form describes; false (logged) when the folder holds no view.
  bool start();
  /// Opens row `row` of the table (as a click does).
  bool openRow(int row);
  nlohmann::json settings() const;
  void restoreSettings(const nlohmann::json& j);

  /// The table's cells of one row: view, top-1, top-k, IoU, angle error deg, time ms,
  /// segmentation IoU ("—" without a mask), status.
  static QStringList rowCells(const ViewEvaluation& r);
  /// The summary line: views, top-1 and top-k successes and rates, mean IoU, segmentation
  /// IoU mean / min, views without prediction, median time.
  static QString summaryText(const EvaluationSummary& s, int top_k);

  QLineEdit* datasetEdit() const { return dataset_; }
  QComboBox* inputCombo() const { return input_; }
  QSpinBox* topKSpin() const { return top_k_; }
  QSpinBox* jobsSpin() const { return jobs_; }
  /// The gripper profile choice: data = file path, "" = the parameters' own gripper fields.
  QComboBox* gripperCombo() const { return gripper_; }
  /// Selects the profile at `path` ("" = none), adding it to the choice when it is not listed.
  void setGripperProfile(const QString& path);
  QString gripperProfile() const;
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }
  QProgressBar* progressBar() const { return progress_; }
  QLabel* summaryLabel() const { return summary_; }
  QTableWidget* table() const { return table_; }

 private:
  QWidget* buildForm();
  QLayout* buildGripperRow(QWidget* w);
  void showResult();

  QLineEdit* dataset_ = nullptr;
  QComboBox *input_ = nullptr, *gripper_ = nullptr;
  QSpinBox *top_k_ = nullptr, *jobs_ = nullptr;
  QPushButton *browse_ = nullptr, *gripper_browse_ = nullptr, *run_ = nullptr, *cancel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* summary_ = nullptr;
  QTableWidget* table_ = nullptr;
};

}  // namespace gw::app
