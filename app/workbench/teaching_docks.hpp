#pragma once
// Teaching mode: the Teaching dock, where two grasp points are
// dragged along the contours of the teaching object (TeachingModel) and the
// core's PairInspection is shown live (k-neighbourhoods and alpha, normals,
// friction cones and beta, grasp line, centroid and gamma, each criterion
// against its threshold, the quality and its terms, fits-gripper), with
// sliders for the criteria and gripper parameters (undoable edits through
// the Session, the same parameters as the parameter panel), and "would it hold?":
// the execution simulator closing the jaws on the pair (execution_request.hpp's
// simulatePair, updated with every move of a point); and the Quality
// map dock (the map of every pair, computed off the GUI thread; clicking a
// cell places the two teaching points through the TeachingModel).
#include <QElapsedTimer>
#include <QPointer>
#include <memory>

#include "docks.hpp"
#include "grasp/pair_inspection.hpp"
#include "grasp/quality_map.hpp"
#include "widgets/verdict_view.hpp"

class QComboBox;
class QSlider;
class QSplitter;
class QSpinBox;
class QThread;
class QTimer;
class QToolButton;

namespace gw::widgets {
class TeachingView;
class QualityMapPlot;
}  // namespace gw::widgets

namespace gw::app {

class TeachingDock : public SessionDock {
  Q_OBJECT
 public:
  explicit TeachingDock(QWidget* parent);
  void setSession(Session* s) override;
  widgets::TeachingView* view() const { return view_; }
  widgets::VerdictView* verdict() const { return verdict_; }
  /// The inspection shown (nullopt without an object).
  const std::optional<PairInspection>& inspection() const { return inspection_; }
  /// Wall time (ms) of the last verdict update (inspection + overlays + text).
  double lastUpdateMs() const { return last_update_ms_; }
  QSlider* slider(const QString& parameter) const;
  /// Re-evaluates and redraws now (normally on a model or parameter change).
  void updateVerdict();

 private:
  void setVerdict(widgets::Verdict v);  ///< repaints only when it changed
  void setVerdictMessage(const QString& text);
  void buildSliders(QWidget* box);
  void syncSliders();
  void onImageChanged();
  widgets::TeachingView* view_ = nullptr;
  QLabel* source_ = nullptr;
  widgets::VerdictView* verdict_ = nullptr;
  QToolButton* draw_ = nullptr;
  QSplitter* split_ = nullptr;
  std::map<QString, QSlider*> sliders_;
  std::map<QString, QLabel*> slider_values_;
  std::vector<QPointF> draft_;
  std::optional<PairInspection> inspection_;
  double last_update_ms_ = 0;
  cv::Mat shown_image_;  ///< the image last converted for the view
};

class QualityMapDock : public SessionDock {
  Q_OBJECT
 public:
  explicit QualityMapDock(QWidget* parent);
  ~QualityMapDock() override;
  void setSession(Session* s) override;
  widgets::QualityMapPlot* plot() const { return plot_; }
  /// A computation is running or queued.
  bool computing() const { return worker_ != nullptr || dirty_; }
  /// Pairs coloured by robust success (evaluation/success_map.hpp, computed on the
  /// map's worker thread after the map) instead of quality; a panel state.
  bool colourBySuccess() const;
  void setColourBySuccess(bool on);

 signals:
  void mapReady();

 private:
  void request();
  void start();
  widgets::QualityMapPlot* plot_ = nullptr;
  QSpinBox* samples_ = nullptr;
  QComboBox* colour_ = nullptr;
  QPointer<QThread> worker_;
  QTimer* debounce_ = nullptr;
  bool dirty_ = false;
  bool stale_ = false;  ///< a request was skipped while hidden
};

}  // namespace gw::app
