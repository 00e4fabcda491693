#include "docks.hpp"
#include "dock_ids.hpp"

#include <QAction>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "grasp/grasp.hpp"
#include "view_params.hpp"
#include "widgets/benchmark_overlays.hpp"
#include "widgets/curvature_plot.hpp"
#include "widgets/frame_overlays.hpp"
#include "widgets/grasp_table.hpp"
#include "widgets/histogram_plot.hpp"
#include "widgets/image_convert.hpp"
#include "widgets/image_panel.hpp"
#include "widgets/log_view.hpp"
#include "widgets/parameter_panel.hpp"
#include "widgets/servo_plots.hpp"
#include "widgets/tracking_view.hpp"

namespace gw::app {

SessionDock::SessionDock(const QString& title, const QString& object_name, QWidget* parent)
    : QDockWidget(title, parent) {
  setObjectName(object_name);
  setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetClosable |
              QDockWidget::DockWidgetFloatable);
  // isVisible() stays true for a tabified dock behind another tab; visibilityChanged tells.
  connect(this, &QDockWidget::visibilityChanged, this, [this](bool v) { tab_shown_ = v; });
}

void SessionDock::queueRefresh(std::function<void()> fn) {
  if (refresh_queued_) return;
  refresh_queued_ = true;
  QTimer::singleShot(0, this, [this, fn = std::move(fn)] {
    refresh_queued_ = false;
    fn();
  });
}

// ------------------------------------------------------------------ image

ImageDock::ImageDock(int side, QWidget* parent)
    : SessionDock(side == 0 ? tr("Left image") : tr("Right image"),
                  side == 0 ? dock_id::kLeftImage : dock_id::kRightImage, parent),
      side_(side),
      panel_(new widgets::ImagePanel(side == 0 ? tr("left") : tr("right"), this)) {
  setWidget(panel_);
  for (QAction* a : panel_->layersMenu()->actions())
    connect(a, &QAction::toggled, this, [this] { refresh(); });
  // A closed dock (or a background tab) is not rebuilt while playing; it catches up when shown.
  connect(this, &QDockWidget::visibilityChanged, this, [this](bool v) {
    if (v && stale_) queueRefresh([this] { refresh(); });
  });
}

void ImageDock::setSession(Session* s) {
  session_ = s;
  connect(s->playback(), &PlaybackController::frameChanged, this, [this] { refresh(); });
  connect(s, &Session::selectedGraspChanged, this, [this] { refresh(); });
  connect(s, &Session::benchmarkViewChanged, this, [this] { refresh(); });
  connect(s, &Session::highlightChanged, this, [this] { updateHighlight(); });
  connect(panel_->view(), &widgets::ImageView::clicked, this, [this](QPointF p) {
    const FramePtr f = session_->playback()->currentFrame();
    if (!f || side_ != 0) return;
    const auto [c, i] =
        widgets::nearestContourPoint(*f, side_, p, 12.0 / std::max(0.1, panel_->view()->zoom()));
    session_->setHighlightedPoint(c, i);
  });
  const QString key = side_ == 0 ? "left_image" : "right_image";
  s->registerPanelState(
      key, [this] { return panel_->saveState(); },
      [this](const nlohmann::json& j) { panel_->restoreState(j); });
}

void ImageDock::updateHighlight() {
  const FramePtr f = session_->playback()->currentFrame();
  if (!f || side_ != 0) return panel_->view()->setHighlight(std::nullopt);
  panel_->view()->setHighlight(
      widgets::contourPoint(*f, side_, session_->highlightContour(), session_->highlightIndex()));
}

