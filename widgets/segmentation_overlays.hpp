#pragma once
// Overlay layers of the colour-image segmentation's model (perception/floor_segmentation.hpp),
// built from the plain PerceptionResult:
//  "floor":    the floor model's surface f_c(x, y) (floor_model.hpp step 2), as the colour it
//              models (L*a*b* -> sRGB; gray: L*);
//  "distance": the distance D from floor or shadow (step 4), in units of the graph cut's t:
//              transparent below t / 4, blue to cyan up to t, yellow at t to red at 3 t;
//  "shadow":   the pixels the shadow test calls shadow (step 3) and the cut left floor, blue;
//  "object":   the graph cut's object labels (floor_cut.hpp), orange;
//  "walls":    the walls step (perception/object_walls.hpp): the top face's outline points p
//              and their base points b(p) = p + v(p), a segment for every 4th, and the model's
//              figures at the top-left of the searched region.
// Each adds nothing when its step did not run (threshold path; walls not searched or not found).
#include "perception/perception.hpp"
#include "widgets/overlay.hpp"

namespace gw::widgets {

void addFloorShapes(OverlayLayer& layer, const PerceptionResult& per);
void addDistanceShapes(OverlayLayer& layer, const PerceptionResult& per);
void addShadowShapes(OverlayLayer& layer, const PerceptionResult& per);
void addObjectLabelShapes(OverlayLayer& layer, const PerceptionResult& per);
void addWallShapes(OverlayLayer& layer, const PerceptionResult& per);

/// The distance image's colour (ARGB, premultiplied) for D = `ratio` x t.
QRgb distanceColour(double ratio);

}  // namespace gw::widgets
