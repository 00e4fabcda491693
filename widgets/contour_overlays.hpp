#pragma once
// Overlay layers of the contour representation (thesis 4.3-4.4) and of the
// Contour dock's own view; they only read the plain result structs
// (pipeline/contour_representation.hpp), the algorithms are in core/.
//   "polygon"        polygonal approximation: edges and vertices (GA / optimal / DP)
//   "spline_curve"   the B-spline, densely sampled
//   "spline_control" its control polygon and control points
//   "spline_breaks"  break locations of the last refinement that split spans
//   "object_contours" the selected object's contours alone (external green, holes orange)
//   "sample_indices" the m-sampled points with their index every `label_every` points
//   "normals"        outward normals at the m-sampled points
#include <functional>

#include "pipeline/frame_result.hpp"
#include "widgets/overlay.hpp"

namespace gw::widgets {

/// Appends the representation layers whose id `visible` accepts.
void addContourRepresentationLayers(std::vector<OverlayLayer>& out, const ContourRepresentationResult& r,
                                    const ObjectDescription& obj,
                                    const std::function<bool(const QString&)>& visible);

/// The selected object's own layers for the Contour dock (ids above).
void addObjectContourLayers(std::vector<OverlayLayer>& out, const ObjectDescription& obj, int label_every,
                            double normal_length_px);

/// Every shape point (and Rect / Image rectangle) moved by -origin_px.
void translateLayers(std::vector<OverlayLayer>& layers, QPointF origin_px);

}  // namespace gw::widgets
