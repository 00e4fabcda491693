#pragma once
// Overlay layers of the real-image segmentation steps, built from the plain PerceptionResult:
//  "background": the border model's background surface b_c(u, v) (background_model.hpp step 2),
//                as the colour it models (L*a*b* -> sRGB; gray: L);
//  "distance":   the border model's distance image D (step 4), in units of the threshold t:
//                transparent below t / 4, blue to cyan up to t, yellow at t to red at 3 t;
//  "walls":      the walls step (perception/object_walls.hpp): the top face's outline points p
//                and their base points b(p) = p + v(p), a segment for every 4th, and the model's
//                figures at the top-left of the searched region.
// Each adds nothing when its step did not run (threshold path; walls not searched or not found).
#include "perception/perception.hpp"
#include "widgets/overlay.hpp"

namespace gw::widgets {

void addBackgroundShapes(OverlayLayer& layer, const PerceptionResult& per);
void addDistanceShapes(OverlayLayer& layer, const PerceptionResult& per);
void addWallShapes(OverlayLayer& layer, const PerceptionResult& per);

/// The distance image's colour (ARGB, premultiplied) for D = `ratio` x t.
QRgb distanceColour(double ratio);

}  // namespace gw::widgets
