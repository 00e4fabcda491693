#include "benchmark_dock.hpp"
#include "dock_ids.hpp"

#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include "benchmark_runner.hpp"
#include "common/install_layout.hpp"
#include "grasp/gripper_profile.hpp"

namespace gw::app {

namespace {
constexpr int kColumns = 8;
QString yesNo(bool b) { return b ? QObject::tr("yes") : QObject::tr("no"); }
}  // namespace

BenchmarkDock::BenchmarkDock(QWidget* parent) : SessionDock(tr("Benchmark"), dock_id::kBenchmark, parent) {
  auto* w = new QWidget(this);
  auto* v = new QVBoxLayout(w);
  v->addWidget(buildForm());
  summary_ = new QLabel(tr("no benchmark run yet"), w);
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  v->addWidget(summary_);
  table_ = new QTableWidget(0, kColumns, w);
  table_->setHorizontalHeaderLabels({tr("view"), tr("top-1"), tr("top-k"), tr("IoU"), tr("angle err °"),
                                     tr("time ms"), tr("seg. IoU"), tr("status")});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setMinimumWidth(120);
  table_->setToolTip(tr("click a row: open that view with its ground-truth grasps"));
  v->addWidget(table_, 1);
  setWidget(w);
  connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) { openRow(row); });
  connect(table_, &QTableWidget::cellActivated, this, [this](int row, int) { openRow(row); });
}

QWidget* BenchmarkDock::buildForm() {
  auto* w = new QWidget(this);
  auto* form = new QFormLayout(w);
  form->setContentsMargins(0, 0, 0, 0);
  dataset_ = new QLineEdit(w);
  dataset_->setPlaceholderText(tr("Jacquard-format folder (*_RGB.png + *_grasps.txt)"));
  browse_ = new QPushButton(tr("Browse..."), w);
  auto* path = new QHBoxLayout;
  path->addWidget(dataset_, 1);
  path->addWidget(browse_);
  form->addRow(tr("Dataset:"), path);
  input_ = new QComboBox(w);
  input_->addItem(tr("RGB image"), "rgb");
  input_->addItem(tr("true mask"), "mask");
  top_k_ = new QSpinBox(w);
  top_k_->setRange(1, 100);
  top_k_->setValue(5);
  jobs_ = new QSpinBox(w);
  jobs_->setRange(1, 16);
  jobs_->setValue(2);
  auto* opts = new QHBoxLayout;
  opts->addWidget(input_);
  opts->addWidget(new QLabel(tr("top-k:"), w));
  opts->addWidget(top_k_);
  opts->addWidget(new QLabel(tr("threads:"), w));
  opts->addWidget(jobs_);
  opts->addStretch(1);
  form->addRow(tr("Input:"), opts);
  form->addRow(tr("Gripper:"), buildGripperRow(w));
  run_ = new QPushButton(tr("Run"), w);
  cancel_ = new QPushButton(tr("Cancel"), w);
  cancel_->setEnabled(false);
  progress_ = new QProgressBar(w);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  buttons->addWidget(progress_, 1);
  form->addRow(buttons);
  connect(run_, &QPushButton::clicked, this, [this] { start(); });
  connect(browse_, &QPushButton::clicked, this, [this] {
    const QString d = QFileDialog::getExistingDirectory(this, tr("Benchmark dataset"), dataset_->text());
    if (!d.isEmpty()) dataset_->setText(d);
  });
  return w;
}

QLayout* BenchmarkDock::buildGripperRow(QWidget* w) {
  gripper_ = new QComboBox(w);
  gripper_->setToolTip(
      tr("gripper profile (px) the run scores with, as grasp-cli eval --gripper; "
         "none = the grasp parameters' own gripper fields"));
  gripper_->addItem(tr("parameters (no profile)"), QString());
  const QDir dir(QString::fromStdString(gw::samplesDir()) + "/grippers");
  for (const QFileInfo& f : dir.entryInfoList({"*.json"}, QDir::Files, QDir::Name)) {
    try {  // only px profiles: an image has no scale for a mm one
      if (gw::loadGripperProfile(f.absoluteFilePath().toStdString()).unit == LengthUnit::Px)
        gripper_->addItem(f.fileName(), f.absoluteFilePath());
    } catch (const std::exception&) {
    }
  }
  gripper_browse_ = new QPushButton(tr("Profile..."), w);
  auto* row = new QHBoxLayout;
  row->addWidget(gripper_, 1);
  row->addWidget(gripper_browse_);
  connect(gripper_browse_, &QPushButton::clicked, this, [this] {
    const QString start = gripperProfile().isEmpty() ? QString::fromStdString(gw::samplesDir()) + "/grippers"
                                                     : gripperProfile();
    const QString f = QFileDialog::getOpenFileName(this, tr("Gripper profile (px)"), start,
                                                   tr("Gripper profiles (*.json)"));
    if (!f.isEmpty()) setGripperProfile(f);
  });
  return row;
}

QString BenchmarkDock::gripperProfile() const { return gripper_->currentData().toString(); }

void BenchmarkDock::setGripperProfile(const QString& path) {
  const QString p = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
  int i = gripper_->findData(p);
  if (i < 0) {
    gripper_->addItem(QFileInfo(p).fileName(), p);
    i = gripper_->count() - 1;
  }
  gripper_->setCurrentIndex(i);
}

