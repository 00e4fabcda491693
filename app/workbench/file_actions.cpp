// WorkbenchActions: opening, sessions and exports (the menus are in workbench_actions.cpp).
#include <QFileInfo>
#include <QMenu>

#include "common/file_io.hpp"
#include "docks.hpp"
#include "main_window.hpp"
#include "pipeline/frame_csv.hpp"
#include "session_file.hpp"
#include "widgets/grasp_table.hpp"
#include "widgets/image_panel.hpp"
#include "workbench_actions.hpp"

namespace gw::app {

void WorkbenchActions::buildExportMenu(QMenu* file) {
  QMenu* exp = file->addMenu(tr("&Export"));
  exp->setObjectName("fileExportMenu");
  for (int side = 0; side < 2; ++side) {
    QAction* a = exp->addAction(
        side == 0 ? tr("Left image with overlays (PNG)...") : tr("Right image with overlays (PNG)..."), this,
        [this, side] {
          const QString p = askSave(tr("Export image"), side == 0 ? "left.png" : "right.png", "PNG (*.png)");
          if (!p.isEmpty() && !window_->imageDock(side)->panel()->exportPng(p))
            session_->log(LogLevel::Error, tr("cannot write %1").arg(p));
        });
    withId(a, side == 0 ? "exportLeftImage" : "exportRightImage");
  }
  withId(exp->addAction(tr("Per-frame results (CSV)..."), this,
                        [this] {
                          const QString p = askSave(tr("Export frames"), "frames.csv", "CSV (*.csv)");
                          if (!p.isEmpty()) exportFramesCsv(p);
                        }),
         "exportFramesCsv");
  withId(exp->addAction(tr("Grasp candidates of this frame (CSV)..."), this,
                        [this] {
                          const QString p = askSave(tr("Export grasps"), "grasps.csv", "CSV (*.csv)");
                          if (p.isEmpty()) return;
                          try {
                            writeFileAtomic(p.toStdString(),
                                            window_->graspTableDock()->table()->toCsv().toStdString());
                          } catch (const std::exception& e) {
                            session_->log(LogLevel::Error, QString::fromStdString(e.what()));
                          }
                        }),
         "exportGraspsCsv");
  withId(exp->addAction(tr("Plots: right-click a plot for PNG / PDF")), "exportPlotsHint")->setEnabled(false);
}

void WorkbenchActions::openPath(const QString& path) {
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
  recent_.add(path);
}

bool WorkbenchActions::saveSession(const QString& path) {
  try {
    saveSessionFile(*session_, path);
  } catch (const std::exception& e) {
    session_->log(LogLevel::Error, QString::fromStdString(e.what()));
    return false;
  }
  session_path_ = path;
  session_->log(LogLevel::Info, tr("session saved to %1").arg(path));
  recent_.add(path);
  return true;
}

bool WorkbenchActions::loadSession(const QString& path) {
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
  recent_.add(path);
  return true;
}

bool WorkbenchActions::exportFramesCsv(const QString& path) {
  FrameCsv csv;
  for (const FramePtr& f : session_->playback()->history().frames()) csv.add(*f);
  try {
    csv.save(path.toStdString());
  } catch (const std::exception& e) {
    session_->log(LogLevel::Error, QString::fromStdString(e.what()));
    return false;
  }
  session_->log(LogLevel::Info, tr("%1 frames exported to %2").arg(csv.rows()).arg(path));
  return true;
}

}  // namespace gw::app
