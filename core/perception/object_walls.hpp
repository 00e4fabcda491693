#pragma once
// The walls of a thick planar object (a prism: top face at height h above the floor, vertical
// walls), seen by a perspective camera (thesis 4.1, eqs. 4.14-4.17) from above. Segmentation
// finds the top face; a wall of the floor's own colour (Jacquard's white ladder on its light
// grey floor) is not told from the floor by colour, only by the edge where it meets the floor or
// the shadow beyond it. This step finds that edge and adds the walls.
//
// Model (pixels, image frame): a top-face outline point p has its base (floor) point at
//   b(p) = p + v(p),   v(p) = offset_px + convergence * (p - centre_px),
// with centre_px the top face's centroid. For a camera looking down from height Z, a top point
// at height h projects (Z - h) / Z times as far from the nadir point as its base:
// convergence = -h / Z (< 0: bases converge towards the nadir), offset_px = v(centre_px). The
// object's silhouette is the sweep of the top face from p to b(p): the union over t in [0, 1]
// of the faces p + t v(p) (sweepObject()).
//
// Evidence (mean directional gradient at the base outline): E = mean over the outline points p
// whose b(p) is not inside the mask (there the base is hidden under the top face) of
// |grad I(b(p)) . n(p)|, counted as 0 when b(p) lies within kWallEdgeClearancePx of the mask
// (no wall seen there); I is the gray image smoothed by a Gaussian of 1 px, n(p) the outline's
// unit normal at p (gray levels per px); at least 20 % of the outline points must count. The
// floor's level F = mean of |dI/du| and |dI/dv| over the pixels farther than max_offset_px + 4
// from the mask. Search: a coarse grid (2 px, k in 4 steps of max_convergence / 4; each offset
// component within +-max_offset_px, |offset| >= kMinWallOffsetPx, -max_convergence <= k <= 0),
// then a 1 px, 0.005 grid (which may reach 3 px beyond the coarse one)
// around each of its three best distinct candidates (a long bar fixes only the offset's
// component across it, so one optimum may fit one family of bars and not another). Of those,
// the strongest E whose way is clear: W / E <= max_edge_on_the_way, W = mean over the counted
// points of the strongest |grad I . n| on the way from 5 px past p to 3 px short of b(p) (a wall
// is flat up to its base; a shadow's far edge, also sharp, has the base edge on its way). The
// walls are added when E / F >= min_evidence_ratio, the way is clear, and the base edge is a
// step: S = sum of |grad I(b) . n| / sum of the mean of |grad I(b +- 3 n) . n| (the flanks) >=
// min_sharpness (a blurred step's gradient is gone 3 px away; a shadow's penumbra is a ramp,
// S ~ 1).
//
// Measured on jacquard_dev: the ladder views give E / F = 15-20, S = 3.6-4.2, W / E = 0.2-0.3
// (mask IoU 0.96-0.97 on all five); the caps, whose walls the colour distance already holds,
// have no candidate with a clear way. A shadow's far edge parallel to the outline with nothing
// on its way (a flat object's sharp shadow, offset at k ~ 0) can still be taken for a base:
// the grid keeps k <= 0 (a shadow from a light at the camera diverges from the nadir, k > 0).
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/enum_table.hpp"
#include "perception/object_description.hpp"

namespace gw {

/// When the walls are searched: never, on colour images only (real photographs and renders;
/// the simulated and lab scenes' gray images are of flat objects, and their path stays as
/// cheap as the thesis's), or on every image.
enum class ObjectWallsMode { Off, Auto, On };
inline constexpr auto kObjectWallsModeTable = makeEnumTable<ObjectWallsMode>(
    "object_walls",
    {{ObjectWallsMode::Off, "off"}, {ObjectWallsMode::Auto, "auto"}, {ObjectWallsMode::On, "on"}});
constexpr const auto& enumTable(ObjectWallsMode) { return kObjectWallsModeTable; }
inline std::string toString(ObjectWallsMode m) { return enumName(m); }  ///< "off", "auto", "on"

inline constexpr double kWallEdgeClearancePx = 4.0;  ///< base points nearer the mask do not count
inline constexpr double kMinWallOffsetPx = 5.0;      ///< smaller offsets: the top face's own edge

struct ObjectWallsParams {
  ObjectWallsMode mode = ObjectWallsMode::Auto;
  double min_evidence_ratio = 10.0;  ///< E / F needed to add the walls
  double max_offset_px = 24.0;       ///< largest offset component of the coarse grid, px
  double max_convergence = 0.08;     ///< largest h / Z searched
  double min_sharpness = 2.0;        ///< S needed to add the walls (a step, not a penumbra)
  double max_edge_on_the_way = 0.5;  ///< largest W / E of a candidate (its way to the base clear)
};

/// What the search found (plain result: the viewers and the JSON read it).
struct ObjectWallsResult {
  bool searched = false;        ///< the search ran (mode, image, object)
  bool applied = false;         ///< the walls were added to the mask
  cv::Point2d offset_px{0, 0};  ///< v(centre_px), px
  double convergence = 0;       ///< k = -h / Z
  cv::Point2d centre_px{0, 0};  ///< the top face's centroid, px
  double evidence = 0;          ///< E, gray / px
  double floor_gradient = 0;    ///< F, gray / px
  double evidence_ratio = 0;    ///< E / F
  double edge_on_the_way = 0;   ///< W / E
  double sharpness = 0;         ///< S
  int added_px = 0;             ///< pixels the walls added to the mask
  cv::Rect roi_px;              ///< region searched (object box + margin) and swept
  /// Top-face outline points (at most ~300, evenly along the outline) the base edge was read
  /// at, px: b(p) = p + wallOffsetAt(p) is their base (the viewers draw both).
  std::vector<cv::Point2d> top_outline_px;
  std::string message;  ///< e.g. "walls: swept by (-2, 12) px, k -0.035, edge 20.4x floor"
};

/// v(p) of the model above.
inline cv::Point2d wallOffsetAt(const ObjectWallsResult& w, const cv::Point2d& p) {
  return w.offset_px + w.convergence * (p - w.centre_px);
}

/// Searches the walls of `object` (its contours, top face) in `gray` (8-bit), `mask` being the
/// segmentation (255 = object) the contours came from. Does not change the mask.
ObjectWallsResult findObjectWalls(const cv::Mat1b& gray, const cv::Mat1b& mask,
                                  const ObjectDescription& object, const ObjectWallsParams& params);

/// ORs into `mask` the sweep of its object pixels within `roi` from p to p + v(p) (the model
/// above); returns the number of pixels added.
int sweepObject(cv::Mat1b& mask, const cv::Rect& roi, const ObjectWallsResult& walls);

}  // namespace gw
