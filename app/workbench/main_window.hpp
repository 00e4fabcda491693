#pragma once
// Assembles the docks, menus, tool bar and status bar around a Session; owns
// no algorithm state. Layout (Qt saveState/saveGeometry) is kept in QSettings
// and in session files; View > Reset layout restores the default.
#include <QMainWindow>
#include <QStringList>

#include "session.hpp"

class QLabel;
class QProgressBar;
class QSpinBox;
class QSlider;
class QToolButton;
class QMenu;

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

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(Session* session, QWidget* parent = nullptr);
  ~MainWindow() override;

  Session* session() const { return session_; }
  /// Opens anything: a session file, a scene, an image, a folder, a video, "camera:N".
  void openPath(const QString& path);
  bool saveSession(const QString& path);
  bool loadSession(const QString& path);  ///< refused (logged) on a corrupt/newer file
  /// Per-frame results of the kept history as CSV (one line per frame).
  bool exportFramesCsv(const QString& path);
  QString statusText() const;  ///< frame / timing / tracking labels (tests)

  ImageDock* imageDock(int side) const { return side == 0 ? left_ : right_; }
  CurvatureDock* curvatureDock() const { return curvature_; }
  HistogramDock* histogramDock() const { return histogram_; }
  GraspTableDock* graspTableDock() const { return grasps_; }
  ParameterDock* parameterDock() const { return params_; }
  LogDock* logDock() const { return log_; }
  void resetLayout();
  void applyDefaultSizes();

 protected:
  void closeEvent(QCloseEvent*) override;
  void showEvent(QShowEvent*) override;
  void dragEnterEvent(QDragEnterEvent*) override;
  void dropEvent(QDropEvent*) override;

 private:
  void buildDocks();
  void buildActions();
  void buildStatusBar();
  void addRecent(const QString& path);
  void updateRecentMenu();
  void onFrame(const FramePtr& f);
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

  QLabel* frame_label_ = nullptr;
  QLabel* timing_label_ = nullptr;
  QLabel* tracking_label_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QToolButton* cancel_ = nullptr;
  QSpinBox* frame_box_ = nullptr;
  QSlider* frame_slider_ = nullptr;
  QAction* play_action_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QByteArray default_state_;
  QString session_path_;
  bool sized_ = false;
  bool restored_layout_ = false;
};

}  // namespace gw::app
