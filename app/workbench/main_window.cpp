#include "main_window.hpp"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDragEnterEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <fstream>

#include "common/file_io.hpp"
#include "docks.hpp"
#include "landmark_wizard.hpp"
#include "session_file.hpp"
#include "widgets/grasp_table.hpp"
#include "widgets/image_panel.hpp"

// The resources live in a static library: reference them so the linker keeps them.
static void initWorkbenchResources() { Q_INIT_RESOURCE(resources); }

namespace gw::app {

using widgets::LogLevel;

MainWindow::MainWindow(Session* session, QWidget* parent) : QMainWindow(parent), session_(session) {
  setWindowTitle("Grasp Workbench");
  initWorkbenchResources();
  setWindowIcon(QIcon(":/gw/icons/app.png"));
  setAcceptDrops(true);
  setDockNestingEnabled(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks | QMainWindow::AllowTabbedDocks);
  resize(1600, 1000);
  buildDocks();
  buildActions();
  buildStatusBar();
  default_state_ = saveState();
  connect(session_, &Session::frameChanged, this, &MainWindow::onFrame);
  connect(session_, &Session::sourceChanged, this, &MainWindow::updateTitle);
  connect(session_, &Session::logMessage, this, [this](LogLevel l, const QString& m) {
    if (l == LogLevel::Error) statusBar()->showMessage(m, 8000);
  });
  session_->registerPanelState(
      "layout",
      [this] {
        return nlohmann::json{{"state", saveState().toBase64().toStdString()},
                              {"geometry", saveGeometry().toBase64().toStdString()}};
      },
      [this](const nlohmann::json& j) {
        if (!j.is_object()) return;
        if (j.contains("geometry") && j["geometry"].is_string())
          restoreGeometry(
              QByteArray::fromBase64(QByteArray::fromStdString(j["geometry"].get<std::string>())));
        if (j.contains("state") && j["state"].is_string())
          restoreState(QByteArray::fromBase64(QByteArray::fromStdString(j["state"].get<std::string>())));
      });
  QSettings settings;
  if (settings.contains("layout/state")) {
    restoreGeometry(settings.value("layout/geometry").toByteArray());
    restored_layout_ = restoreState(settings.value("layout/state").toByteArray());
  }
  updateTitle();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildDocks() {
  left_ = new ImageDock(0, this);
  right_ = new ImageDock(1, this);
  curvature_ = new CurvatureDock(this);
  histogram_ = new HistogramDock(this);
  grasps_ = new GraspTableDock(this);
  velocity_ = new VelocityDock(this);
  trajectory_ = new TrajectoryDock(this);
  tracking_ = new TrackingDock(this);
  params_ = new ParameterDock(this);
  log_ = new LogDock(this);
  for (SessionDock* d : std::initializer_list<SessionDock*>{left_, right_, curvature_, histogram_, grasps_,
                                                            velocity_, trajectory_, tracking_, params_, log_})
    d->setSession(session_);

  // Default layout: parameters on the left; the two images on top; plots and
  // tables below, tabbed in three groups.
  auto* central = new QWidget(this);
  central->setMaximumSize(0, 0);
  setCentralWidget(central);
  addDockWidget(Qt::LeftDockWidgetArea, params_);
  addDockWidget(Qt::RightDockWidgetArea, left_);
  splitDockWidget(left_, right_, Qt::Horizontal);
  splitDockWidget(left_, curvature_, Qt::Vertical);
  splitDockWidget(right_, grasps_, Qt::Vertical);
  splitDockWidget(curvature_, histogram_, Qt::Horizontal);
  tabifyDockWidget(grasps_, velocity_);
  tabifyDockWidget(velocity_, trajectory_);
  tabifyDockWidget(histogram_, tracking_);
  tabifyDockWidget(tracking_, log_);
  grasps_->raise();
  histogram_->raise();
  resizeDocks({params_, left_}, {330, 1270}, Qt::Horizontal);
  resizeDocks({left_, curvature_}, {560, 340}, Qt::Vertical);
  resizeDocks({left_, right_}, {630, 630}, Qt::Horizontal);
  resizeDocks({curvature_, histogram_}, {700, 400}, Qt::Horizontal);
}

void MainWindow::buildActions() {
  // ---------------------------------------------------------------- File
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open image, video or scene..."), QKeySequence::Open, this, [this] {
    const QString p = QFileDialog::getOpenFileName(
        this, tr("Open"), QString(),
        tr("Images, videos, scenes, sessions (*.png *.jpg *.jpeg *.bmp *.pgm *.ppm *.tif *.tiff "
           "*.avi *.mp4 *.mkv *.mov *.json *.gwsession);;All files (*)"));
    if (!p.isEmpty()) openPath(p);
  });
  file->addAction(tr("Open sequence &folder..."), this, [this] {
    const QString p =
        QFileDialog::getExistingDirectory(this, tr("Open a stereo or mono image sequence folder"));
    if (!p.isEmpty()) openPath(p);
  });
  file->addAction(tr("Open simulated &scene..."), this, [this] {
    const QString p = QFileDialog::getOpenFileName(
        this, tr("Open scene"), QString(GW_SAMPLES_DIR) + "/scenes", tr("Scenes (*.json)"));
    if (!p.isEmpty()) openPath(p);
  });
  file->addAction(tr("Open &camera..."), this, [this] {
    bool ok = false;
    const int idx = QInputDialog::getInt(this, tr("Open camera"), tr("Camera index:"), 0, 0, 16, 1, &ok);
    if (ok) openPath(QStringLiteral("camera:%1").arg(idx));
  });
  recent_menu_ = file->addMenu(tr("&Recent"));
  updateRecentMenu();
  file->addSeparator();
  file->addAction(tr("Open sessio&n..."), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O), this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Open session"), QString(),
                                                   tr("Sessions (*.gwsession *.json)"));
    if (!p.isEmpty()) loadSession(p);
  });
  file->addAction(tr("&Save session"), QKeySequence::Save, this, [this] {
    QString p = session_path_;
    if (p.isEmpty())
      p = QFileDialog::getSaveFileName(this, tr("Save session"), "session.gwsession",
                                       tr("Sessions (*.gwsession)"));
    if (!p.isEmpty()) saveSession(p);
  });
  file->addAction(tr("Save session &as..."), QKeySequence::SaveAs, this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Save session"), "session.gwsession",
                                                   tr("Sessions (*.gwsession)"));
    if (!p.isEmpty()) saveSession(p);
  });
  file->addSeparator();
  file->addAction(tr("&Load parameters..."), this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Load parameters"), QString(GW_SAMPLES_DIR),
                                                   tr("Parameters (*.json)"));
    if (!p.isEmpty()) session_->loadParameterFile(p);
  });
  file->addAction(tr("Save &parameters..."), this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Save parameters"), "parameters.json",
                                                   tr("Parameters (*.json)"));
    if (!p.isEmpty()) session_->saveParameterFile(p);
  });
  file->addAction(tr("Load &calibration..."), this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Load stereo calibration"), QString(),
                                                   tr("Calibration (*.json)"));
    if (!p.isEmpty()) session_->loadCalibration(p);
  });
  file->addSeparator();
  QMenu* exp = file->addMenu(tr("&Export"));
  for (int side = 0; side < 2; ++side)
    exp->addAction(
        side == 0 ? tr("Left image with overlays (PNG)...") : tr("Right image with overlays (PNG)..."), this,
        [this, side] {
          const QString p = QFileDialog::getSaveFileName(this, tr("Export image"),
                                                         side == 0 ? "left.png" : "right.png", "PNG (*.png)");
          if (!p.isEmpty() && !imageDock(side)->panel()->exportPng(p))
            session_->log(LogLevel::Error, tr("cannot write %1").arg(p));
        });
  exp->addAction(tr("Per-frame results (CSV)..."), this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Export frames"), "frames.csv", "CSV (*.csv)");
    if (!p.isEmpty()) exportFramesCsv(p);
  });
  exp->addAction(tr("Grasp candidates of this frame (CSV)..."), this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Export grasps"), "grasps.csv", "CSV (*.csv)");
    if (p.isEmpty()) return;
    try {
      writeFileAtomic(p.toStdString(), grasps_->table()->toCsv().toStdString());
    } catch (const std::exception& e) {
      session_->log(LogLevel::Error, QString::fromStdString(e.what()));
    }
  });
  exp->addAction(tr("Plots: right-click a plot for PNG / PDF"))->setEnabled(false);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  // ---------------------------------------------------------------- Edit
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = session_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = session_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  edit->addAction(tr("Reset &all parameters"), session_, &Session::resetAllParameters);
  edit->addAction(tr("Re-run current frame"), QKeySequence(Qt::Key_F5), session_, &Session::reprocess);

  // ---------------------------------------------------------------- View
  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
  view->addSeparator();
  view->addAction(tr("Reset &layout"), this, &MainWindow::resetLayout);

  // ---------------------------------------------------------------- Playback
  QMenu* play = menuBar()->addMenu(tr("&Playback"));
  QToolBar* bar = addToolBar(tr("Playback"));
  bar->setObjectName("playbackToolbar");
  play_action_ = play->addAction(tr("&Run"), QKeySequence(Qt::Key_Space), session_, &Session::togglePlay);
  play_action_->setCheckable(true);
  connect(session_, &Session::playingChanged, play_action_, [this](bool on) {
    play_action_->setChecked(on);
    play_action_->setText(on ? tr("Pause") : tr("Run"));
  });
  QAction* back = play->addAction(tr("Step &back"), QKeySequence(Qt::Key_Left), session_, &Session::stepBack);
  QAction* fwd =
      play->addAction(tr("Step &forward"), QKeySequence(Qt::Key_Right), session_, &Session::stepForward);
  QAction* restart = play->addAction(tr("Re&start"), QKeySequence(Qt::Key_Home), session_, &Session::restart);
  play->addAction(tr("&Jump to frame..."), QKeySequence(Qt::CTRL | Qt::Key_G), this, [this] {
    bool ok = false;
    const int n = QInputDialog::getInt(this, tr("Jump to frame"), tr("Frame:"), frame_box_->value(), 0,
                                       1000000, 1, &ok);
    if (ok) session_->jumpToFrame(n);
  });
  play->addAction(tr("Run &batch..."), QKeySequence(Qt::CTRL | Qt::Key_B), this, [this] {
    bool ok = false;
    const int n = QInputDialog::getInt(
        this, tr("Batch run"), tr("Frames to process as fast as possible (0 = to the end of the source):"),
        100, 0, 1000000, 10, &ok);
    if (ok) session_->runBatch(n);
  });
  QAction* loop = play->addAction(tr("&Loop"));
  loop->setCheckable(true);
  connect(loop, &QAction::toggled, session_, &Session::setLoop);
  QAction* cancel =
      play->addAction(tr("&Cancel long work"), QKeySequence(Qt::Key_Escape), session_, &Session::cancelWork);
  Q_UNUSED(cancel);
  bar->addAction(restart);
  bar->addAction(back);
  bar->addAction(play_action_);
  bar->addAction(fwd);
  bar->addAction(loop);
  bar->addSeparator();
  bar->addWidget(new QLabel(tr(" frame "), bar));
  frame_box_ = new QSpinBox(bar);
  frame_box_->setRange(0, 1000000);
  frame_box_->setKeyboardTracking(false);
  frame_box_->setToolTip(tr("Jump to a frame (kept frames show exactly what was computed then)"));
  bar->addWidget(frame_box_);
  connect(frame_box_, &QSpinBox::valueChanged, session_, [this](int v) {
    const FramePtr f = session_->currentFrame();
    if (!f || f->frame_index != v) session_->jumpToFrame(v);
  });
  frame_slider_ = new QSlider(Qt::Horizontal, bar);
  frame_slider_->setMinimumWidth(240);
  frame_slider_->setToolTip(tr("History of processed frames"));
  bar->addWidget(frame_slider_);
  connect(frame_slider_, &QSlider::valueChanged, session_, &Session::jumpToHistoryIndex);
  connect(session_, &Session::historyChanged, this, [this] {
    QSignalBlocker b(frame_slider_);
    frame_slider_->setRange(0, std::max(0, session_->historySize() - 1));
  });
  bar->addSeparator();
  bar->addWidget(new QLabel(tr(" speed "), bar));
  auto* speed = new QComboBox(bar);
  for (double s : {0.25, 0.5, 1.0, 2.0, 4.0}) speed->addItem(QStringLiteral("%1x").arg(s), s);
  speed->setCurrentIndex(2);
  connect(speed, &QComboBox::activated, session_,
          [this, speed](int i) { session_->setSpeed(speed->itemData(i).toDouble()); });
  bar->addWidget(speed);
  bar->addWidget(new QLabel(tr(" fps "), bar));
  auto* fps = new QSpinBox(bar);
  fps->setRange(1, 120);
  fps->setValue(static_cast<int>(session_->fps()));
  connect(fps, &QSpinBox::valueChanged, session_, [this](int v) { session_->setFps(v); });
  bar->addWidget(fps);
  bar->addSeparator();
  bar->addAction(undo);
  bar->addAction(redo);

  // ---------------------------------------------------------------- Help
  // ---------------------------------------------------------------- Tools
  QMenu* tools = menuBar()->addMenu(tr("&Tools"));
  tools->addAction(tr("&Landmark calibration wizard..."), QKeySequence(Qt::CTRL | Qt::Key_L), this, [this] {
    LandmarkWizard wizard(session_, this);
    wizard.exec();
  });
  tools->addAction(tr("Use the &default landmark"), this,
                   [this] { session_->editLandmark(nlohmann::json(), tr("Default landmark")); });

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Grasp Workbench"), this, [this] {
    QMessageBox::about(
        this, tr("About Grasp Workbench"),
        tr("<h3>Grasp Workbench %1</h3>"
           "<p>Vision-guided grasping of planar objects with a two-finger gripper and an "
           "eye-in-hand stereo head, after R. Recatal&aacute; (2003), <i>Visual determination, tracking "
           "and execution of 2D grasps using a behavior-inspired approach</i>.</p>"
           "<p>Qt %2 &middot; QCustomPlot &middot; OpenCV &middot; Eigen</p>")
            .arg(QApplication::applicationVersion(), QString::fromLatin1(qVersion())));
  });
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::buildStatusBar() {
  frame_label_ = new QLabel(tr("no frame"), this);
  timing_label_ = new QLabel(this);
  tracking_label_ = new QLabel(this);
  progress_ = new QProgressBar(this);
  progress_->setMaximumWidth(180);
  progress_->setVisible(false);
  cancel_ = new QToolButton(this);
  cancel_->setText(tr("Cancel"));
  cancel_->setVisible(false);
  connect(cancel_, &QToolButton::clicked, session_, &Session::cancelWork);
  statusBar()->addPermanentWidget(tracking_label_);
  statusBar()->addPermanentWidget(timing_label_);
  statusBar()->addPermanentWidget(frame_label_);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);
  connect(session_, &Session::progress, this, [this](int done, int total) {
    progress_->setVisible(total != 0);
    cancel_->setVisible(total != 0);
    if (total > 0) {
      progress_->setRange(0, total);
      progress_->setValue(done);
      progress_->setFormat(tr("frame %v / %m"));
    } else if (total < 0) {  // unknown length: a busy bar
      progress_->setRange(0, 0);
      progress_->setFormat(tr("%1 frames").arg(done));
    }
  });
}

