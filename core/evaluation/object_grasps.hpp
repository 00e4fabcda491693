#pragma once
// Every object the segmentation found, each with its own grasp: the batch search reports them
// all (grasp-cli search IMAGE... JSON "objects_found"), the selected one being the perception's
// choice (object_selection among the eligible objects: with the floor model, an object cut by
// the image border is not eligible when a whole one exists, perception.hpp eligibleObjects()).
#include <string>
#include <vector>

#include "evaluation/robust_ranking.hpp"
#include "grasp/grasp.hpp"
#include "perception/perception.hpp"

namespace gw {

struct ObjectGrasp {
  int index = -1;               ///< into PerceptionResult::objects
  bool selected = false;        ///< the perception's selected object
  bool eligible = false;        ///< selection may pick it (border rule)
  bool touches_border = false;  ///< its outline touches the image border
  double area_px2 = 0;
  cv::Point2d centroid_px{0, 0};
  GraspSearchStatus status = GraspSearchStatus::NoObject;
  std::string message;  ///< the search's message
  bool has_grasp = false;
  Grasp grasp;  ///< the object's first-ranked grasp (has_grasp)
};

/// One row per object of `per`, in its order. The selected object takes `selected_search` (the
/// search already run and ranked on it); every other object is searched with `grasp` and
/// ranked as the selected one is (rankByRobustSuccess with `execution` and `ranking`).
std::vector<ObjectGrasp> graspEveryObject(const PerceptionResult& per,
                                          const GraspSearchResult& selected_search, const GraspParams& grasp,
                                          const ExecutionParams& execution,
                                          const RobustRankingParams& ranking);

}  // namespace gw
