#include "evaluation/object_grasps.hpp"

#include "grasp/grasp_search.hpp"

namespace gw {

namespace {

void takeSearch(const GraspSearchResult& s, ObjectGrasp& row) {
  row.status = s.status;
  row.message = s.message;
  row.has_grasp = !s.grasps.empty();
  if (row.has_grasp) row.grasp = s.grasps.front();
}

}  // namespace

std::vector<ObjectGrasp> graspEveryObject(const PerceptionResult& per,
                                          const GraspSearchResult& selected_search, const GraspParams& grasp,
                                          const ExecutionParams& execution,
                                          const RobustRankingParams& ranking) {
  const std::vector<char> eligible = eligibleObjects(per);
  std::vector<ObjectGrasp> rows;
  for (std::size_t i = 0; i < per.objects.size(); ++i) {
    const ObjectDescription& o = per.objects[i];
    ObjectGrasp row;
    row.index = static_cast<int>(i);
    row.selected = row.index == per.selected;
    row.eligible = eligible[i] != 0;
    row.touches_border = o.external().touches_border;
    row.area_px2 = o.moments.area_px2;
    row.centroid_px = o.moments.centroid_px;
    if (row.selected) {
      takeSearch(selected_search, row);
    } else {
      GraspSearchResult s = GraspSearch(grasp).search(o);
      rankByRobustSuccess(s, o, grasp, execution, ranking);
      takeSearch(s, row);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace gw
