#pragma once
// The tracking stages as filters of the architecture (thesis fig. 3.6):
//
//  GraspTrackingFilter ("grasp search and tracking"): input "perception"
//    (PerceptionResult, its selected object), outputs "tracking"
//    (TrackingResult, every step) and "search" (GraspSearchResult, written
//    only on the steps where a search ran). Parameters: TrackingParams::specs()
//    (group "tracking") and GraspParams::specs() (group "grasp"): it contains
//    the grasp search, so do not put a GraspSearchFilter in the same composite.
//
//  ExternalGraspTrackingFilter ("external grasp tracking"): inputs "tracking"
//    (the left TrackingResult) and "perception" (the right PerceptionResult),
//    output "external" (ExternalTrackingResult). Parameters
//    external_translation_method (moments|homography, default moments as in
//    thesis table 5.13) and external_grasp_tolerance; the grasp evaluation
//    parameters are given with setGraspParams() (they belong to the other filter).
#include "architecture/component.hpp"
#include "perception/perception.hpp"
#include "tracking/grasp_tracker.hpp"

namespace gw {

class GraspTrackingFilter : public Filter {
 public:
  explicit GraspTrackingFilter(std::string name = "grasp_tracking");
  std::vector<PortSpec> inputs() const override;
  std::vector<PortSpec> outputs() const override;
  void process(Ports& ports) override;
  void reset() override { tracker_.reset(); }
  const GraspTracker& tracker() const { return tracker_; }

 private:
  GraspTracker tracker_;
};

class ExternalGraspTrackingFilter : public Filter {
 public:
  explicit ExternalGraspTrackingFilter(std::string name = "external_grasp_tracking");
  std::vector<PortSpec> inputs() const override;
  std::vector<PortSpec> outputs() const override;
  void process(Ports& ports) override;
  void setGraspParams(const GraspParams& p) { grasp_params_ = p; }

 private:
  GraspParams grasp_params_;
};

}  // namespace gw
