#include "main_window.hpp"

#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QMimeData>
#include <QScreen>
#include <QSettings>
#include <QTimer>

#include "docks.hpp"
#include "playback_bar.hpp"
#include "status_bar.hpp"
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
  ImageDock *left = imageDock(0), *right = imageDock(1);
  QDockWidget *curvature = curvatureDock(), *grasps = graspTableDock(), *histogram = histogramDock();
  resizeDocks({parameterDock(), left}, {side, w - side}, Qt::Horizontal);
  resizeDocks({left, right}, {img, img}, Qt::Horizontal);
  resizeDocks({curvature, grasps}, {img, img}, Qt::Horizontal);
  resizeDocks({left, curvature}, {height() * 55 / 100, height() * 35 / 100}, Qt::Vertical);
  resizeDocks({right, grasps}, {height() * 55 / 100, height() * 35 / 100}, Qt::Vertical);
  resizeDocks({curvature, histogram}, {img * 6 / 10, img * 4 / 10}, Qt::Horizontal);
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
