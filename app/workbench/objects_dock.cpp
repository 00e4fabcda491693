#include "objects_dock.hpp"
#include "dock_ids.hpp"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include "execution/execution.hpp"

namespace gw::app {

namespace {
constexpr int kColumns = 11;
QString point(cv::Point2d p) { return QStringLiteral("(%1, %2)").arg(p.x, 0, 'f', 1).arg(p.y, 0, 'f', 1); }
}  // namespace

ObjectsDock::ObjectsDock(QWidget* parent) : SessionDock(tr("Objects"), dock_id::kObjects, parent) {
  auto* w = new QWidget(this);
  auto* v = new QVBoxLayout(w);
  summary_ = new QLabel(tr("no frame"), w);
  summary_->setWordWrap(true);
  v->addWidget(summary_);
  table_ = new QTableWidget(0, kColumns, w);
  table_->setHorizontalHeaderLabels({tr("object"), tr("selected"), tr("image border"), tr("eligible"),
                                     tr("area px²"), tr("centroid px"), tr("p1 px"), tr("p2 px"),
                                     tr("opening px"), tr("quality"), tr("grasp status")});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setToolTip(
      tr("every object the segmentation found, each with its first-ranked grasp; "
         "★ = the selected object, \"cut\" = its outline touches the image border"));
  v->addWidget(table_, 1);
  setWidget(w);
}

void ObjectsDock::setSession(Session* s) {
  session_ = s;
  auto onFrame = [this] {
    if (shownToUser())
      queueRefresh([this] { refresh(); });
    else
      stale_ = true;
  };
  connect(s->playback(), &PlaybackController::frameChanged, this, onFrame);
  connect(this, &QDockWidget::visibilityChanged, this, [this](bool visible) {
    if (visible && stale_) queueRefresh([this] { refresh(); });
  });
  s->registerPanelState(
      "objects", [this] { return settings(); }, [this](const nlohmann::json& j) { restoreSettings(j); });
}

void ObjectsDock::refresh() {
  stale_ = false;
  const FramePtr f = session_ ? session_->playback()->currentFrame() : nullptr;
  if (f && f == shown_) return;
  shown_ = f;
  rows_.clear();
  if (f) {
    const ParameterSet& p = session_->parameters();
    try {
      rows_ = graspEveryObject(f->left_perception, f->left_search, GraspParams::fromParameters(p),
                               ExecutionParams::fromParameters(p), RobustRankingParams::fromParameters(p));
    } catch (const std::exception& e) {
      session_->log(LogLevel::Error, tr("objects: %1").arg(QString::fromStdString(e.what())));
    }
  }
  fill();
}

QStringList ObjectsDock::rowCells(const ObjectGrasp& r) {
  const QString none = QStringLiteral("—");
  const bool g = r.has_grasp;
  return {QString::number(r.index),
          r.selected ? QStringLiteral("★") : QString(),
          r.touches_border ? tr("cut") : tr("whole"),
          r.eligible ? tr("yes") : tr("no"),
          QString::number(r.area_px2, 'f', 0),
          point(r.centroid_px),
          g ? point(r.grasp.p1_px) : none,
          g ? point(r.grasp.p2_px) : none,
          g ? QString::number(r.grasp.eval.opening_px, 'f', 1) : none,
          g ? QString::number(r.grasp.eval.quality, 'f', 3) : none,
          QString::fromUtf8(enumName(r.status))};
}

void ObjectsDock::fill() {
  table_->setRowCount(static_cast<int>(rows_.size()));
  int cut = 0, with_grasp = 0;
  for (int i = 0; i < static_cast<int>(rows_.size()); ++i) {
    const ObjectGrasp& r = rows_[static_cast<std::size_t>(i)];
    cut += r.touches_border;
    with_grasp += r.has_grasp;
    const QStringList cells = rowCells(r);
    for (int c = 0; c < kColumns; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c == kColumns - 1) item->setToolTip(QString::fromStdString(r.message));
      if (r.selected) {
        QFont bold = item->font();
        bold.setBold(true);
        item->setFont(bold);
      }
      if (!r.eligible) item->setForeground(table_->palette().color(QPalette::Disabled, QPalette::Text));
      table_->setItem(i, c, item);
    }
  }
  table_->resizeColumnsToContents();
  if (!shown_) {
    summary_->setText(tr("no frame"));
    return;
  }
  summary_->setText(tr("%1 objects · %2 cut by the image border · %3 with a grasp")
                        .arg(rows_.size())
                        .arg(cut)
                        .arg(with_grasp));
}

nlohmann::json ObjectsDock::settings() const {
  return {{"header", table_->horizontalHeader()->saveState().toBase64().toStdString()}};
}

void ObjectsDock::restoreSettings(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("header") || !j["header"].is_string()) return;
  table_->horizontalHeader()->restoreState(
      QByteArray::fromBase64(QByteArray::fromStdString(j["header"].get<std::string>())));
}

}  // namespace gw::app
