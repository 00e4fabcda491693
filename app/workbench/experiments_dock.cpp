#include "experiments_dock.hpp"
#include "dock_ids.hpp"

#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>

#include "common/file_io.hpp"
#include "experiment_runner.hpp"
#include "widgets/robustness_plots.hpp"

namespace gw::app {

namespace {
/// "0,2,4" -> numbers; empty optional on a malformed list.
std::optional<std::vector<double>> numbers(const QString& text) {
  std::vector<double> v;
  for (const QString& part : text.split(',')) {
    bool ok = false;
    const double x = part.trimmed().toDouble(&ok);
    if (!ok) return std::nullopt;
    v.push_back(x);
  }
  return v;
}

QString cell(double v, int prec) {
  return std::isfinite(v) ? QString::number(v, 'f', prec) : QStringLiteral("—");
}
}  // namespace

ExperimentsDock::ExperimentsDock(QWidget* parent)
    : SessionDock(tr("Experiments"), dock_id::kExperiments, parent) {
  auto* split = new QSplitter(Qt::Horizontal, this);
  auto* scroll = new QScrollArea(split);  // the form never widens the window (1366 px screens)
  scroll->setWidget(buildForm());
  scroll->setWidgetResizable(true);
  scroll->setMinimumWidth(180);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  split->addWidget(scroll);
  auto* right = new QSplitter(Qt::Vertical, split);
  plots_ = new widgets::RobustnessPlots(right);
  table_ = new QTableWidget(0, 9, right);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setMinimumWidth(120);
  right->addWidget(plots_);
  right->addWidget(table_);
  right->setStretchFactor(0, 3);
  split->addWidget(right);
  split->setStretchFactor(1, 4);
  setWidget(split);
  updateMode();
}

QWidget* ExperimentsDock::buildForm() {
  auto* w = new QWidget(this);
  auto* form = new QFormLayout(w);
  mode_ = new QComboBox(w);
  mode_->addItems({tr("Closed loop (scene)"), tr("Grasp search (image or scene)")});
  runs_ = new QSpinBox(w);
  runs_->setRange(1, 10000);
  runs_->setValue(20);
  noise_ = new QLineEdit("0,2,4", w);
  noise_->setToolTip(tr("image noise sigmas, gray levels, comma-separated"));
  lambda_ = new QLineEdit("1", w);
  lambda_->setToolTip(tr("closed loop: gains lambda (1/s), comma-separated"));
  blur_ = new QLineEdit("0.7", w);
  blur_->setToolTip(tr("camera blur sigma (px); grasp search: comma-separated levels"));
  range_ = new QLineEdit("0.03,0.03,0.02,60", w);
  range_->setToolTip(tr("closed loop: start poses uniform in the scene's start +- x_m,y_m,z_m,yaw_deg"));
  dof_ = new QComboBox(w);
  dof_->addItems({"4", "6"});
  seed_ = new QSpinBox(w);
  seed_->setRange(0, 1 << 30);
  seed_->setValue(1);
  jobs_ = new QSpinBox(w);
  jobs_->setRange(1, 16);
  jobs_->setValue(2);
  form->addRow(tr("Experiment:"), mode_);
  form->addRow(tr("Runs per setting:"), runs_);
  form->addRow(tr("Noise σ (gray):"), noise_);
  form->addRow(tr("λ (1/s):"), lambda_);
  form->addRow(tr("Blur σ (px):"), blur_);
  form->addRow(tr("Start range:"), range_);
  form->addRow(tr("D.o.f.:"), dof_);
  form->addRow(tr("Seed:"), seed_);
  form->addRow(tr("Threads:"), jobs_);
  run_ = new QPushButton(tr("Run"), w);
  cancel_ = new QPushButton(tr("Cancel"), w);
  cancel_->setEnabled(false);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  form->addRow(buttons);
  progress_ = new QProgressBar(w);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  form->addRow(progress_);
  export_csv_ = new QPushButton(tr("Export CSV..."), w);
  export_plots_ = new QPushButton(tr("Export plots..."), w);
  auto* exports = new QHBoxLayout;
  exports->addWidget(export_csv_);
  exports->addWidget(export_plots_);
  form->addRow(exports);
  connect(mode_, &QComboBox::currentIndexChanged, this, &ExperimentsDock::updateMode);
  connect(run_, &QPushButton::clicked, this, [this] { start(); });
  connect(export_csv_, &QPushButton::clicked, this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Export runs"), "experiment.csv", "CSV (*.csv)");
    if (!p.isEmpty()) exportCsv(p);
  });
  connect(export_plots_, &QPushButton::clicked, this, [this] {
    const QString p =
        QFileDialog::getSaveFileName(this, tr("Export plots"), "experiment.png", "PNG (*.png);;PDF (*.pdf)");
    if (!p.isEmpty()) exportPlots(p);
  });
  return w;
}