void MainWindow::onFrame(const FramePtr& f) {
  if (!f) {
    frame_label_->setText(tr("no frame"));
    timing_label_->clear();
    tracking_label_->clear();
    return;
  }
  {
    QSignalBlocker b1(frame_box_), b2(frame_slider_);
    frame_box_->setValue(f->frame_index);
    frame_slider_->setValue(session_->currentHistoryIndex());
  }
  const int total = session_->sourceFrameCount();
  frame_label_->setText(
      tr("frame %1%2 · %3 kept%4")
          .arg(f->frame_index)
          .arg(total > 0 ? QStringLiteral(" / %1").arg(total) : QString())
          .arg(session_->historySize())
          .arg(f->reprocessed ? tr(" · re-run") : QString()) +
      (session_->currentFrameStale() ? tr(" · earlier parameters (F5 re-runs)") : QString()));
  const StageTimings& t = f->timings;
  timing_label_->setText(tr("source %1 · perception %2 + %3 · grasp %4 · control %5 · total %6 ms")
                             .arg(t.source_ms, 0, 'f', 1)
                             .arg(t.perception_left_ms, 0, 'f', 1)
                             .arg(t.perception_right_ms, 0, 'f', 1)
                             .arg(t.tracking_ms, 0, 'f', 1)
                             .arg(t.control_ms, 0, 'f', 1)
                             .arg(t.total_ms, 0, 'f', 1));
  const ImageGrasp& g = f->grasp[0];
  QString track = g.status.empty() ? tr("no grasp") : QString::fromStdString(g.status);
  if (f->control_ran) track += QStringLiteral(" · ") + QString::fromStdString(f->control.reason_text);
  const bool warn = f->control_ran && !f->control.dof_warning.empty();  // 6 d.o.f. on a 4-d.o.f. translation
  if (warn) track += tr(" · WARNING: %1").arg(QString::fromStdString(f->control.dof_warning));
  tracking_label_->setText(track);
  tracking_label_->setStyleSheet(g.valid && !warn ? QString() : QStringLiteral("color: #b00000"));
}

