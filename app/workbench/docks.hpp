#pragma once
// The docks of the workbench: each wraps one reusable viewer of widgets/,
// gets setSession() and only listens to the Session (and calls its slots for
// cross-highlighting and selection). No dock knows another.
#include <QDockWidget>
#include <functional>

#include "session.hpp"

namespace gw::widgets {
class ImagePanel;
class CurvaturePlot;
class HistogramPlot;
class GraspTable;
class VelocityPlot;
class TrajectoryPlot;
class ParameterPanel;
class LogView;
class TrackingView;
}  // namespace gw::widgets

class QTableWidget;
class QLabel;

namespace gw::app {

/// Base: a dock with an object name (saved layouts) and a session.
class SessionDock : public QDockWidget {
  Q_OBJECT
 public:
  SessionDock(const QString& title, const QString& object_name, QWidget* parent);
  virtual void setSession(Session* s) = 0;

  /// Visible and not behind another tab (QWidget::isVisible() is true for a background tab);
  /// a floating dock is never behind a tab (floated from a background tab, it may not have
  /// had a visibilityChanged(true): the quality map then stayed at "no object").
  bool shownToUser() const { return isVisible() && (tab_shown_ || isFloating()); }

 protected:
  /// Runs fn once on the next event-loop pass however often it is queued before
  /// (historyChanged and frameChanged of one frame cost one refresh).
  void queueRefresh(std::function<void()> fn);
  Session* session_ = nullptr;

 private:
  bool refresh_queued_ = false;
  bool tab_shown_ = true;  ///< last visibilityChanged()
};

class ImageDock : public SessionDock {
  Q_OBJECT
 public:
  ImageDock(int side, QWidget* parent);
  void setSession(Session* s) override;
  widgets::ImagePanel* panel() const { return panel_; }
  void refresh();

 private:
  void updateHighlight();
  int side_;
  widgets::ImagePanel* panel_;
  bool stale_ = false;  ///< a refresh was skipped while hidden
};

class CurvatureDock : public SessionDock {
  Q_OBJECT
 public:
  explicit CurvatureDock(QWidget* parent);
  void setSession(Session* s) override;
  widgets::CurvaturePlot* plot() const { return plot_; }

 private:
  widgets::CurvaturePlot* plot_;
};

class HistogramDock : public SessionDock {
  Q_OBJECT
 public:
  explicit HistogramDock(QWidget* parent);
  void setSession(Session* s) override;
  widgets::HistogramPlot* plot() const { return plot_; }

 private:
  widgets::HistogramPlot* plot_;
};

class GraspTableDock : public SessionDock {
  Q_OBJECT
 public:
  explicit GraspTableDock(QWidget* parent);
  void setSession(Session* s) override;
  widgets::GraspTable* table() const { return table_; }

 private:
  widgets::GraspTable* table_;
};

class VelocityDock : public SessionDock {
  Q_OBJECT
 public:
  explicit VelocityDock(QWidget* parent);
  void setSession(Session* s) override;
  widgets::VelocityPlot* plot() const { return plot_; }

 private:
  widgets::VelocityPlot* plot_;
};

class TrajectoryDock : public SessionDock {
  Q_OBJECT
 public:
  explicit TrajectoryDock(QWidget* parent);
  void setSession(Session* s) override;
  widgets::TrajectoryPlot* plot() const { return plot_; }

 private:
  widgets::TrajectoryPlot* plot_;
};

/// Tracking of the current frame (status, window entry applied, attempts, search,
/// translation method and diagnostics, the tracking window table) above the
/// tracking status per frame of the kept history (double click: go to that frame).
class TrackingDock : public SessionDock {
  Q_OBJECT
 public:
  explicit TrackingDock(QWidget* parent);
  void setSession(Session* s) override;
  widgets::TrackingView* view() const { return view_; }
  QTableWidget* historyTable() const { return table_; }
  void refresh();

 private:
  QLabel* summary_;
  widgets::TrackingView* view_;
  QTableWidget* table_;
};

class ParameterDock : public SessionDock {
  Q_OBJECT
 public:
  explicit ParameterDock(QWidget* parent);
  void setSession(Session* s) override;
  widgets::ParameterPanel* panel() const { return panel_; }

 private:
  widgets::ParameterPanel* panel_;
};

class LogDock : public SessionDock {
  Q_OBJECT
 public:
  explicit LogDock(QWidget* parent);
  void setSession(Session* s) override;
  widgets::LogView* view() const { return view_; }

 private:
  widgets::LogView* view_;
};

}  // namespace gw::app
