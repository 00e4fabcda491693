#pragma once
// Assembles the docks of the dock table (dock_registry.hpp), the menus (WorkbenchActions), the playback tool
// bar and the status bar around a Session; owns no algorithm state. Layout (Qt saveState / saveGeometry) is
// kept in QSettings and in session files; View > Reset layout restores the default. The window fits the
// screen it opens on.
#include <QMainWindow>
#include <vector>

#include "session.hpp"

namespace gw::app {

class SessionDock;
class ImageDock;
class CurvatureDock;
class HistogramDock;
class GraspTableDock;
class ParameterDock;
class LogDock;
class ContourDock;
class TeachingDock;
class ExecutionDock;
class QualityMapDock;
class ExperimentsDock;
class BenchmarkDock;
class ObjectsDock;
class WorkbenchActions;
class WorkbenchStatusBar;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(Session* session, QWidget* parent = nullptr);
  ~MainWindow() override;

  Session* session() const { return session_; }
  WorkbenchActions* actions() const { return actions_; }
  WorkbenchStatusBar* workbenchStatusBar() const { return status_; }

  // Typed accessors: the table's docks (dock_registry.hpp) looked up by id.
  ImageDock* imageDock(int side) const;
  CurvatureDock* curvatureDock() const;
  HistogramDock* histogramDock() const;
  GraspTableDock* graspTableDock() const;
  ParameterDock* parameterDock() const;
  LogDock* logDock() const;
  ContourDock* contourDock() const;
  TeachingDock* teachingDock() const;
  ExecutionDock* executionDock() const;
  QualityMapDock* qualityMapDock() const;
  ExperimentsDock* experimentsDock() const;
  BenchmarkDock* benchmarkDock() const;
  ObjectsDock* objectsDock() const;
  /// The dock of the table with this id (object name); nullptr when there is none.
  SessionDock* dock(const QString& id) const;
  /// Every dock, in the table's order (the View menu's).
  const std::vector<SessionDock*>& docks() const { return docks_; }
  /// Shows and raises the dock `id` (--raise-docks, the guided demo); false when there is none.
  bool raiseDock(const QString& id);
  /// grasp-workbench --dock: the dock `id` floating at 1300 x 720 beside the window's corner,
  /// raised; nullptr (and nothing changed) when there is none.
  SessionDock* floatDock(const QString& id);
  void resetLayout();
  /// The default dock sizes for the current window size (once, when first shown).
  void applyDefaultSizes();

 protected:
  void closeEvent(QCloseEvent*) override;
  void showEvent(QShowEvent*) override;
  void dragEnterEvent(QDragEnterEvent*) override;
  void dropEvent(QDropEvent*) override;

 private:
  void buildDocks();
  void placeDocks();
  void registerLayoutState();
  void fitToScreen();
  void updateTitle();

  Session* session_;
  std::vector<SessionDock*> docks_;  ///< dockRows() order
  WorkbenchActions* actions_ = nullptr;
  WorkbenchStatusBar* status_ = nullptr;
  QByteArray default_state_;
  bool sized_ = false;
  bool restored_layout_ = false;
};

}  // namespace gw::app
