#pragma once
// The "ground_truth" overlay layer of a benchmark view (drawing only: it reads the
// benchmark's plain rectangles, core/evaluation): every ground-truth rectangle
// (opening_px x jaw_px, green), the predictions ranked 2..k (orange) and the first-
// ranked prediction (red, thick, labelled "#1"), both as the rectangle metric scores
// them (opening_px x across_ratio * opening_px, grasp_metric.hpp). Jaw sides (across
// the closing direction) are drawn thicker. Image px, angles deg from +u towards +v.
#include <vector>

#include "grasp/grasp_rectangle.hpp"
#include "widgets/overlay.hpp"

namespace gw::widgets {

/// The corners of `r` with `across_px` across the closing direction, in RotatedRect::points order.
QVector<QPointF> rectangleCorners(const GraspRectangle& r, double across_px);

OverlayLayer groundTruthLayer(const std::vector<GraspRectangle>& truths,
                              const std::vector<GraspRectangle>& predictions, double across_ratio = 0.5);

}  // namespace gw::widgets
