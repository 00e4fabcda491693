// MainWindow's docks: built, connected and placed from the dock table (dock_registry.hpp), and
// found by id.
#include <QScrollArea>

#include "benchmark_dock.hpp"
#include "contour_dock.hpp"
#include "dock_ids.hpp"
#include "dock_registry.hpp"
#include "execution_dock.hpp"
#include "experiments_dock.hpp"
#include "main_window.hpp"
#include "objects_dock.hpp"
#include "teaching_docks.hpp"

namespace gw::app {

namespace {

template <class D>
D* typed(const MainWindow* w, const char* id) {
  return static_cast<D*>(w->dock(QString::fromLatin1(id)));
}

}  // namespace

void MainWindow::buildDocks() {
  for (const DockRow& row : dockRows()) {
    SessionDock* d = row.make(this);
    d->toggleViewAction()->setObjectName(dockViewActionId(row.id));
    d->setSession(session_);
    if (row.scrolls) {  // the form-like docks scroll rather than widen the window past a 1366 px screen
      auto* scroll = new QScrollArea(d);
      scroll->setFrameShape(QFrame::NoFrame);
      scroll->setWidgetResizable(true);
      scroll->setWidget(d->widget());
      d->setWidget(scroll);
    }
    docks_.push_back(d);
  }
  auto* central = new QWidget(this);
  central->setMaximumSize(0, 0);
  setCentralWidget(central);
  placeDocks();
}

void MainWindow::placeDocks() {
  const auto rows = dockRows();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const DockRow& row = rows[i];
    SessionDock* d = docks_[i];
    SessionDock* of = row.of ? dock(QString::fromLatin1(row.of)) : nullptr;
    switch (row.place) {
      case DockPlace::Area:
        addDockWidget(row.area, d);
        break;
      case DockPlace::Right:
        splitDockWidget(of, d, Qt::Horizontal);
        break;
      case DockPlace::Below:
        splitDockWidget(of, d, Qt::Vertical);
        break;
      case DockPlace::Tab:
        tabifyDockWidget(of, d);
        break;
    }
  }
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].raised) docks_[i]->raise();
}

SessionDock* MainWindow::dock(const QString& id) const {
  for (SessionDock* d : docks_)
    if (d->objectName() == id) return d;
  return nullptr;
}

bool MainWindow::raiseDock(const QString& id) {
  SessionDock* d = dock(id);
  if (!d) return false;
  d->show();
  d->raise();
  return true;
}

SessionDock* MainWindow::floatDock(const QString& id) {
  SessionDock* d = dock(id);
  if (!d) return nullptr;
  d->setFloating(true);
  d->resize(1300, 720);
  d->move(pos() + QPoint(30, 30));
  d->show();
  d->raise();
  return d;
}

ImageDock* MainWindow::imageDock(int side) const {
  return typed<ImageDock>(this, side == 0 ? dock_id::kLeftImage : dock_id::kRightImage);
}
CurvatureDock* MainWindow::curvatureDock() const { return typed<CurvatureDock>(this, dock_id::kCurvature); }
HistogramDock* MainWindow::histogramDock() const { return typed<HistogramDock>(this, dock_id::kHistogram); }
GraspTableDock* MainWindow::graspTableDock() const {
  return typed<GraspTableDock>(this, dock_id::kGraspTable);
}
ParameterDock* MainWindow::parameterDock() const { return typed<ParameterDock>(this, dock_id::kParameters); }
LogDock* MainWindow::logDock() const { return typed<LogDock>(this, dock_id::kLog); }
ContourDock* MainWindow::contourDock() const { return typed<ContourDock>(this, dock_id::kContour); }
TeachingDock* MainWindow::teachingDock() const { return typed<TeachingDock>(this, dock_id::kTeaching); }
ExecutionDock* MainWindow::executionDock() const { return typed<ExecutionDock>(this, dock_id::kExecution); }
QualityMapDock* MainWindow::qualityMapDock() const {
  return typed<QualityMapDock>(this, dock_id::kQualityMap);
}
ExperimentsDock* MainWindow::experimentsDock() const {
  return typed<ExperimentsDock>(this, dock_id::kExperiments);
}
BenchmarkDock* MainWindow::benchmarkDock() const { return typed<BenchmarkDock>(this, dock_id::kBenchmark); }
ObjectsDock* MainWindow::objectsDock() const { return typed<ObjectsDock>(this, dock_id::kObjects); }

}  // namespace gw::app
