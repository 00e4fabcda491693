#pragma once
// The graph cut of the colour-image segmentation (floor_segmentation.hpp): a binary MRF over
// the pixels, object against "floor or shadow", solved exactly by max-flow (Boykov and
// Kolmogorov's algorithm, OpenCV's GCGraph, as in GrabCut: Rother, Kolmogorov and Blake 2004).
//
// Energy, labels l_p in {object, floor}:
//   E = sum_p U_p(l_p) + sum_{p~q, l_p != l_q} gamma / |p - q| exp(-beta |I_p - I_q|^2)
// with the data term from the floor model's distance D (sigmas, floor_model.hpp):
//   U_p(floor) = min(D_p, 3 t)^2 / 2,  U_p(object) = t^2 / 2,
// i.e. a Gaussian floor against a flat object likelihood that meet at D = t; and the
// contrast-sensitive Potts edge term of GrabCut over 8 neighbours: I is the smoothed L*a*b*,
// beta = 1 / (2 <|I_p - I_q|^2>) over the region. Across a strong edge a label change costs
// almost nothing, so a thin bar whose outline is an edge survives; along a weak edge (a shadow's
// penumbra, a floor blotch) it costs gamma.
// The graph covers the pixels within margin_px of a pixel with D > t / 2 (their bounding
// boxes, merged); the rest is floor.
#include <opencv2/core.hpp>

namespace gw {

struct FloorCutParams {
  // t and gamma: on the plateau of mean segmentation IoU over the Jacquard dev views (t 1.5-2.5,
  // gamma 150-800: 0.881-0.905), at its point that keeps a 25 px disc on a speckled floor and the
  // ladder's walls (docs/segmentation.md, "The graph cut's constants, swept").
  double object_threshold_sigma = 2.5;  ///< t: D where object and floor are equally likely, sigmas
  double smoothness = 400.0;            ///< gamma: cost of a label change along a flat edge (D^2 units)
  int margin_px = 12;                   ///< graph region around the candidate pixels, px
  /// Size of the coarse level of the coarse-to-fine cut (floor_cut_coarse.hpp), megapixels
  /// (0 = one cut at full resolution).
  double coarse_resolution_mp = 0.25;
};

/// The object mask (255 = object) of the energy above for the distance D and the features
/// `lab` (CV_32FC3, same size). Deterministic.
/// With coarse_resolution_mp > 0 and an image of at least 2.25 times that, solved coarse to fine
/// (floor_cut_coarse.hpp); else in one level (cutObjectsOneLevel).
cv::Mat1b cutObjects(const cv::Mat1f& distance, const cv::Mat3f& lab, const FloorCutParams& params);

/// The energy above solved at full resolution in one graph per region.
cv::Mat1b cutObjectsOneLevel(const cv::Mat1f& distance, const cv::Mat3f& lab, const FloorCutParams& params);

}  // namespace gw
