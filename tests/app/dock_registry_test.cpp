// The dock table (dock_registry.hpp) builds the main window's docks, and every action of the
// window has an id: each row's dock exists under its id, the default layout groups the docks as
// the table says, a saved layout comes back in a new window, --dock floats the dock it names,
// and every action of the menus, the tool bars and the image panels has a unique object name.
#include <gtest/gtest.h>
#include <QMenu>
#include <QMenuBar>
#include <QSet>
#include <QToolBar>
#include <QWidgetAction>
#include <algorithm>

#include "benchmark_dock.hpp"
#include "contour_dock.hpp"
#include "dock_ids.hpp"
#include "dock_registry.hpp"
#include "docks.hpp"
#include "objects_dock.hpp"
#include "teaching_docks.hpp"
#include "widgets/image_panel.hpp"
#include "workbench_fixture.hpp"

using gw::test::Workbench;
namespace app = gw::app;

namespace {

/// The actions of `m` and of its submenus, the submenus' own entries included.
void collectMenu(const QMenu* m, QList<QAction*>& out) {
  for (QAction* a : m->actions()) {
    out << a;
    if (a->menu()) collectMenu(a->menu(), out);
  }
}

/// The actions of `all` that are commands: not separators, not a tool bar's widgets; each once.
QList<QAction*> commands(const QList<QAction*>& all) {
  QList<QAction*> unique;
  for (QAction* a : all)
    if (!a->isSeparator() && !qobject_cast<QWidgetAction*>(a) && !unique.contains(a)) unique << a;
  return unique;
}

/// Every action a user reaches in the window: menu bar (recursively), tool bars, window shortcuts.
QList<QAction*> windowActions(const app::MainWindow& w) {
  QList<QAction*> all;
  for (QAction* a : w.menuBar()->actions()) {
    all << a;
    if (a->menu()) collectMenu(a->menu(), all);
  }
  for (const QToolBar* t : w.findChildren<QToolBar*>(Qt::FindDirectChildrenOnly)) all << t->actions();
  all << w.QWidget::actions();
  return commands(all);
}

QStringList names(const QList<QDockWidget*>& docks) {
  QStringList n;
  for (const QDockWidget* d : docks) n << d->objectName();
  n.sort();
  return n;
}

}  // namespace

TEST(DockRegistry, EveryRowIsADockOfTheWindowUnderItsId) {
  Workbench w;
  const auto rows = app::dockRows();
  ASSERT_EQ(w.window.docks().size(), rows.size());
  EXPECT_EQ(w.window.findChildren<QDockWidget*>().size(), static_cast<qsizetype>(rows.size()));
  QSet<QString> seen;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const QString id = QString::fromLatin1(rows[i].id);
    EXPECT_FALSE(seen.contains(id)) << "duplicate id " << rows[i].id;
    if (rows[i].of) EXPECT_TRUE(seen.contains(QString::fromLatin1(rows[i].of))) << rows[i].id;
    seen.insert(id);
    app::SessionDock* d = w.window.dock(id);
    ASSERT_NE(d, nullptr) << rows[i].id;
    EXPECT_EQ(d, w.window.docks()[i]);
    EXPECT_EQ(d->objectName(), id);
    EXPECT_EQ(d->toggleViewAction()->objectName(), app::dockViewActionId(rows[i].id));
  }
  EXPECT_EQ(w.window.dock("noSuchDock"), nullptr);
  EXPECT_EQ(app::dockViewActionId(app::dock_id::kExecution), "actionExecutionView");
}

TEST(DockRegistry, TypedAccessorsFindTheTablesDocks) {
  Workbench w;
  EXPECT_EQ(w.window.imageDock(0), w.window.dock(app::dock_id::kLeftImage));
  EXPECT_EQ(w.window.imageDock(1), w.window.dock(app::dock_id::kRightImage));
  EXPECT_NE(w.window.imageDock(0), w.window.imageDock(1));
  EXPECT_EQ(w.window.contourDock(), w.window.dock(app::dock_id::kContour));
  EXPECT_EQ(w.window.benchmarkDock(), w.window.dock(app::dock_id::kBenchmark));
  EXPECT_EQ(w.window.objectsDock(), w.window.dock(app::dock_id::kObjects));
  EXPECT_EQ(w.window.parameterDock(), w.window.dock(app::dock_id::kParameters));
}