void BenchmarkDock::setSession(Session* s) {
  session_ = s;
  BenchmarkRunner* r = s->benchmark();
  connect(cancel_, &QPushButton::clicked, r, &BenchmarkRunner::cancel);
  connect(r, &BenchmarkRunner::started, this, [this](int total) {
    progress_->setRange(0, total);
    progress_->setValue(0);
    run_->setEnabled(false);
    cancel_->setEnabled(true);
    summary_->setText(tr("running %1 views...").arg(total));
  });
  connect(r, &BenchmarkRunner::progress, this, [this](int done, int) { progress_->setValue(done); });
  connect(r, &BenchmarkRunner::finished, this, &BenchmarkDock::showResult);
  s->registerPanelState(
      dock_id::kBenchmark, [this] { return settings(); },
      [this](const nlohmann::json& j) { restoreSettings(j); });
}

bool BenchmarkDock::start() {
  EvaluationOptions o;
  const ParameterSet& p = session_->parameters();
  o.predictor.perception = PerceptionParams::fromParameters(p);
  o.predictor.grasp = GraspParams::fromParameters(p);
  o.predictor.input = input_->currentData().toString() == "mask" ? PredictorInput::Mask : PredictorInput::Rgb;
  o.top_k = top_k_->value();
  if (!gripperProfile().isEmpty()) {
    try {
      applyImageGripperProfile(gripperProfile().toStdString(), o.predictor.grasp);
    } catch (const std::exception& e) {
      session_->log(LogLevel::Error, QString::fromStdString(e.what()));
      return false;
    }
  }
  return session_->benchmark()->start(dataset_->text().trimmed(), o, jobs_->value());
}

bool BenchmarkDock::openRow(int row) {
  table_->selectRow(row);
  return session_->openBenchmarkView(row);
}

QStringList BenchmarkDock::rowCells(const ViewEvaluation& r) {
  const bool predicted = r.predictions > 0;
  return {QString::fromStdString(r.name),
          yesNo(r.success_top1),
          yesNo(r.success_topk),
          predicted ? QString::number(r.iou, 'f', 3) : QStringLiteral("—"),
          predicted ? QString::number(r.angle_error_deg, 'f', 1) : QStringLiteral("—"),
          QString::number(r.time_ms, 'f', 1),
          r.segmentation_iou >= 0 ? QString::number(r.segmentation_iou, 'f', 3) : QStringLiteral("—"),
          QString::fromStdString(r.status)};
}

QString BenchmarkDock::summaryText(const EvaluationSummary& s, int k) {
  QString t = tr("%1 views · top-1 %2/%1 (%3 %) · top-%4 %5/%1 (%6 %) · mean IoU %7")
                  .arg(s.views)
                  .arg(s.success_top1)
                  .arg(100 * s.rate_top1, 0, 'f', 1)
                  .arg(k)
                  .arg(s.success_topk)
                  .arg(100 * s.rate_topk, 0, 'f', 1)
                  .arg(s.mean_iou, 0, 'f', 3);
  if (s.mean_segmentation_iou >= 0)
    t += tr(" · segmentation IoU mean %1 min %2")
             .arg(s.mean_segmentation_iou, 0, 'f', 3)
             .arg(s.min_segmentation_iou, 0, 'f', 3);
  return t + tr(" · %1 without prediction · median %2 ms/view")
                 .arg(s.failed_views)
                 .arg(s.median_time_ms, 0, 'f', 1);
}

void BenchmarkDock::showResult() {
  run_->setEnabled(true);
  cancel_->setEnabled(false);
  const BenchmarkResult& r = session_->benchmark()->last();
  table_->clearSelection();
  table_->setRowCount(static_cast<int>(r.rows.size()));
  for (int i = 0; i < static_cast<int>(r.rows.size()); ++i) {
    const QStringList cells = rowCells(r.rows[static_cast<std::size_t>(i)]);
    for (int c = 0; c < kColumns; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c == 0 || c == kColumns - 1) item->setToolTip(QString::fromStdString(r.rows[i].message));
      table_->setItem(i, c, item);
    }
  }
  table_->resizeColumnsToContents();
  QString text = summaryText(r.summary, r.options.top_k);
  if (r.cancelled) text = tr("cancelled: ") + text;
  summary_->setText(text);
  session_->log(r.cancelled ? LogLevel::Warning : LogLevel::Info,
                tr("benchmark %1: %2").arg(r.dataset, text));
}

nlohmann::json BenchmarkDock::settings() const {
  return {{"dataset", dataset_->text().toStdString()},
          {"input", input_->currentData().toString().toStdString()},
          {"top_k", top_k_->value()},
          {"jobs", jobs_->value()},
          {"gripper", gripperProfile().toStdString()}};
}

void BenchmarkDock::restoreSettings(const nlohmann::json& j) {
  if (!j.is_object()) return;
  if (j.contains("dataset") && j["dataset"].is_string())
    dataset_->setText(QString::fromStdString(j["dataset"].get<std::string>()));
  if (j.contains("input") && j["input"].is_string()) input_->setCurrentIndex(j["input"] == "mask" ? 1 : 0);
  if (j.contains("top_k") && j["top_k"].is_number_integer()) top_k_->setValue(j["top_k"].get<int>());
  if (j.contains("jobs") && j["jobs"].is_number_integer()) jobs_->setValue(j["jobs"].get<int>());
  if (j.contains("gripper") && j["gripper"].is_string())
    setGripperProfile(QString::fromStdString(j["gripper"].get<std::string>()));
}

}  // namespace gw::app
