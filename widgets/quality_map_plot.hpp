#pragma once
// The quality map (grasp/quality_map.hpp) as a QCustomPlot heat map
// (QCPColorMap): column = sample of the second grasp point, row (upwards) = sample
// of the first, both along the contours laid end to end (block lines between the
// external contour and the holes). Stable pairs are coloured by quality
// (yellow = lowest = best, blue = worst stable); failing pairs are grey, one
// level per FIRST failed criterion (legend below the plot). Marks: the searched
// grasps (white circles), the search's selection (red cross), the exhaustive
// optimum (green square). Clicking a cell emits pairClicked with both points.
// With a success map (evaluation/success_map.hpp) every pair is coloured by its
// robust success instead (yellow = always holds, purple = never; grey where not
// computed: the grid's diagonal).
#include <QWidget>
#include <memory>

#include "evaluation/success_map.hpp"
#include "grasp/quality_map.hpp"

class QCustomPlot;
class QCPColorMap;
class QLabel;

namespace gw::widgets {

class QualityMapPlot : public QWidget {
  Q_OBJECT
 public:
  explicit QualityMapPlot(QWidget* parent = nullptr);
  /// Shows `map` (nullptr: nothing); `status` replaces the summary (e.g. "computing...").
  void setMap(std::shared_ptr<const QualityMap> map);
  void setStatus(const QString& status);
  /// Colours the pairs by `success` (computed on the map shown); nullptr: by quality.
  void setSuccess(std::shared_ptr<const SuccessMap> success);
  const SuccessMap* success() const { return success_.get(); }
  /// The value of cell (row, column) as drawn: the normalised quality of a stable pair
  /// in [0, 1] or 1 + label + 0.5 of a failing one; with a success map 1 - P(holds),
  /// 8.5 where it is not computed.
  double cellValue(int row, int column) const;
  /// Marks the pair shown in teaching mode (both symmetric cells), none when a point is invalid.
  void setCurrentPair(LocationCoord p1, LocationCoord p2);
  const QualityMap* map() const { return map_.get(); }
  QCustomPlot* plot() const { return plot_; }
  QString summary() const;
  /// The pair of the cell under the plot position `pos` (widget px of plot()); false outside.
  bool pairAt(QPointF pos, LocationCoord* p1, LocationCoord* p2) const;

 signals:
  void pairClicked(gw::LocationCoord p1, gw::LocationCoord p2);

 private:
  void rebuild();
  QCustomPlot* plot_ = nullptr;
  QCPColorMap* cmap_ = nullptr;
  QLabel* info_ = nullptr;
  QLabel* legend_ = nullptr;
  std::shared_ptr<const QualityMap> map_;
  std::shared_ptr<const SuccessMap> success_;
  QString legend_quality_;
  double lo_ = 0, hi_ = 1;  ///< quality range of the stable pairs shown
  LocationCoord cur1_{-1, -1}, cur2_{-1, -1};
};

}  // namespace gw::widgets
