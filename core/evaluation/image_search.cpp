#include "evaluation/image_search.hpp"

#include "grasp/full_resolution.hpp"
#include "grasp/grasp_search.hpp"

namespace gw {

ImageSearchSettings ImageSearchSettings::fromParameters(const ParameterSet& set) {
  return {PerceptionParams::fromParameters(set), GraspParams::fromParameters(set),
          ExecutionParams::fromParameters(set), RobustRankingParams::fromParameters(set)};
}

GraspSearchResult searchPerceived(const cv::Mat& image, const PerceptionResult& per,
                                  const ImageSearchSettings& s) {
  GraspSearchResult search;
  const ObjectDescription* obj = per.selectedObject();
  if (!obj) {
    search.status = GraspSearchStatus::NoObject;
    search.message = per.message;
    return search;
  }
  search = GraspSearch(s.grasp).search(*obj);
  rankByRobustSuccess(search, *obj, s.grasp, s.execution, s.ranking);
  const FullResolutionRefinement fr = refineAtFullResolution(image, per, s.perception, s.grasp, search);
  if (!fr.message.empty()) search.message += "; " + fr.message;
  return search;
}

}  // namespace gw
