#pragma once
// Segmentation of a colour image of objects on one textured floor, as one model:
//   the floor model (floor_model.hpp: colour with its illumination gradient, fitted on the
//   image border; texture statistics; the shadow test: darker floor of the floor's
//   chromaticity) gives every pixel its distance D from "floor or shadow", and a graph cut
//   (floor_cut.hpp: Gaussian floor against a flat object likelihood, GrabCut's
//   contrast-sensitive edge term) labels the image. Object = not floor, not shadow: an object
//   of several colours comes out whole, a thin bar whose outline is an edge survives, and an
//   object of the floor's brightness is found when its chromaticity or texture differs.
#include <opencv2/core.hpp>
#include <string>

#include "perception/floor_cut.hpp"
#include "perception/floor_model.hpp"
#include "perception/floor_pieces.hpp"

namespace gw {

struct FloorSegmentationParams {
  FloorModelParams model;
  FloorCutParams cut;
  FloorPiecesParams pieces;  ///< the object assembly after the cut (floor_pieces.hpp)
  // Parameters (group "perception"): border_fraction, floor_smoothing_sigma_px,
  // texture_radius_px, texture_weight, texture_tolerance, shadow_min_ratio,
  // object_threshold_sigma, cut_smoothness, cut_margin_px, cut_coarse_resolution_mp, join_gap_px.
};

struct FloorSegmentationResult {
  FloorModel model;            ///< the floor surface, D, the shadow layer
  cv::Mat1b mask;              ///< 255 = object (the graph cut's labels, nearby pieces joined)
  int bridges = 0;             ///< pieces joined into their object (floor_pieces.hpp)
  double threshold_sigma = 0;  ///< t used
  std::string message;         ///< the model's figures
};

/// Fits the floor model on `image` and cuts it. Empty image: empty result.
FloorSegmentationResult segmentByFloorModel(const cv::Mat& image, const FloorSegmentationParams& params);

}  // namespace gw
