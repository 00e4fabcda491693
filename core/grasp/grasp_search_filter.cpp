#include "grasp/grasp_search_filter.hpp"

namespace gw {

GraspSearchFilter::GraspSearchFilter(std::string name) : Filter(std::move(name)) {
  params_ = ParameterSet(GraspParams::specs());
}

std::vector<PortSpec> GraspSearchFilter::inputs() const {
  return {PortSpec::of<PerceptionResult>("perception", "objects found and the selected one")};
}

std::vector<PortSpec> GraspSearchFilter::outputs() const {
  return {
      PortSpec::of<GraspSearchResult>("search", "grasp regions, compatible pairs, ranked grasps, selection")};
}

void GraspSearchFilter::process(Ports& ports) {
  auto perception = ports.requireIn<PerceptionResult>("perception");
  ports.out<GraspSearchResult>("search", searchSelected(*perception, GraspParams::fromParameters(params_)));
}

GraspSearchResult searchSelected(const PerceptionResult& perception, const GraspParams& params) {
  const ObjectDescription* obj = perception.selectedObject();
  if (!obj) {
    GraspSearchResult r;
    r.status = GraspSearchStatus::NoObject;
    r.message =
        "no object selected by perception" + (perception.message.empty() ? "" : ": " + perception.message);
    return r;
  }
  return GraspSearch(params).search(*obj);
}

}  // namespace gw
