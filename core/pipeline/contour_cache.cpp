#include "pipeline/contour_cache.hpp"

namespace gw {

void ContourCache::represent(FrameResult& r, const ContourRepresentationParams& cp,
                             const ParameterSet& params, const ContourGaProgress& progress) {
  const ObjectDescription* obj = r.left_perception.selectedObject();
  if (cp.method == ContourMethod::None || !obj || obj->empty()) {
    r.contour.method = cp.method;
    return;
  }
  std::string key;
  for (const auto& sp : params.specs())
    if (sp.group == "contour") key += toString(params.value(sp.name)) + ";";
  for (const Contour& c : obj->contours)
    key.append(reinterpret_cast<const char*>(c.points.data()), c.points.size() * sizeof(cv::Point2d));
  if (key == key_) {
    r.contour = last_;
    r.contour.reused = true;
    return;
  }
  r.contour = representContours(*obj, cp, progress);
  r.timings.contour_ms = r.contour.time_ms;
  key_ = std::move(key);
  last_ = r.contour;
}

}  // namespace gw