void ImageDock::refresh() {
  // Hidden while the main window is shown: skip (a never-shown window, e.g. in tests, still updates).
  stale_ = !shownToUser() && window()->isVisible();
  if (stale_) return;
  const FramePtr f = session_ ? session_->playback()->currentFrame() : nullptr;
  widgets::ImageView* view = panel_->view();
  if (!f) {
    view->setImage({});
    view->setLayers({});
    panel_->setCaption({});
    return;
  }
  // A mono colour source is shown in colour, as it is perceived.
  const cv::Mat& img = side_ == 0 ? (f->left_colour.empty() ? f->left_gray : f->left_colour) : f->right_gray;
  view->setImage(widgets::toQImage(img));
  widgets::OverlayOptions opt;
  opt.side = side_;
  opt.selected_grasp = session_->selectedGraspIndex();
  const GraspParams grasp = viewParams<GraspParams>(f, session_->parameters());  // the frame's own
  opt.finger_width_px = grasp.finger_width_px;
  opt.cone_half_angle_deg = grasp.beta_deg;
  opt.visible = [view](const QString& id) { return view->layerVisible(id); };
  auto layers = widgets::buildOverlays(*f, opt);
  if (view->layerVisible("trajectory"))
    layers.push_back(widgets::trajectoryLayer(session_->playback()->history().frames(),
                                              session_->playback()->currentHistoryIndex(), side_));
  if (side_ == 0 && view->layerVisible("ground_truth") && session_->benchmarkViewShown())
    layers.push_back(
        widgets::groundTruthLayer(session_->benchmarkTruths(), session_->benchmarkPredictions(),
                                  session_->benchmark()->last().options.metric.predicted_width_ratio));
  view->setLayers(std::move(layers));
  const PerceptionResult& p = side_ == 0 ? f->left_perception : f->right_perception;
  if (img.empty()) {
    panel_->setCaption(side_ == 1 ? tr("mono source: no right image") : tr("no image"));
    view->setPlaceholderText(side_ == 1 ? tr("mono source: no right image") : tr("no image"));
  } else {
    QString cap = tr("threshold %1 (%2) · %3 object(s) · %4")
                      .arg(p.binarization.threshold)
                      .arg(QString::fromStdString(p.binarization.method))
                      .arg(p.objects.size())
                      .arg(QString::fromStdString(toString(p.status)));
    const ImageGrasp& g = f->grasp[static_cast<std::size_t>(side_)];
    if (!g.status.empty()) cap += tr(" · grasp: %1").arg(QString::fromStdString(g.status));
    if (f->target_ran && f->target.status != TargetStatus::NoGrasp)
      cap += tr(" · target: %1").arg(QString::fromLatin1(toString(f->target.status)));
    panel_->setCaption(cap);
  }
  updateHighlight();
}

// ------------------------------------------------------------------ plots

CurvatureDock::CurvatureDock(QWidget* parent)
    : SessionDock(tr("Curvature"), dock_id::kCurvature, parent), plot_(new widgets::CurvaturePlot(this)) {
  setWidget(plot_);
}

void CurvatureDock::setSession(Session* s) {
  session_ = s;
  auto refresh = [this] {
    const FramePtr f = session_->playback()->currentFrame();
    plot_->setFrame(f, viewParams<GraspParams>(f, session_->parameters()).alpha_deg,
                    session_->selectedGraspIndex());
  };
  connect(s->playback(), &PlaybackController::frameChanged, this, refresh);
  connect(s, &Session::selectedGraspChanged, this, refresh);
  connect(s, &Session::highlightChanged, plot_, &widgets::CurvaturePlot::setHighlight);
  connect(plot_, &widgets::CurvaturePlot::pointClicked, s, &Session::setHighlightedPoint);
  s->registerPanelState(
      "curvature", [this] { return plot_->saveState(); },
      [this](const nlohmann::json& j) { plot_->restoreState(j); });
}

HistogramDock::HistogramDock(QWidget* parent)
    : SessionDock(tr("Histogram"), dock_id::kHistogram, parent), plot_(new widgets::HistogramPlot(this)) {
  setWidget(plot_);
}

void HistogramDock::setSession(Session* s) {
  session_ = s;
  connect(s->playback(), &PlaybackController::frameChanged, plot_,
          [this](const FramePtr& f) { plot_->setFrame(f); });
  s->registerPanelState(
      "histogram", [this] { return plot_->saveState(); },
      [this](const nlohmann::json& j) { plot_->restoreState(j); });
}

