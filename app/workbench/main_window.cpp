#include "main_window.hpp"

#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QMimeData>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QTimer>

#include "benchmark_dock.hpp"
#include "contour_dock.hpp"
#include "docks.hpp"
#include "execution_dock.hpp"
#include "experiments_dock.hpp"
#include "objects_dock.hpp"
#include "playback_bar.hpp"
#include "status_bar.hpp"
#include "teaching_docks.hpp"
#include "workbench_actions.hpp"

// The resources live in a static library: reference them so the linker keeps them.
static void initWorkbenchResources() { Q_INIT_RESOURCE(resources); }

namespace gw::app {

MainWindow::MainWindow(Session* session, QWidget* parent) : QMainWindow(parent), session_(session) {
  setWindowTitle("Grasp Workbench");
  initWorkbenchResources();
  setWindowIcon(QIcon(":/gw/icons/app.png"));
  setAcceptDrops(true);
  setDockNestingEnabled(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks | QMainWindow::AllowTabbedDocks);
  fitToScreen();
  buildDocks();
  actions_ = new WorkbenchActions(this, session_);
  addToolBar(new PlaybackBar(session_, actions_->playbackActions(), this));
  status_ = new WorkbenchStatusBar(session_, this);
  setStatusBar(status_);
  default_state_ = saveState();
  connect(session_, &Session::sourceChanged, this, &MainWindow::updateTitle);
  registerLayoutState();
  QSettings settings;
  if (settings.contains("layout/state")) {
    restoreGeometry(settings.value("layout/geometry").toByteArray());
    restored_layout_ = restoreState(settings.value("layout/state").toByteArray());
  }
  updateTitle();
}

MainWindow::~MainWindow() = default;

void MainWindow::fitToScreen() {
  // 1600 x 1000 where there is room, else the screen's available area (task bars excluded).
  QSize size(1600, 1000);
  if (const QScreen* s = screen()) {
    const QRect avail = s->availableGeometry();
    size = size.boundedTo(avail.size());
    move(avail.topLeft());
  }
  resize(size);
}

void MainWindow::registerLayoutState() {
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
}

void MainWindow::buildDocks() {
  left_ = new ImageDock(0, this);
  right_ = new ImageDock(1, this);
  curvature_ = new CurvatureDock(this);
  histogram_ = new HistogramDock(this);
  grasps_ = new GraspTableDock(this);
  objects_ = new ObjectsDock(this);  // every object found, each with its grasp
  velocity_ = new VelocityDock(this);
  trajectory_ = new TrajectoryDock(this);
  tracking_ = new TrackingDock(this);
  params_ = new ParameterDock(this);
  log_ = new LogDock(this);
  experiments_ = new ExperimentsDock(this);
  benchmark_ = new BenchmarkDock(this);
  contour_ = new ContourDock(this);  // the contour viewer (thesis 4.3-4.5), tabbed with the curvature
  teaching_ = new TeachingDock(this);
  quality_map_ = new QualityMapDock(this);
  execution_ = new ExecutionDock(this);  // the simulated closing of the selected grasp
  contour_->setSession(session_);
  teaching_->setSession(session_);
  quality_map_->setSession(session_);
  // The form-like docks scroll rather than widen the window past a 1366 px screen.
  for (QDockWidget* d :
       std::initializer_list<QDockWidget*>{contour_, teaching_, execution_, experiments_, benchmark_}) {
    auto* scroll = new QScrollArea(d);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidgetResizable(true);
    scroll->setWidget(d->widget());
    d->setWidget(scroll);
  }
  for (SessionDock* d : std::initializer_list<SessionDock*>{left_, right_, curvature_, histogram_, grasps_,
                                                            velocity_, trajectory_, tracking_, params_, log_,
                                                            experiments_, benchmark_, execution_, objects_})
    d->setSession(session_);

  // Default layout: parameters on the left; the two images on top; plots and
  // tables below, tabbed in three groups. Sizes: applyDefaultSizes().
  auto* central = new QWidget(this);
  central->setMaximumSize(0, 0);
  setCentralWidget(central);
  addDockWidget(Qt::LeftDockWidgetArea, params_);
  addDockWidget(Qt::RightDockWidgetArea, left_);
  splitDockWidget(left_, right_, Qt::Horizontal);
  splitDockWidget(left_, curvature_, Qt::Vertical);
  splitDockWidget(right_, grasps_, Qt::Vertical);
  splitDockWidget(curvature_, histogram_, Qt::Horizontal);
  tabifyDockWidget(grasps_, objects_);
  tabifyDockWidget(objects_, velocity_);
  tabifyDockWidget(velocity_, trajectory_);
  tabifyDockWidget(histogram_, tracking_);
  tabifyDockWidget(tracking_, log_);
  tabifyDockWidget(curvature_, contour_);
  curvature_->raise();
  // Teaching mode: behind the right image and the candidate table.
  tabifyDockWidget(right_, teaching_);
  tabifyDockWidget(teaching_, execution_);  // beside teaching mode
  tabifyDockWidget(trajectory_, quality_map_);
  right_->raise();
  tabifyDockWidget(quality_map_, experiments_);
  tabifyDockWidget(experiments_, benchmark_);
  grasps_->raise();
  histogram_->raise();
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

void MainWindow::closeEvent(QCloseEvent* e) {
  QSettings s;
  s.setValue("layout/state", saveState());
  s.setValue("layout/geometry", saveGeometry());
  session_->playback()->pause();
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
  const int w = width(), side = std::min(330, w / 4), img = (w - side) / 2;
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
  if (!urls.isEmpty() && urls.front().isLocalFile()) actions_->openPath(urls.front().toLocalFile());
}

}  // namespace gw::app
