#pragma once
// The plots of the robustness experiments, from the plain result structs
// of core/pipeline/robustness_sweep.hpp and search_robustness.hpp:
//  closed loop: convergence rate (%) against image noise (one graph per lambda), the
//  histogram of frames to converge, start poses (x, y offset in mm) coloured by outcome;
//  grasp search: success rate (%) and median quality against noise (one graph per blur).
#include <QWidget>
#include <vector>

#include "pipeline/robustness_sweep.hpp"
#include "pipeline/search_robustness.hpp"

class QCustomPlot;

namespace gw::widgets {

class RobustnessPlots : public QWidget {
  Q_OBJECT
 public:
  explicit RobustnessPlots(QWidget* parent = nullptr);
  /// `start_xy_m`: the scene's start position, from which the start offsets are drawn.
  void showClosedLoop(const std::vector<RobustnessSetting>& table, const std::vector<SweepRun>& runs,
                      double start_x_m, double start_y_m);
  void showSearch(const std::vector<SearchSetting>& table);
  void clear();

  QCustomPlot* ratePlot() const { return rate_; }
  QCustomPlot* framesPlot() const { return frames_; }
  QCustomPlot* startsPlot() const { return starts_; }
  /// Writes the three plots side by side; PDF when the path ends in .pdf, else PNG.
  bool exportTo(const QString& path) const;

 private:
  QCustomPlot* rate_ = nullptr;
  QCustomPlot* frames_ = nullptr;
  QCustomPlot* starts_ = nullptr;
};

}  // namespace gw::widgets
