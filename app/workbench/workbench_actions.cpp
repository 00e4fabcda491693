#include "workbench_actions.hpp"

#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QInputDialog>
#include <QMenuBar>
#include <QMessageBox>

#include "common/error.hpp"
#include "common/install_layout.hpp"
#include "docks.hpp"
#include "guided_demo.hpp"
#include "help_windows.hpp"
#include "landmark_wizard.hpp"
#include "main_window.hpp"
#include "robot_menu.hpp"

namespace gw::app {

WorkbenchActions::WorkbenchActions(MainWindow* window, Session* session)
    : QObject(window), window_(window), session_(session) {
  QMenuBar* bar = window->menuBar();
  buildFileMenu(bar);
  buildEditMenu(bar);
  buildViewMenu(bar);
  buildPlaybackMenu(bar);
  buildToolsMenu(bar);
  robot_menu_ = new RobotMenu(session_, bar, window_);
  buildHelpMenu(bar);
  connect(&recent_, &RecentFiles::changed, this, &WorkbenchActions::updateRecentMenu);
  // A menu's entry in its parent menu has the menu's id.
  for (QMenu* m : bar->findChildren<QMenu*>()) m->menuAction()->setObjectName(m->objectName());
}

QString WorkbenchActions::askOpen(const QString& title, const QString& dir, const QString& filter) {
  return QFileDialog::getOpenFileName(window_, title, dir, filter);
}

QString WorkbenchActions::askSave(const QString& title, const QString& name, const QString& filter) {
  return QFileDialog::getSaveFileName(window_, title, name, filter);
}

void WorkbenchActions::buildFileMenu(QMenuBar* bar) {
  QMenu* file = bar->addMenu(tr("&File"));
  file->setObjectName("fileMenu");
  withId(file->addAction(
             tr("&Open image, video or scene..."), QKeySequence::Open, this,
             [this] {
               const QString p = askOpen(
                   tr("Open"), QString(),
                   tr("Images, videos, scenes, sessions (*.png *.jpg *.jpeg *.bmp *.pgm *.ppm *.tif *.tiff "
                      "*.avi *.mp4 *.mkv *.mov *.json *.gwsession);;All files (*)"));
               if (!p.isEmpty()) openPath(p);
             }),
         "fileOpen");
  withId(file->addAction(tr("Open sequence &folder..."), this,
                         [this] {
                           const QString p = QFileDialog::getExistingDirectory(
                               window_, tr("Open a stereo or mono image sequence folder"));
                           if (!p.isEmpty()) openPath(p);
                         }),
         "fileOpenFolder");
  withId(file->addAction(tr("Open simulated &scene..."), this,
                         [this] {
                           const QString p =
                               askOpen(tr("Open scene"), QString::fromStdString(gw::samplesDir()) + "/scenes",
                                       tr("Scenes (*.json)"));
                           if (!p.isEmpty()) openPath(p);
                         }),
         "fileOpenScene");
  withId(file->addAction(tr("Open &camera..."), this,
                         [this] {
                           bool ok = false;
                           const int idx = QInputDialog::getInt(window_, tr("Open camera"),
                                                                tr("Camera index:"), 0, 0, 16, 1, &ok);
                           if (ok) openPath(QStringLiteral("camera:%1").arg(idx));
                         }),
         "fileOpenCamera");
  recent_menu_ = file->addMenu(tr("&Recent"));
  recent_menu_->setObjectName("fileRecentMenu");
  updateRecentMenu();
  file->addSeparator();
  buildSessionActions(file);
  file->addSeparator();
  buildExportMenu(file);
  file->addSeparator();
  withId(file->addAction(tr("&Quit"), QKeySequence::Quit, window_, &QWidget::close), "fileQuit");
}

void WorkbenchActions::buildSessionActions(QMenu* file) {
  const QString sessions = tr("Sessions (*.gwsession)");
  withId(file->addAction(tr("Open sessio&n..."), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O), this,
                         [this] {
                           const QString p =
                               askOpen(tr("Open session"), QString(), tr("Sessions (*.gwsession *.json)"));
                           if (!p.isEmpty()) loadSession(p);
                         }),
         "fileOpenSession");
  withId(file->addAction(tr("&Save session"), QKeySequence::Save, this,
                         [this, sessions] {
                           const QString p = session_path_.isEmpty()
                                                 ? askSave(tr("Save session"), "session.gwsession", sessions)
                                                 : session_path_;
                           if (!p.isEmpty()) saveSession(p);
                         }),
         "fileSaveSession");
  withId(file->addAction(tr("Save session &as..."), QKeySequence::SaveAs, this,
                         [this, sessions] {
                           const QString p = askSave(tr("Save session"), "session.gwsession", sessions);
                           if (!p.isEmpty()) saveSession(p);
                         }),
         "fileSaveSessionAs");
  file->addSeparator();
  withId(file->addAction(tr("&Load parameters..."), this,
                         [this] {
                           const QString p =
                               askOpen(tr("Load parameters"), QString::fromStdString(gw::samplesDir()),
                                       tr("Parameters (*.json)"));
                           if (!p.isEmpty()) session_->loadParameterFile(p);
                         }),
         "fileLoadParameters");
  withId(file->addAction(tr("Save &parameters..."), this,
                         [this] {
                           const QString p =
                               askSave(tr("Save parameters"), "parameters.json", tr("Parameters (*.json)"));
                           if (!p.isEmpty()) session_->saveParameterFile(p);
                         }),
         "fileSaveParameters");
  withId(file->addAction(tr("Load &calibration..."), this,
                         [this] {
                           const QString p =
                               askOpen(tr("Load stereo calibration"), QString(), tr("Calibration (*.json)"));
                           if (!p.isEmpty()) session_->loadCalibration(p);
                         }),
         "fileLoadCalibration");
}