void ExperimentsDock::updateMode() {
  const bool loop = mode_->currentIndex() == 0;
  for (QWidget* w : std::initializer_list<QWidget*>{lambda_, range_, dof_}) w->setEnabled(loop);
}

void ExperimentsDock::setSession(Session* s) {
  session_ = s;
  ExperimentRunner* r = s->experiments();
  connect(cancel_, &QPushButton::clicked, r, &ExperimentRunner::cancel);
  connect(r, &ExperimentRunner::started, this, [this](int total) {
    progress_->setRange(0, total);
    progress_->setValue(0);
    run_->setEnabled(false);
    cancel_->setEnabled(true);
  });
  connect(r, &ExperimentRunner::progress, this, [this](int done, int) { progress_->setValue(done); });
  connect(r, &ExperimentRunner::finished, this, &ExperimentsDock::showResult);
  s->registerPanelState(
      "experiments", [this] { return settings(); }, [this](const nlohmann::json& j) { restoreSettings(j); });
}

bool ExperimentsDock::start() {
  const SourceSpec& src = session_->source();
  const bool loop = mode_->currentIndex() == 0;
  const auto noise = numbers(noise_->text()), lambda = numbers(lambda_->text()),
             blur = numbers(blur_->text()), range = numbers(range_->text());
  QString bad;
  if (!noise) bad = tr("noise: expected comma-separated numbers, got '%1'").arg(noise_->text());
  if (!blur) bad = tr("blur: expected comma-separated numbers, got '%1'").arg(blur_->text());
  if (loop && !lambda) bad = tr("λ: expected comma-separated numbers, got '%1'").arg(lambda_->text());
  if (loop && (!range || range->size() != 4)) bad = tr("start range: expected x_m,y_m,z_m,yaw_deg");
  if (loop && src.kind != SourceSpec::Kind::Scene)
    bad = tr("open a simulated scene for a closed-loop experiment");
  if (!loop && src.kind != SourceSpec::Kind::Scene && src.kind != SourceSpec::Kind::Image)
    bad = tr("open an image or a scene for a grasp-search experiment");
  if (loop && blur && blur->size() != 1) bad = tr("blur: the closed loop takes one camera blur (px)");
  if (!bad.isEmpty()) {
    session_->log(LogLevel::Error, tr("experiment: %1").arg(bad));
    return false;
  }
  ExperimentRunner* r = session_->experiments();
  if (loop) {
    RobustnessOptions o;
    o.scene_path = src.path.toStdString();
    o.runs = runs_->value();
    o.noise_gray = *noise;
    o.lambdas_per_s = *lambda;
    o.range_x_m = (*range)[0], o.range_y_m = (*range)[1], o.range_z_m = (*range)[2],
    o.range_yaw_deg = (*range)[3];
    o.blur_sigma_px = blur->front();
    o.dof = dof_->currentText().toInt();
    o.seed = static_cast<std::uint64_t>(seed_->value());
    o.jobs = jobs_->value();
    return r->startClosedLoop(o);
  }
  SearchRobustnessOptions o;
  o.input_path = src.path.toStdString();
  o.runs = runs_->value();
  o.noise_gray = *noise;
  o.blur_px = *blur;
  o.seed = static_cast<std::uint64_t>(seed_->value());
  o.jobs = jobs_->value();
  return r->startSearch(o, session_->parameters());
}