QString MainWindow::statusText() const {
  return frame_label_->text() + " | " + timing_label_->text() + " | " + tracking_label_->text();
}

void MainWindow::updateTitle() {
  const QString src = session_->sourceDescription();
  setWindowTitle(src.isEmpty() ? QStringLiteral("Grasp Workbench")
                               : QStringLiteral("%1 — Grasp Workbench").arg(src));
}

void MainWindow::resetLayout() {
  for (QDockWidget* d : findChildren<QDockWidget*>()) d->show();
  restoreState(default_state_);
}

// ------------------------------------------------------------------ files

namespace {
bool isSessionFile(const QString& path) {
  if (path.endsWith(".gwsession", Qt::CaseInsensitive)) return true;
  if (!path.endsWith(".json", Qt::CaseInsensitive)) return false;
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return false;
  return f.read(4096).contains("grasp-workbench-session");
}
}  // namespace

void MainWindow::openPath(const QString& path) {
  if (isSessionFile(path)) {
    loadSession(path);
    return;
  }
  const SourceSpec spec = SourceSpec::guess(path);
  const bool live = spec.kind == SourceSpec::Kind::Camera || spec.kind == SourceSpec::Kind::Remote;
  if (!live && !QFileInfo::exists(path)) {
    session_->log(LogLevel::Error, tr("%1: no such file or folder").arg(path));
    return;
  }
  session_->openSource(spec);
  addRecent(path);
}

