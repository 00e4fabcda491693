#pragma once
// The grasp search as a filter component (thesis fig. 3.6, "grasp search and
// tracking" without the tracking part): input port "perception"
// (PerceptionResult), output port "search" (GraspSearchResult) computed on the
// selected object. Parameters: GraspParams::specs() (group "grasp").
#include "architecture/component.hpp"
#include "grasp/grasp_search.hpp"
#include "perception/perception.hpp"

namespace gw {

class GraspSearchFilter : public Filter {
 public:
  explicit GraspSearchFilter(std::string name = "grasp_search");
  std::vector<PortSpec> inputs() const override;
  std::vector<PortSpec> outputs() const override;
  void process(Ports& ports) override;
};

/// Search on the selected object of a perception result (status NoObject when none).
GraspSearchResult searchSelected(const PerceptionResult& perception, const GraspParams& params);

}  // namespace gw
