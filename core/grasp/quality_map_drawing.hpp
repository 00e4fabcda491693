#pragma once
// Drawing of a quality map (quality_map.hpp) as an image: a separate helper
// reading the plain result struct (used by `grasp-cli qualitymap --png`).
//
// Cell (row r, column c) = pair (sample r, sample c), r down, c right. Stable
// pairs: colour map of the quality normalised over the stable cells (bright
// yellow = lowest quality = best, dark blue = worst stable). Failing pairs: a
// grey level per first failed criterion (kFailShadeGray, alpha1 darkest). Block
// boundaries (external contour | holes) white lines. Marks: every searched grasp
// a white circle, the search's selection a red cross, the exhaustive optimum a
// green square (both symmetric cells marked).
#include <array>
#include <opencv2/core.hpp>

#include "grasp/quality_map.hpp"

namespace gw {

/// Grey level (0-255) of a failing cell, indexed by PairLabel (Stable and SamePoint unused).
inline constexpr std::array<int, 9> kFailShadeGray = {0, 30, 50, 85, 110, 150, 190, 215, 15};

/// BGR image of the map, `cell_px` pixels per cell (>= 1).
cv::Mat renderQualityMap(const QualityMap& map, int cell_px);

}  // namespace gw