GraspTableDock::GraspTableDock(QWidget* parent)
    : SessionDock(tr("Grasp candidates"), dock_id::kGraspTable, parent),
      table_(new widgets::GraspTable(this)) {
  setWidget(table_);
}

void GraspTableDock::setSession(Session* s) {
  session_ = s;
  connect(s->playback(), &PlaybackController::frameChanged, table_,
          [this](const FramePtr& f) { table_->setFrame(f, session_->selectedGraspIndex()); });
  connect(s, &Session::selectedGraspChanged, table_, &widgets::GraspTable::setSelectedGrasp);
  connect(table_, &widgets::GraspTable::graspSelected, s, &Session::setSelectedGraspIndex);
}

VelocityDock::VelocityDock(QWidget* parent)
    : SessionDock(tr("Velocity screw and error"), dock_id::kVelocity, parent),
      plot_(new widgets::VelocityPlot(this)) {
  setWidget(plot_);
}

void VelocityDock::setSession(Session* s) {
  session_ = s;
  connect(s->playback(), &PlaybackController::frameChanged, this, [this] {
    if (shownToUser())
      plot_->setHistory(session_->playback()->history().frames(),
                        session_->playback()->currentHistoryIndex());
  });
  // Not refreshed behind another tab: catch up when its tab is selected.
  connect(this, &QDockWidget::visibilityChanged, this, [this](bool v) {
    if (v)
      queueRefresh([this] {
        if (shownToUser())
          plot_->setHistory(session_->playback()->history().frames(),
                            session_->playback()->currentHistoryIndex());
      });
  });
}

TrajectoryDock::TrajectoryDock(QWidget* parent)
    : SessionDock(tr("Grasp-point trajectories"), dock_id::kTrajectories, parent),
      plot_(new widgets::TrajectoryPlot(this)) {
  setWidget(plot_);
}

void TrajectoryDock::setSession(Session* s) {
  session_ = s;
  auto refresh = [this] {
    queueRefresh([this] {
      if (shownToUser())
        plot_->setHistory(session_->playback()->history().frames(),
                          session_->playback()->currentHistoryIndex());
    });
  };
  connect(s->playback(), &PlaybackController::frameChanged, this, refresh);
  connect(s->playback(), &PlaybackController::historyChanged, this, refresh);
  connect(this, &QDockWidget::visibilityChanged, this, refresh);
}

// ------------------------------------------------------------------ tracking

TrackingDock::TrackingDock(QWidget* parent) : SessionDock(tr("Tracking"), dock_id::kTracking, parent) {
  auto* w = new QWidget(this);
  auto* layout = new QVBoxLayout(w);
  layout->setContentsMargins(2, 2, 2, 2);
  summary_ = new QLabel(w);
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(summary_);
  auto* split = new QSplitter(Qt::Vertical, w);
  view_ = new widgets::TrackingView(split);
  table_ = new QTableWidget(0, 6, split);
  table_->setHorizontalHeaderLabels(
      {tr("frame"), tr("search"), tr("left grasp"), tr("window"), tr("right grasp"), tr("control")});
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(18);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setToolTip(tr("Tracking status per kept frame; double click to show that frame"));
  split->addWidget(view_);
  split->addWidget(table_);
  split->setStretchFactor(0, 2);
  split->setStretchFactor(1, 3);
  layout->addWidget(split, 1);
  setWidget(w);
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
    if (session_) session_->playback()->jumpToHistoryIndex(row);
  });
}

void TrackingDock::setSession(Session* s) {
  session_ = s;
  auto queue = [this] {
    queueRefresh([this] {
      if (shownToUser()) refresh();
    });
  };
  connect(s->playback(), &PlaybackController::frameChanged, this, queue);
  connect(s->playback(), &PlaybackController::historyChanged, this, queue);
  connect(this, &QDockWidget::visibilityChanged, this, [queue](bool v) {
    if (v) queue();
  });
}

