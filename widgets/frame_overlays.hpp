#pragma once
// Builds the image viewer's overlay layers from one FrameResult (drawing is
// separate from computing: this only reads the plain result structs).
// side 0 = left image (perception + grasp search + tracked grasp),
// side 1 = right image (perception + externally tracked grasp).
// Target, landmark and tracking-window layers: widgets/target_overlays.hpp.
// "selected": the search's selected (or the user's) grasp on a search frame, the
// tracker's grasp on a tracking frame; "regions", "pairs", "candidates" only while the
// contour is the one the (possibly earlier) search indexes.
#include <QPointF>
#include <deque>
#include <functional>
#include <optional>
#include <vector>

#include "pipeline/frame_result.hpp"
#include "widgets/overlay.hpp"

namespace gw::widgets {

struct OverlayOptions {
  int side = 0;
  int selected_grasp = -1;  ///< index into left_search.grasps to show as "selected"; -1 = the search's choice
  double finger_width_px = 9;
  double cone_half_angle_deg = 10;  ///< friction-cone half angle drawn at the fingers (beta threshold)
  /// Skips building layers that are hidden (the mask conversion is the costly one).
  std::function<bool(const QString&)> visible = [](const QString&) { return true; };
};

std::vector<OverlayLayer> buildOverlays(const FrameResult& f, const OverlayOptions& opt);

/// Trajectories of the grasp points over the given frames (fig. 6.10 style):
/// p1 and p2 paths of `side` (Polyline shapes), and one pair of square hollow Points
/// p1*, p2* per computed target (consecutive equal targets once) when known.
/// Frames [0, current] of `frames` are used.
OverlayLayer trajectoryLayer(const std::deque<std::shared_ptr<const FrameResult>>& frames, int current,
                             int side);

/// The contour point (px) of the selected object at (contour, index), if it exists.
std::optional<QPointF> contourPoint(const FrameResult& f, int side, int contour, int index);
/// Nearest contour point of the selected object to p_px within max_dist_px: {contour, index} or {-1, -1}.
std::pair<int, int> nearestContourPoint(const FrameResult& f, int side, QPointF p_px, double max_dist_px);

}  // namespace gw::widgets