void WorkbenchActions::buildEditMenu(QMenuBar* bar) {
  QMenu* edit = bar->addMenu(tr("&Edit"));
  edit->setObjectName("editMenu");
  playback_.undo = session_->undoStack()->createUndoAction(this, tr("&Undo"));
  playback_.undo->setShortcut(QKeySequence::Undo);
  playback_.redo = session_->undoStack()->createRedoAction(this, tr("&Redo"));
  playback_.redo->setShortcut(QKeySequence::Redo);
  withId(playback_.undo, "editUndo");
  withId(playback_.redo, "editRedo");
  edit->addAction(playback_.undo);
  edit->addAction(playback_.redo);
  edit->addSeparator();
  withId(edit->addAction(tr("Reset &all parameters"), session_, &Session::resetAllParameters),
         "editResetParameters");
  withId(edit->addAction(tr("Re-run current frame"), QKeySequence(Qt::Key_F5), session_->playback(),
                         &PlaybackController::reprocess),
         "editRerunFrame");
}

void WorkbenchActions::buildViewMenu(QMenuBar* bar) {
  QMenu* view = bar->addMenu(tr("&View"));
  view->setObjectName("viewMenu");
  for (QDockWidget* d : window_->docks()) view->addAction(d->toggleViewAction());
  view->addSeparator();
  withId(view->addAction(tr("Reset &layout"), window_, &MainWindow::resetLayout), "viewResetLayout");
}