void TrackingDock::refresh() {
  const auto& h = session_->playback()->history().frames();
  const int n = static_cast<int>(h.size());
  const int first_new = std::min(table_->rowCount(), n);
  // Rows are history entries; rebuild only when the history was trimmed or replaced.
  const bool rebuild =
      table_->rowCount() > n ||
      (first_new > 0 && table_->item(0, 0) && table_->item(0, 0)->text().toInt() != h.front()->frame_index);
  if (rebuild) table_->setRowCount(0);
  const int start = rebuild ? 0 : std::max(0, first_new - 1);  // the last row may have been reprocessed
  table_->setRowCount(n);
  for (int i = start; i < n; ++i) {
    const FrameResult& f = *h[static_cast<std::size_t>(i)];
    QString window = tr("-");
    if (f.left_tracking) {
      const TrackingResult& t = *f.left_tracking;
      window = t.window_entry_id >= 0 ? tr("#%1 of %2").arg(t.window_entry_id).arg(t.window.size())
                                      : tr("%1 entries").arg(t.window.size());
      if (!t.translation.diagnostics.method.empty())
        window += QStringLiteral(" · ") + QString::fromStdString(t.translation.diagnostics.method);
    }
    const QString cells[6] = {
        QString::number(f.frame_index),
        f.search_ran ? tr("ran") : tr("-"),
        QString::fromStdString(f.grasp[0].valid ? f.grasp[0].status : "none: " + f.grasp[0].status),
        window,
        QString::fromStdString(f.grasp[1].valid ? f.grasp[1].status : "none: " + f.grasp[1].status),
        f.control_ran ? QString::fromStdString(f.control.reason_text) : tr("-")};
    for (int c = 0; c < 6; ++c) {
      auto* item = table_->item(i, c);
      if (!item) table_->setItem(i, c, item = new QTableWidgetItem);
      item->setText(cells[c]);
      const int g = c == 2 ? 0 : c == 4 ? 1 : -1;
      item->setForeground(g >= 0 && !f.grasp[static_cast<std::size_t>(g)].valid ? QColor(190, 0, 0)
                                                                                : QColor(0, 0, 0));
    }
  }
  const int cur = session_->playback()->currentHistoryIndex();
  if (cur >= 0 && cur < n) {
    table_->selectRow(cur);
    table_->scrollToItem(table_->item(cur, 0));
    const FrameResult& f = *h[static_cast<std::size_t>(cur)];
    summary_->setText(
        tr("<b>frame %1</b> · left: %2 · right: %3%4")
            .arg(f.frame_index)
            .arg(QString::fromStdString(f.grasp[0].status.empty() ? "-" : f.grasp[0].status).toHtmlEscaped())
            .arg(QString::fromStdString(f.grasp[1].status.empty() ? "-" : f.grasp[1].status).toHtmlEscaped())
            .arg(f.search_ran ? tr(" · grasp search ran this frame") : QString()));
    view_->setFrame(&f);
  } else {
    summary_->setText(tr("no frame"));
    view_->setFrame(nullptr);
  }
}

// ------------------------------------------------------------------ parameters / log

ParameterDock::ParameterDock(QWidget* parent)
    : SessionDock(tr("Parameters"), dock_id::kParameters, parent), panel_(new widgets::ParameterPanel(this)) {
  setWidget(panel_);
}

void ParameterDock::setSession(Session* s) {
  session_ = s;
  panel_->setParameters(s->parameters());
  connect(s, &Session::parametersChanged, panel_, [this] { panel_->setValues(session_->parameters()); });
  connect(panel_, &widgets::ParameterPanel::valueEdited, s,
          [s](const QString& n, const ParamValue& v) { s->editParameter(n, v); });
  connect(panel_, &widgets::ParameterPanel::resetRequested, s,
          [s](const QString& n) { s->resetParameter(n); });
  connect(panel_, &widgets::ParameterPanel::resetAllRequested, s, &Session::resetAllParameters);
}

LogDock::LogDock(QWidget* parent)
    : SessionDock(tr("Log"), dock_id::kLog, parent), view_(new widgets::LogView(this)) {
  setWidget(view_);
}

void LogDock::setSession(Session* s) {
  session_ = s;
  connect(s, &Session::logMessage, view_, &widgets::LogView::append);
}

}  // namespace gw::app