TEST(DockRegistry, DefaultLayoutGroupsTheDocksAsTheTableSays) {
  Workbench w;
  app::MainWindow& m = w.window;
  EXPECT_EQ(m.dockWidgetArea(m.parameterDock()), Qt::LeftDockWidgetArea);
  EXPECT_EQ(m.dockWidgetArea(m.imageDock(0)), Qt::RightDockWidgetArea);
  EXPECT_EQ(names(m.tabifiedDockWidgets(m.graspTableDock())),
            QStringList({"benchmark", "experiments", "objects", "qualityMap", "trajectories", "velocity"}));
  EXPECT_EQ(names(m.tabifiedDockWidgets(m.curvatureDock())), QStringList({"contour"}));
  EXPECT_EQ(names(m.tabifiedDockWidgets(m.histogramDock())), QStringList({"log", "tracking"}));
  EXPECT_EQ(names(m.tabifiedDockWidgets(m.imageDock(1))), QStringList({"execution", "teaching"}));
  EXPECT_TRUE(m.tabifiedDockWidgets(m.imageDock(0)).isEmpty());
  EXPECT_TRUE(m.tabifiedDockWidgets(m.parameterDock()).isEmpty());
}

TEST(DockRegistry, ViewMenuListsTheDocksInTableOrder) {
  Workbench w;
  QMenu* view = w.window.menuBar()->findChild<QMenu*>("viewMenu");
  ASSERT_NE(view, nullptr);
  const QList<QAction*> actions = view->actions();
  const auto rows = app::dockRows();
  ASSERT_GT(actions.size(), static_cast<qsizetype>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    EXPECT_EQ(actions[static_cast<qsizetype>(i)]->objectName(), app::dockViewActionId(rows[i].id));
}

TEST(DockRegistry, ASavedLayoutComesBackInANewWindow) {
  QByteArray state;
  {
    Workbench w;
    w.window.show();
    w.window.contourDock()->setFloating(true);
    w.window.logDock()->hide();
    state = w.window.saveState();
  }
  Workbench w;
  w.window.show();
  ASSERT_FALSE(w.window.contourDock()->isFloating());
  ASSERT_TRUE(w.window.restoreState(state));
  EXPECT_TRUE(w.window.contourDock()->isFloating());
  EXPECT_TRUE(w.window.logDock()->isHidden());
  EXPECT_FALSE(w.window.curvatureDock()->isHidden());
  w.window.resetLayout();
  EXPECT_FALSE(w.window.contourDock()->isFloating());
  EXPECT_FALSE(w.window.logDock()->isHidden());
}

TEST(DockRegistry, DockOptionFloatsTheNamedDockAndRefusesAnUnknownName) {
  Workbench w;
  w.window.show();
  app::SessionDock* d = w.window.floatDock("qualityMap");
  ASSERT_EQ(d, w.window.qualityMapDock());
  EXPECT_TRUE(d->isFloating());
  EXPECT_EQ(d->size(), QSize(1300, 720));
  EXPECT_EQ(w.window.floatDock("qualitymap"), nullptr);  // ids are exact
  EXPECT_FALSE(w.window.raiseDock("nope"));
  EXPECT_TRUE(w.window.raiseDock(app::dock_id::kTeaching));
}

TEST(WorkbenchActions, EveryActionHasAUniqueId) {
  Workbench w;
  QStringList missing, duplicates;
  QSet<QString> ids;
  for (QAction* a : windowActions(w.window)) {
    const QString id = a->objectName();
    if (id.isEmpty())
      missing << a->text();
    else if (ids.contains(id))
      duplicates << id;
    ids.insert(id);
  }
  EXPECT_TRUE(missing.isEmpty()) << "actions without an id: " << missing.join(", ").toStdString();
  EXPECT_TRUE(duplicates.isEmpty()) << "ids used twice: " << duplicates.join(", ").toStdString();
  EXPECT_GT(ids.size(), 50);  // the menus, the dock toggles and the tool bar
  for (const char* id : {"fileOpen", "editUndo", "playbackRun", "viewResetLayout", "helpShortcuts"})
    EXPECT_TRUE(ids.contains(id)) << id;
}

TEST(WorkbenchActions, EveryImagePanelActionHasAUniqueIdWithinItsPanel) {
  Workbench w;
  for (int side = 0; side < 2; ++side) {
    const QWidget* panel = w.window.imageDock(side)->panel();
    QList<QAction*> all;
    for (const QToolBar* t : panel->findChildren<QToolBar*>()) all << t->actions();
    for (const QMenu* m : panel->findChildren<QMenu*>()) collectMenu(m, all);
    QSet<QString> ids;
    for (QAction* a : commands(all)) {
      EXPECT_FALSE(a->objectName().isEmpty()) << "side " << side << ": " << a->text().toStdString();
      EXPECT_FALSE(ids.contains(a->objectName())) << a->objectName().toStdString();
      ids.insert(a->objectName());
    }
    EXPECT_TRUE(ids.contains("imageExportPng"));
    EXPECT_TRUE(ids.contains("mask"));  // a layer: --layers names them
  }
}
