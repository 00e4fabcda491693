#pragma once
// The gray-level histogram of an image (thesis 4.2.2) with the smoothed
// histogram of the valley method, the chosen threshold and the two detected
// modes; left or right image selectable.
#include <QWidget>
#include <memory>
#include <nlohmann/json.hpp>

#include "pipeline/frame_result.hpp"

class QCustomPlot;
class QComboBox;
class QLabel;

namespace gw::widgets {

class HistogramPlot : public QWidget {
  Q_OBJECT
 public:
  explicit HistogramPlot(QWidget* parent = nullptr);
  void setFrame(std::shared_ptr<const FrameResult> f);
  int side() const { return side_; }
  void setSide(int side);
  QCustomPlot* plot() const { return plot_; }
  int shownThreshold() const { return shown_threshold_; }  ///< tests
  QString infoText() const;                                ///< the caption above the plot (tests)
  nlohmann::json saveState() const { return {{"side", side_}, {"log", log_}}; }
  void restoreState(const nlohmann::json& j);

 private:
  void rebuild();
  QCustomPlot* plot_ = nullptr;
  QComboBox* side_box_ = nullptr;
  QLabel* info_ = nullptr;
  std::shared_ptr<const FrameResult> frame_;
  int side_ = 0;
  bool log_ = false;
  int shown_threshold_ = -1;
};

}  // namespace gw::widgets
