#pragma once
// Object assembly after the floor model's graph cut (floor_segmentation.hpp): the cut labels
// pixels, and a thin object whose outline fades into the floor at a joint (a towel rack's bar
// end at its knob, a wall cup's neck) comes out as several pieces a few pixels apart. The
// object hypothesis is the group, not the piece:
//
//   pieces (8-connected components of the cut's object mask of at least min_piece_area_px2)
//   whose nearest pixels lie at most
//   g = join_gap_px apart belong to one object (single linkage). Each group is made one
//   silhouette by joining its pieces along a minimum spanning tree of their nearest-point
//   distances (Kruskal; distances <= g only). The bridge of a link is the convex hull of the
//   two pieces' pixels within |a - b| / 2 + w of the midpoint of their nearest pixels a, b, with
//   w = min(g, 2 max(1, min(r_i, r_j))) and r a piece's largest inscribed radius (the maximum of
//   its Euclidean distance transform): a bar's broken end continues at the bar's width, and a
//   wire meeting a disc gets a wire's bridge, not a disc's.
//
// Pieces farther apart than g stay separate objects (each reported with its own grasp). A piece
// cut by the image border is never joined to a whole one (nor its group to a whole group): a
// whole object next to a cut one stays whole and selectable. g = 0: the cut's mask unchanged.
#include <opencv2/core.hpp>
#include <vector>

namespace gw {

struct FloorPiecesParams {
  /// g: largest gap between two pieces of one object, px (working resolution). Chosen on the
  /// Jacquard dev views (docs/segmentation.md, "Pieces of one object").
  int join_gap_px = 16;
  /// Pieces smaller than this are speckle (the smallest object perception keeps,
  /// min_object_area_px2): they neither join nor are joined, px^2 (working resolution).
  double min_piece_area_px2 = 100.0;
};

/// One bridge drawn: the pieces' nearest pixels and the bridge's width.
struct PieceBridge {
  cv::Point a, b;     ///< nearest pixels of the two pieces, px
  double gap_px = 0;  ///< |a - b|
  int width_px = 0;   ///< w of the model above, px
};

/// The bridges of the model above for `mask` (255 = object), in the order drawn. Deterministic.
std::vector<PieceBridge> pieceBridges(const cv::Mat1b& mask, const FloorPiecesParams& params);

/// Draws the bridges into `mask` (in place); returns how many were drawn.
int joinNearbyPieces(cv::Mat1b& mask, const FloorPiecesParams& params);

}  // namespace gw
