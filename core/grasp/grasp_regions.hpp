#pragma once
// Step 1 of the grasp search (grasp_search.hpp): grasp regions from the
// curvature of one contour. Internal to core/grasp.
#include <vector>

#include "grasp/grasp.hpp"

namespace gw {

/// Regions of `curv` (deg, index-aligned with the contour): runs of points with
/// alpha_i >= alpha_deg, closed when the accumulated bending (or excess) reaches
/// its limit (grasp_search.hpp, step 1); a point with curv < 0 is never in a region.
std::vector<GraspRegion> regionsFromCurvature(int contour_index, const std::vector<double>& curv,
                                              const std::vector<cv::Point2d>& nrm,
                                              const std::vector<int>& sign, double spacing, int k,
                                              const GraspParams& prm);

}  // namespace gw
