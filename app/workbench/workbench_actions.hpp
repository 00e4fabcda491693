#pragma once
// The workbench's actions (Tiled's action handler): the File, Edit, View, Playback,
// Tools and Help menus with their shortcuts, and what they do to the session and
// files: open anything, sessions (save atomically, load refusing a bad file),
// exports (images with overlays, per-frame CSV, grasp table), recent files.
// MainWindow creates one and only assembles.
#include <QAction>
#include <QObject>
#include <QString>

#include "playback_bar.hpp"
#include "recent_files.hpp"
#include "session.hpp"

class QMenu;
class QMenuBar;

namespace gw::app {

class MainWindow;
class RobotMenu;
class GuidedDemoDialog;

/// Gives action `a` its id (object name: --trigger, the shortcut list, the GUI tests); returns it.
inline QAction* withId(QAction* a, const char* id) {
  a->setObjectName(QString::fromLatin1(id));
  return a;
}

class WorkbenchActions : public QObject {
  Q_OBJECT
 public:
  /// Builds the menus into window's menu bar (the docks must exist already).
  WorkbenchActions(MainWindow* window, Session* session);

  /// Opens anything: a session file, a scene, an image, a folder, a video, "camera:N".
  void openPath(const QString& path);
  bool saveSession(const QString& path);
  bool loadSession(const QString& path);  ///< refused (logged) on a corrupt/newer file
  /// Per-frame results of the kept history (pipeline/frame_csv.hpp), atomically.
  bool exportFramesCsv(const QString& path);
  const PlaybackActions& playbackActions() const { return playback_; }
  RecentFiles* recentFiles() { return &recent_; }
  RobotMenu* robotMenu() const { return robot_menu_; }
  /// Help > Guided demo: opens the steps file (default: defaultDemoPath()); nullptr and a
  /// logged error naming the file (a message box when the window is shown) when it is unusable.
  GuidedDemoDialog* openGuidedDemo(const QString& path = {});

 private:
  void buildFileMenu(QMenuBar* bar);
  void buildSessionActions(QMenu* file);
  void buildExportMenu(QMenu* file);
  void buildEditMenu(QMenuBar* bar);
  void buildViewMenu(QMenuBar* bar);
  void buildPlaybackMenu(QMenuBar* bar);
  void buildToolsMenu(QMenuBar* bar);
  void buildHelpMenu(QMenuBar* bar);
  void updateRecentMenu();
  QString askOpen(const QString& title, const QString& dir, const QString& filter);
  QString askSave(const QString& title, const QString& name, const QString& filter);

  MainWindow* window_;
  Session* session_;
  RecentFiles recent_;
  PlaybackActions playback_;
  QMenu* recent_menu_ = nullptr;
  RobotMenu* robot_menu_ = nullptr;
  QString session_path_;
};

}  // namespace gw::app
