#pragma once
// The Contour dock (the design card's contour viewer, thesis 4.3-4.5): the
// selected object's contours on their own with the chosen representation
// (widgets::ContourViewer), the method and the "contour" parameters (edits go
// through the Session's undo stack like the parameter panel's), the errors
// (E2, Einf, Eo, n_d; for the spline its control points, accuracy and
// iterations) and, for the GA, the fitness per generation (best and mean)
// updated while the GA runs in the engine's thread. It only listens to the
// Session; its coordinate choice, splitters and view are saved in sessions.
#include "docks.hpp"

class QComboBox;
class QCustomPlot;
class QSplitter;

namespace gw::widgets {
class ContourViewer;
}

namespace gw::app {

class ContourDock : public SessionDock {
  Q_OBJECT
 public:
  explicit ContourDock(QWidget* parent);
  void setSession(Session* s) override;

  widgets::ContourViewer* viewer() const { return viewer_; }
  QComboBox* methodBox() const { return method_; }
  QComboBox* coordinatesBox() const { return coords_; }
  QLabel* errorsLabel() const { return errors_; }
  QCustomPlot* fitnessPlot() const { return plot_; }
  widgets::ParameterPanel* panel() const { return panel_; }
  void refresh();

 private:
  void showFitness(const QVector<double>& best, const QVector<double>& mean);
  void showResult(const FrameResult& f);
  nlohmann::json saveState() const;
  void restoreState(const nlohmann::json& j);

  QComboBox* method_;
  QComboBox* coords_;
  QLabel* errors_;
  widgets::ContourViewer* viewer_;
  QCustomPlot* plot_;
  widgets::ParameterPanel* panel_;
  QSplitter* split_;
  QSplitter* right_;
};

}  // namespace gw::app
