#pragma once
// Assembles the docks, the menus (WorkbenchActions), the playback tool bar and the
// status bar around a Session; owns no algorithm state. Layout (Qt saveState /
// saveGeometry) is kept in QSettings and in session files; View > Reset layout
// restores the default. The window fits the screen it opens on.
#include <QMainWindow>

#include "session.hpp"

namespace gw::app {

class ImageDock;
class CurvatureDock;
class HistogramDock;
class GraspTableDock;
class VelocityDock;
class TrajectoryDock;
class TrackingDock;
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

  ImageDock* imageDock(int side) const { return side == 0 ? left_ : right_; }
  CurvatureDock* curvatureDock() const { return curvature_; }
  HistogramDock* histogramDock() const { return histogram_; }
  GraspTableDock* graspTableDock() const { return grasps_; }
  ParameterDock* parameterDock() const { return params_; }
  LogDock* logDock() const { return log_; }
  ContourDock* contourDock() const { return contour_; }
  TeachingDock* teachingDock() const { return teaching_; }
  ExecutionDock* executionDock() const { return execution_; }
  QualityMapDock* qualityMapDock() const { return quality_map_; }
  ExperimentsDock* experimentsDock() const { return experiments_; }
  BenchmarkDock* benchmarkDock() const { return benchmark_; }
  ObjectsDock* objectsDock() const { return objects_; }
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
  void registerLayoutState();
  void fitToScreen();
  void updateTitle();

  Session* session_;
  ImageDock* left_ = nullptr;
  ImageDock* right_ = nullptr;
  CurvatureDock* curvature_ = nullptr;
  HistogramDock* histogram_ = nullptr;
  GraspTableDock* grasps_ = nullptr;
  VelocityDock* velocity_ = nullptr;
  TrajectoryDock* trajectory_ = nullptr;
  TrackingDock* tracking_ = nullptr;
  ParameterDock* params_ = nullptr;
  LogDock* log_ = nullptr;
  ContourDock* contour_ = nullptr;
  TeachingDock* teaching_ = nullptr;
  ExecutionDock* execution_ = nullptr;
  QualityMapDock* quality_map_ = nullptr;
  ExperimentsDock* experiments_ = nullptr;
  BenchmarkDock* benchmark_ = nullptr;
  ObjectsDock* objects_ = nullptr;
  WorkbenchActions* actions_ = nullptr;
  WorkbenchStatusBar* status_ = nullptr;
  QByteArray default_state_;
  bool sized_ = false;
  bool restored_layout_ = false;
};

}  // namespace gw::app
