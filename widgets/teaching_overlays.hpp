#pragma once
// Overlay layers and the verdict of teaching mode, built from the core's
// PairInspection (grasp/pair_inspection.hpp): the viewer draws, it never
// evaluates. Layer ids: "teach_contours", "teach_neighbourhood" (p_{i-k}, p_i,
// p_{i+k} and alpha_i), "teach_normals" (outward normals, friction cones of
// half angle beta_deg around the inward finger direction, beta_i),
// "teach_line" (grasp line, centroid, perpendicular gamma), "teach_handles".
#include <QString>
#include <vector>

#include "grasp/pair_inspection.hpp"
#include "widgets/overlay.hpp"
#include "widgets/verdict_view.hpp"

namespace gw::widgets {

std::vector<OverlayLayer> teachingLayers(const ObjectDescription& obj, const PairInspection& in);
/// The polygon being drawn (open polyline and its vertices).
OverlayLayer polygonDraftLayer(const std::vector<QPointF>& vertices);

/// The verdict: each criterion green/red with value vs threshold, then the type and
/// opening, stable or why not, fits-gripper, the global quality and each term (weight x term).
Verdict verdictOf(const PairInspection& in, const GraspParams& params);

}  // namespace gw::widgets
