#pragma once
// The Experiments dock: robustness experiments on the open scene (closed
// loop: noise x lambda over random start poses) or on the open image or scene (grasp
// search: noise x blur). Settings form, Run / Cancel with a progress bar, the plots
// (widgets/robustness_plots.hpp), the per-setting table, export of every run as CSV and
// of the plots as PNG / PDF. The experiment runs in the Session's ExperimentRunner
// (its own thread); the settings are saved in session files ("experiments" panel).
#include <nlohmann/json.hpp>

#include "docks.hpp"

class QComboBox;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace gw::widgets {
class RobustnessPlots;
}

namespace gw::app {

class ExperimentsDock : public SessionDock {
  Q_OBJECT
 public:
  explicit ExperimentsDock(QWidget* parent);
  void setSession(Session* s) override;

  /// Starts the experiment the form describes on the session's source; false (logged) when
  /// the form or the source does not allow it.
  bool start();
  bool exportCsv(const QString& path);    ///< every run, atomically
  bool exportPlots(const QString& path);  ///< PNG, or PDF for *.pdf
  nlohmann::json settings() const;
  void restoreSettings(const nlohmann::json& j);

  QComboBox* modeCombo() const { return mode_; }
  QSpinBox* runsSpin() const { return runs_; }
  QLineEdit* noiseEdit() const { return noise_; }
  QLineEdit* lambdaEdit() const { return lambda_; }
  QLineEdit* blurEdit() const { return blur_; }
  QLineEdit* rangeEdit() const { return range_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }
  QProgressBar* progressBar() const { return progress_; }
  QTableWidget* table() const { return table_; }
  widgets::RobustnessPlots* plots() const { return plots_; }

 private:
  QWidget* buildForm();
  void showResult();
  void updateMode();

  QComboBox* mode_ = nullptr;
  QComboBox* dof_ = nullptr;
  QSpinBox *runs_ = nullptr, *seed_ = nullptr, *jobs_ = nullptr;
  QLineEdit *noise_ = nullptr, *lambda_ = nullptr, *blur_ = nullptr, *range_ = nullptr;
  QPushButton *run_ = nullptr, *cancel_ = nullptr, *export_csv_ = nullptr, *export_plots_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QTableWidget* table_ = nullptr;
  widgets::RobustnessPlots* plots_ = nullptr;
};

}  // namespace gw::app