void ExperimentsDock::showResult() {
  run_->setEnabled(true);
  cancel_->setEnabled(false);
  const ExperimentResult& r = session_->experiments()->last();
  const QStringList loop_head = {tr("noise"),
                                 tr("λ"),
                                 tr("runs"),
                                 tr("converged %"),
                                 tr("holds % of converged"),
                                 tr("frames median / p90"),
                                 tr("pixel err px"),
                                 tr("pose err mm / deg"),
                                 tr("stop reasons")};
  const QStringList search_head = {tr("noise"),
                                   tr("blur px"),
                                   tr("runs"),
                                   tr("stable grasp %"),
                                   QString(),
                                   tr("quality"),
                                   tr("shift px median / p90"),
                                   QString(),
                                   tr("statuses")};
  table_->setHorizontalHeaderLabels(r.search ? search_head : loop_head);
  std::vector<QStringList> rows;
  auto reasons = [](const std::map<std::string, int>& m) {
    QStringList l;
    for (const auto& [k, v] : m) l << QStringLiteral("%1 %2").arg(QString::fromStdString(k)).arg(v);
    return l.join(", ");
  };
  for (const RobustnessSetting& s : r.search ? std::vector<RobustnessSetting>{} : r.loop_table)
    rows.push_back({cell(s.noise_gray, 2), cell(s.lambda_per_s, 2), QString::number(s.runs),
                    cell(100 * s.convergence_rate, 1), cell(100 * s.success_rate, 1),
                    cell(s.frames_median, 0) + " / " + cell(s.frames_p90, 0),
                    cell(s.pixel_error_median_px, 2),
                    cell(1000 * s.position_error_median_m, 2) + " / " + cell(s.yaw_error_median_deg, 2),
                    reasons(sweepStatusCountsText(s.stop_reasons))});
  for (const SearchSetting& s : r.search ? r.search_table : std::vector<SearchSetting>{})
    rows.push_back({cell(s.noise_gray, 2), cell(s.blur_px, 2), QString::number(s.runs),
                    cell(100 * s.success_rate, 1), QString(), cell(s.quality_median, 3),
                    cell(s.shift_median_px, 2) + " / " + cell(s.shift_p90_px, 2), QString(),
                    reasons(s.statuses)});
  table_->setRowCount(static_cast<int>(rows.size()));
  for (int i = 0; i < static_cast<int>(rows.size()); ++i)
    for (int c = 0; c < 9; ++c) table_->setItem(i, c, new QTableWidgetItem(rows[i][c]));
  if (r.search)
    plots_->showSearch(r.search_table);
  else
    plots_->showClosedLoop(r.loop_table, r.loop_runs, r.start_x_m, r.start_y_m);
  const int n = static_cast<int>(r.search ? r.search_runs.size() : r.loop_runs.size());
  session_->log(
      r.cancelled ? LogLevel::Warning : LogLevel::Info,
      r.cancelled ? tr("experiment cancelled after %1 runs").arg(n) : tr("experiment done: %1 runs").arg(n));
}

bool ExperimentsDock::exportCsv(const QString& path) {
  try {
    writeFileAtomic(path.toStdString(), session_->experiments()->last().runsCsv());
  } catch (const std::exception& e) {
    session_->log(LogLevel::Error, QString::fromStdString(e.what()));
    return false;
  }
  session_->log(LogLevel::Info, tr("experiment runs written to %1").arg(path));
  return true;
}

bool ExperimentsDock::exportPlots(const QString& path) {
  if (!plots_->exportTo(path)) {
    session_->log(LogLevel::Error, tr("%1: cannot write the plots").arg(path));
    return false;
  }
  session_->log(LogLevel::Info, tr("experiment plots written to %1").arg(path));
  return true;
}

nlohmann::json ExperimentsDock::settings() const {
  return {{"mode", mode_->currentIndex() == 0 ? "closed_loop" : "search"},
          {"runs", runs_->value()},
          {"noise", noise_->text().toStdString()},
          {"lambda", lambda_->text().toStdString()},
          {"blur", blur_->text().toStdString()},
          {"start_range", range_->text().toStdString()},
          {"dof", dof_->currentText().toInt()},
          {"seed", seed_->value()},
          {"jobs", jobs_->value()}};
}

void ExperimentsDock::restoreSettings(const nlohmann::json& j) {
  if (!j.is_object()) return;
  auto text = [&](const char* k, QLineEdit* e) {
    if (j.contains(k) && j[k].is_string()) e->setText(QString::fromStdString(j[k].get<std::string>()));
  };
  auto integer = [&](const char* k, QSpinBox* s) {
    if (j.contains(k) && j[k].is_number_integer()) s->setValue(j[k].get<int>());
  };
  if (j.contains("mode") && j["mode"].is_string()) mode_->setCurrentIndex(j["mode"] == "search" ? 1 : 0);
  integer("runs", runs_);
  integer("seed", seed_);
  integer("jobs", jobs_);
  text("noise", noise_);
  text("lambda", lambda_);
  text("blur", blur_);
  text("start_range", range_);
  if (j.contains("dof") && j["dof"].is_number_integer()) dof_->setCurrentIndex(j["dof"] == 6 ? 1 : 0);
}

}  // namespace gw::app
