#pragma once
// The curvature function along a contour (thesis fig. 5.3): alpha_i in degrees
// (180 = flat) against the contour point index, the alpha threshold line, the
// grasp regions shaded and the selected grasp's points marked. Clicking a
// point emits pointClicked(contour, index) (cross-highlighting on the image);
// setHighlight() marks a point picked elsewhere.
#include <QWidget>
#include <memory>
#include <nlohmann/json.hpp>

#include "pipeline/frame_result.hpp"

class QCustomPlot;
class QCPItemTracer;
class QCPGraph;
class QComboBox;
class QLabel;

namespace gw::widgets {

class CurvaturePlot : public QWidget {
  Q_OBJECT
 public:
  explicit CurvaturePlot(QWidget* parent = nullptr);
  /// Shows the left search of `f`; alpha_deg = threshold line; selected = grasp index (-1 = the search's).
  void setFrame(std::shared_ptr<const FrameResult> f, double alpha_deg, int selected_grasp);
  void setHighlight(int contour, int index);
  double alphaDeg() const { return alpha_deg_; }  ///< the threshold line drawn (deg)
  int contour() const { return contour_; }
  QCustomPlot* plot() const { return plot_; }
  int pointCount() const;  ///< points of the shown curve (tests)
  nlohmann::json saveState() const;
  void restoreState(const nlohmann::json& j);

 signals:
  void pointClicked(int contour, int index);

 private:
  void rebuild();
  void updateContourBox(const GraspSearchResult* gs);
  void addRegionShading(const GraspSearchResult& gs, int n);
  void addSelectionAndTracer(const GraspSearchResult& gs, QCPGraph* curve, int n);
  QCustomPlot* plot_ = nullptr;
  QComboBox* contour_box_ = nullptr;
  QLabel* info_ = nullptr;
  QCPItemTracer* tracer_ = nullptr;
  std::shared_ptr<const FrameResult> frame_;
  double alpha_deg_ = 160;
  int selected_ = -1;
  int contour_ = 0;
  int hl_contour_ = -1, hl_index_ = -1;
};

}  // namespace gw::widgets
