#pragma once
// The generic object description of thesis 4.2.4 and 4.5.
//
// Image coordinates: u to the right, v DOWN, in pixels, origin at the centre of
// the top-left pixel. Orientation convention (thesis: "ordered clockwise"):
// every contour, external or hole, is stored so that the OBJECT lies on the
// RIGHT of the direction of travel as seen on the screen (v down). So the
// external contour runs clockwise on screen and a hole runs counter-clockwise
// on screen. With tangent t = p[i+1] - p[i], the outward normal (from the
// object into free space, for external contours and holes alike) is
// n = (t.y, -t.x) / |t|.
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace gw {

/// One contour of an object. `points` is the complete (smoothed) list of
/// contour points; `reference` holds the indices into `points` of the
/// m-sampled points (the "reference points" of the RRP coordinates).
struct Contour {
  std::vector<cv::Point2d> points;  ///< complete list, px, ordered (see above)
  std::vector<int> reference;       ///< indices into points of the m-sampled points, increasing
  bool external = true;             ///< false for a hole
  bool touches_border = false;      ///< some raw contour pixel lies on the image border
  /// Per point of `points` (same order), when not empty: its raw pixel lies on the
  /// image border, so that stretch of contour is the image frame, not an object edge
  /// (no finger can be placed there: grasp search keeps such points out of grasp regions).
  std::vector<bool> on_image_border;

  std::size_t size() const { return points.size(); }
};

/// Location coordinates (C, P) of a contour point (thesis 4.5).
struct LocationCoord {
  int contour = 0;  ///< C: index of the contour in the object's list
  int point = 0;    ///< P: index in the complete point list of contour C
  bool operator==(const LocationCoord&) const = default;
};

/// RRP coordinates (C, Ref, Interp) of a contour point (thesis 4.5).
struct RrpCoord {
  int contour = 0;  ///< C
  int ref = 0;      ///< index of the reference point in Contour::reference
  int interp = 0;   ///< number of complete-list points after that reference point
  bool operator==(const RrpCoord&) const = default;
};

/// Moments of the silhouette up to order 2, holes subtracted (thesis 5.2.5).
struct ShapeMoments {
  double area_px2 = 0;                  ///< m00
  cv::Point2d centroid_px;              ///< (m10/m00, m01/m00)
  double mu20 = 0, mu11 = 0, mu02 = 0;  ///< central moments, px^4
  /// Angle of the minimum-inertia axis (major axis of the best-fit ellipse),
  /// measured from +u towards +v, radians in (-pi/2, pi/2].
  double theta_min_rad = 0;
  double inertia_min = 0, inertia_max = 0;  ///< eigenvalues of the inertia tensor
};

/// A selected object: external contour first, then its holes (thesis 4.2.4).
struct ObjectDescription {
  std::vector<Contour> contours;
  ShapeMoments moments;
  cv::Rect bounding_box;  ///< of the external contour, px

  bool empty() const { return contours.empty(); }
  const Contour& external() const { return contours.front(); }

  /// Conversion between location and RRP coordinates; both directions are exact
  /// for points of the complete list. Throws std::out_of_range on bad indices.
  RrpCoord toRrp(const LocationCoord& loc) const;
  LocationCoord toLocation(const RrpCoord& rrp) const;
  const cv::Point2d& point(const LocationCoord& loc) const;
};

}  // namespace gw
