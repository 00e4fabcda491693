#pragma once
// The search of one perceived image, as grasp-cli search, its batch and the Python module's
// search() run it: the selected object's grasp search (thesis 5.2.7, alg. 5.1), the mechanics
// preset's re-ranking by robust success (robust_ranking.hpp) and, on an image perceived at a
// working resolution, the selected grasp's points refined on the full image
// (grasp/full_resolution.hpp).
#include <opencv2/core.hpp>

#include "common/parameters.hpp"
#include "evaluation/robust_ranking.hpp"
#include "grasp/grasp.hpp"
#include "perception/perception.hpp"

namespace gw {

/// Everything the search of one image is computed with (each part from its own parameters).
struct ImageSearchSettings {
  PerceptionParams perception;
  GraspParams grasp;
  ExecutionParams execution;    ///< mechanics preset: the simulator
  RobustRankingParams ranking;  ///< mechanics preset: K and samples

  /// Each part from `set` (InvalidParameter as each part's fromParameters).
  static ImageSearchSettings fromParameters(const ParameterSet& set);
};

/// The grasps of `per`'s selected object of `image` (the full-size input `per` was perceived
/// from). Nothing selected: status NoObject with the perception's message. The refinement's
/// message, when it says something, is appended to the result's message after "; ".
GraspSearchResult searchPerceived(const cv::Mat& image, const PerceptionResult& per,
                                  const ImageSearchSettings& settings);

}  // namespace gw