void WorkbenchActions::buildPlaybackMenu(QMenuBar* bar) {
  PlaybackController* pb = session_->playback();
  QMenu* play = bar->addMenu(tr("&Playback"));
  play->setObjectName("playbackMenu");
  playback_.play =
      play->addAction(tr("&Run"), QKeySequence(Qt::Key_Space), pb, &PlaybackController::togglePlay);
  playback_.play->setCheckable(true);
  connect(pb, &PlaybackController::playingChanged, playback_.play, [this](bool on) {
    playback_.play->setChecked(on);
    playback_.play->setText(on ? tr("Pause") : tr("Run"));
  });
  playback_.back =
      play->addAction(tr("Step &back"), QKeySequence(Qt::Key_Left), pb, &PlaybackController::stepBack);
  playback_.forward =
      play->addAction(tr("Step &forward"), QKeySequence(Qt::Key_Right), pb, &PlaybackController::stepForward);
  playback_.restart =
      play->addAction(tr("Re&start"), QKeySequence(Qt::Key_Home), pb, &PlaybackController::restart);
  withId(play->addAction(tr("&Jump to frame..."), QKeySequence(Qt::CTRL | Qt::Key_G), this,
                         [this, pb] {
                           bool ok = false;
                           const FramePtr f = pb->currentFrame();
                           const int n = QInputDialog::getInt(window_, tr("Jump to frame"), tr("Frame:"),
                                                              f ? f->frame_index : 0, 0, 1000000, 1, &ok);
                           if (ok) pb->jumpToFrame(n);
                         }),
         "playbackJump");
  withId(play->addAction(tr("Run &batch..."), QKeySequence(Qt::CTRL | Qt::Key_B), this,
                         [this, pb] {
                           bool ok = false;
                           const int n = QInputDialog::getInt(
                               window_, tr("Batch run"),
                               tr("Frames to process as fast as possible (0 = to the end of the source):"),
                               100, 0, 1000000, 10, &ok);
                           if (ok) pb->runBatch(n);
                         }),
         "playbackBatch");
  playback_.loop = play->addAction(tr("&Loop"));
  playback_.loop->setCheckable(true);
  withId(playback_.play, "playbackRun");
  withId(playback_.back, "playbackStepBack");
  withId(playback_.forward, "playbackStepForward");
  withId(playback_.restart, "playbackRestart");
  withId(playback_.loop, "playbackLoop");
  connect(playback_.loop, &QAction::toggled, pb, &PlaybackController::setLoop);
  withId(play->addAction(tr("&Cancel long work"), QKeySequence(Qt::Key_Escape), pb,
                         &PlaybackController::cancelWork),
         "playbackCancel");
}

void WorkbenchActions::buildToolsMenu(QMenuBar* bar) {
  QMenu* tools = bar->addMenu(tr("&Tools"));
  tools->setObjectName("toolsMenu");
  withId(tools->addAction(tr("&Landmark calibration wizard..."), QKeySequence(Qt::CTRL | Qt::Key_L), this,
                          [this] {
                            LandmarkWizard wizard(session_, window_);
                            wizard.exec();
                          }),
         "toolsLandmarkWizard");
  withId(tools->addAction(tr("Use the &default landmark"), this,
                          [this] { session_->editLandmark(nlohmann::json(), tr("Default landmark")); }),
         "toolsDefaultLandmark");
}

void WorkbenchActions::buildHelpMenu(QMenuBar* bar) {
  QMenu* help = bar->addMenu(tr("&Help"));
  help->setObjectName("helpMenu");
  QAction* guide = help->addAction(tr("&User guide"), QKeySequence::HelpContents, this,
                                   [this] { openUserGuide(window_); });
  guide->setObjectName("helpUserGuide");
  QAction* keys = help->addAction(tr("&Keyboard shortcuts"), this, [this] { openShortcutList(window_); });
  keys->setObjectName("helpShortcuts");
  QAction* demo =
      help->addAction(tr("&Guided demo: alpha, beta, gamma..."), this, [this] { openGuidedDemo(); });
  demo->setObjectName("guidedDemo");
  help->addSeparator();
  QAction* about = help->addAction(tr("&About Grasp Workbench"), this, [this] { openAbout(window_); });
  about->setObjectName("helpAbout");
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt)->setObjectName("helpAboutQt");
}

GuidedDemoDialog* WorkbenchActions::openGuidedDemo(const QString& path) {
  const QString file = path.isEmpty() ? defaultDemoPath() : path;
  std::vector<DemoStep> steps;
  try {
    steps = loadDemoSteps(file);
  } catch (const Error& e) {
    session_->log(LogLevel::Error, QString::fromStdString(e.what()));
    if (window_->isVisible())
      QMessageBox::warning(window_, tr("Guided demo"), QString::fromStdString(e.what()));
    return nullptr;
  }
  auto raise = [this](const QString& name) { window_->raiseDock(name); };
  auto* dlg = new GuidedDemoDialog(session_, std::move(steps), raise, window_);
  dlg->setAttribute(Qt::WA_DeleteOnClose);
  dlg->show();
  return dlg;
}

void WorkbenchActions::updateRecentMenu() {
  recent_menu_->clear();
  const QStringList list = recent_.list();
  for (int i = 0; i < list.size(); ++i) {
    const QString p = list[i];
    recent_menu_->addAction(p, this, [this, p] { openPath(p); })
        ->setObjectName(QStringLiteral("fileRecent%1").arg(i + 1));
  }
  recent_menu_->setEnabled(!list.isEmpty());
}

}  // namespace gw::app