bool MainWindow::saveSession(const QString& path) {
  try {
    saveSessionFile(*session_, path);
  } catch (const std::exception& e) {
    session_->log(LogLevel::Error, QString::fromStdString(e.what()));
    return false;
  }
  session_path_ = path;
  session_->log(LogLevel::Info, tr("session saved to %1").arg(path));
  addRecent(path);
  return true;
}

bool MainWindow::loadSession(const QString& path) {
  nlohmann::json j;
  try {
    j = readSessionFile(*session_, path);
  } catch (const std::exception& e) {
    session_->log(LogLevel::Error,
                  tr("session refused, current state kept: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  applySession(*session_, j);
  session_path_ = path;
  session_->log(LogLevel::Info, tr("session loaded from %1").arg(path));
  addRecent(path);
  return true;
}

bool MainWindow::exportFramesCsv(const QString& path) {
  std::string out =
      "frame,time_s,reprocessed,threshold_left,objects_left,status_left,threshold_right,objects_right,grasps,"
      "stable,"
      "selected_quality,left_grasp_valid,p1_u,p1_v,p2_u,p2_v,right_grasp_valid,control_ran,error_norm,pixel_"
      "error_px,"
      "vx,vy,vz,wx,wy,wz,total_ms\n";
  for (const FramePtr& f : session_->history()) {
    int stable = 0;
    for (const Grasp& g : f->left_search.grasps) stable += g.eval.stable();
    const Grasp* sel = f->left_search.selectedGrasp();
    const auto& v = f->control.velocity;
    char line[1024];
    std::snprintf(line, sizeof line,
                  "%d,%.4f,%d,%d,%zu,%s,%d,%zu,%zu,%d,%s,%d,%.2f,%.2f,%.2f,%.2f,%d,%d,%.6g,%.3f,%.6g,%.6g,%."
                  "6g,%.6g,%.6g,%.6g,%.3f\n",
                  f->frame_index, f->time_s, f->reprocessed ? 1 : 0,
                  f->left_perception.binarization.threshold, f->left_perception.objects.size(),
                  toString(f->left_perception.status).c_str(), f->right_perception.binarization.threshold,
                  f->right_perception.objects.size(), f->left_search.grasps.size(), stable,
                  sel ? std::to_string(sel->eval.quality).c_str() : "", f->grasp[0].valid ? 1 : 0,
                  f->grasp[0].p1_px.x, f->grasp[0].p1_px.y, f->grasp[0].p2_px.x, f->grasp[0].p2_px.y,
                  f->grasp[1].valid ? 1 : 0, f->control_ran ? 1 : 0, f->control.error_norm,
                  f->control.pixel_error_px, v[0], v[1], v[2], v[3], v[4], v[5], f->timings.total_ms);
    out += line;
  }
  try {
    writeFileAtomic(path.toStdString(), out);
  } catch (const std::exception& e) {
    session_->log(LogLevel::Error, QString::fromStdString(e.what()));
    return false;
  }
  session_->log(LogLevel::Info, tr("%1 frames exported to %2").arg(session_->historySize()).arg(path));
  return true;
}

void MainWindow::addRecent(const QString& path) {
  QSettings s;
  QStringList list = s.value("recent").toStringList();
  const QString abs = path.startsWith("camera:") ? path : QFileInfo(path).absoluteFilePath();
  list.removeAll(abs);
  list.prepend(abs);
  while (list.size() > 10) list.removeLast();
  s.setValue("recent", list);
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  recent_menu_->clear();
  const QStringList list = QSettings().value("recent").toStringList();
  for (const QString& p : list) recent_menu_->addAction(p, this, [this, p] { openPath(p); });
  recent_menu_->setEnabled(!list.isEmpty());
}

void MainWindow::closeEvent(QCloseEvent* e) {
  QSettings s;
  s.setValue("layout/state", saveState());
  s.setValue("layout/geometry", saveGeometry());
  session_->pause();
  e->accept();
}

void MainWindow::showEvent(QShowEvent* e) {
  QMainWindow::showEvent(e);
  if (sized_ || restored_layout_) return;
  sized_ = true;
  // Dock sizes only apply once the window has its real size and layout.
  QTimer::singleShot(0, this, [this] { applyDefaultSizes(); });
}

void MainWindow::applyDefaultSizes() {
  const int w = width(), side = 330, img = (w - side) / 2;
  resizeDocks({params_, left_}, {side, w - side}, Qt::Horizontal);
  resizeDocks({left_, right_}, {img, img}, Qt::Horizontal);
  resizeDocks({curvature_, grasps_}, {img, img}, Qt::Horizontal);
  resizeDocks({left_, curvature_}, {height() * 55 / 100, height() * 35 / 100}, Qt::Vertical);
  resizeDocks({right_, grasps_}, {height() * 55 / 100, height() * 35 / 100}, Qt::Vertical);
  resizeDocks({curvature_, histogram_}, {img * 6 / 10, img * 4 / 10}, Qt::Horizontal);
  default_state_ = saveState();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  const auto urls = e->mimeData()->urls();
  if (!urls.isEmpty() && urls.front().isLocalFile()) openPath(urls.front().toLocalFile());
}

}  // namespace gw::app
