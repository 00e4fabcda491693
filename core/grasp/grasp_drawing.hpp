#pragma once
// Drawing of grasp-search results on an image (a separate helper reading the
// plain result structs; the algorithms never draw). Used by `grasp-cli search
// --overlay` and available to viewers.
//
// Conventions (thesis fig. 5.6): a squeezing grasp is drawn as two arrows
// pointing towards each other (fingers closing on the object), an expansion
// grasp as two arrows pointing away from each other (fingers opening).
#include <opencv2/core.hpp>

#include "grasp/grasp.hpp"

namespace gw {

struct GraspDrawOptions {
  bool contours = true;         ///< external contour green, holes cyan
  bool regions = true;          ///< grasp regions thick orange, with their normals
  bool all_grasps = false;      ///< every ranked grasp, thin (stable grey, unstable dark red)
  int max_grasps = 20;          ///< cap for all_grasps
  bool selected = true;         ///< the selected grasp, red arrows
  double arrow_length_px = 18;  ///< length of the finger arrows
};

/// Returns a BGR copy of `image` (gray or colour, any depth) for drawing on.
cv::Mat toBgrCanvas(const cv::Mat& image);

/// Draws one grasp: the grasp segment and the two finger arrows of its type.
void drawGrasp(cv::Mat& bgr, const Grasp& g, const cv::Scalar& color, int thickness = 2,
               double arrow_length_px = 18);

/// Draws contours, regions and grasps of a search on `obj` into `bgr` (CV_8UC3).
void drawGraspSearch(cv::Mat& bgr, const ObjectDescription& obj, const GraspSearchResult& r,
                     const GraspDrawOptions& opt = {});

}  // namespace gw
