#include "tracking/tracking_filters.hpp"

namespace gw {

GraspTrackingFilter::GraspTrackingFilter(std::string name) : Filter(std::move(name)) {
  params_.add(TrackingParams::specs());
  params_.add(GraspParams::specs());
}

std::vector<PortSpec> GraspTrackingFilter::inputs() const {
  return {PortSpec::of<PerceptionResult>("perception", "object descriptions; the selected one is tracked")};
}

std::vector<PortSpec> GraspTrackingFilter::outputs() const {
  return {PortSpec::of<TrackingResult>("tracking", "tracked grasp, status and window"),
          PortSpec::of<GraspSearchResult>("search", "full search result, on the steps where a search ran")};
}

void GraspTrackingFilter::process(Ports& ports) {
  tracker_.setParams(TrackingParams::fromParameters(params_), GraspParams::fromParameters(params_));
  const auto perception = ports.requireIn<PerceptionResult>("perception");
  const ObjectDescription* obj = perception->selectedObject();
  GraspSearchResult search;
  TrackingResult r = tracker_.update(obj ? *obj : ObjectDescription{}, &search);
  if (!obj)
    r.message = "lost: " + (perception->message.empty() ? std::string("no object") : perception->message);
  if (r.searched) ports.out<GraspSearchResult>("search", std::move(search));
  ports.out<TrackingResult>("tracking", std::move(r));
}

ExternalGraspTrackingFilter::ExternalGraspTrackingFilter(std::string name) : Filter(std::move(name)) {
  params_.add({ParamSpec::choice("external_translation_method", "moments", {"moments", "homography"},
                                 "translation of the left grasp to the right image", "tracking"),
               ParamSpec::integer("external_grasp_tolerance", 1, 0, 7, "",
                                  "failed criteria accepted for the right-image grasp", "tracking")});
}

std::vector<PortSpec> ExternalGraspTrackingFilter::inputs() const {
  return {PortSpec::of<TrackingResult>("tracking", "grasp tracked on the left sequence"),
          PortSpec::of<PerceptionResult>("perception", "right-image object descriptions")};
}

std::vector<PortSpec> ExternalGraspTrackingFilter::outputs() const {
  return {PortSpec::of<ExternalTrackingResult>("external", "grasp on the right image with its evaluation")};
}

void ExternalGraspTrackingFilter::process(Ports& ports) {
  const auto left = ports.requireIn<TrackingResult>("tracking");
  const auto right = ports.requireIn<PerceptionResult>("perception");
  TrackingParams tp;
  tp.method = params_.getString("external_translation_method") == "homography" ? TranslationMethod::Homography
                                                                               : TranslationMethod::Moments;
  const auto translator = makeTranslator(tp);
  const ObjectDescription* obj = right->selectedObject();
  ExternalTrackingResult r =
      trackExternal(*left, obj ? *obj : ObjectDescription{}, *translator, grasp_params_,
                    static_cast<int>(params_.getInt("external_grasp_tolerance")));
  ports.out<ExternalTrackingResult>("external", std::move(r));
}

}  // namespace gw
