#include "grasp_json.hpp"

#include <cmath>

namespace gw::cli {
namespace {

/// NaN / inf are not JSON: write null.
nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

nlohmann::json pointJson(cv::Point2d p) { return nlohmann::json::array({num(p.x), num(p.y)}); }

nlohmann::json rectangleJson(const GraspRectangle& r) {
  return {{"center", pointJson(r.center_px)},
          {"angle_deg", num(r.angle_deg)},
          {"opening_px", num(r.opening_px)},
          {"jaw_px", num(r.jaw_px)}};
}

nlohmann::json graspJson(const Grasp& g, const GraspParams& p) {
  using nlohmann::json;
  const QualityTerms& t = g.eval.terms;
  json failed = json::array();
  for (const auto& c : g.eval.checks)
    if (c.failed)
      failed.push_back({{"criterion", name(c.criterion)},
                        {"value", num(c.value)},
                        {"threshold", num(c.threshold)},
                        {"excess", num(c.excess)}});
  return {
      {"p1", pointJson(g.p1_px)},
      {"p2", pointJson(g.p2_px)},
      {"type", name(g.type)},
      {"alpha", json::array({num(g.eval.alpha1_deg), num(g.eval.alpha2_deg)})},
      {"beta", json::array({num(g.eval.beta1_deg), num(g.eval.beta2_deg)})},
      {"gamma", num(g.eval.gamma_px)},
      {"opening", num(g.eval.opening_px)},
      {"quality", num(g.eval.quality)},
      {"failed_criteria", g.eval.failed_count},
      {"failed", failed},
      {"reasons", g.eval.reasons()},
      {"normals", json::array({pointJson(g.n1), pointJson(g.n2)})},
      {"location",
       {{"p1", {{"contour", g.p1_loc.contour}, {"point", g.p1_loc.point}}},
        {"p2", {{"contour", g.p2_loc.contour}, {"point", g.p2_loc.point}}}}},
      {"rrp",
       {{"p1", {{"contour", g.p1_rrp.contour}, {"ref", g.p1_rrp.ref}, {"interp", g.p1_rrp.interp}}},
        {"p2", {{"contour", g.p2_rrp.contour}, {"ref", g.p2_rrp.ref}, {"interp", g.p2_rrp.interp}}}}},
      {"relative",
       {{"dist_c", num(g.relative.dist_c)},
        {"angle_w_imin_deg", num(g.relative.angle_w_imin_deg)},
        {"dist_gp1", num(g.relative.dist_gp1)},
        {"dist_gp2", num(g.relative.dist_gp2)}}},
      {"regions", json::array({g.region1, g.region2})},
      {"refinement", {{"pruned", g.refinement.pruned}, {"reason", g.refinement.reason()}}},
      {"quality_terms",
       {{"alpha", num(t.alpha)},
        {"beta", num(t.beta)},
        {"gamma", num(t.gamma)},
        {"opening", num(t.opening)},
        {"torque", num(t.torque)},
        {"jaw", num(t.jaw)},
        {"range", num(t.range)},
        {"ends", num(t.ends)},
        {"gap", num(t.gap)}}},
      {"rectangle", rectangleJson(graspRectangle(g.p1_px, g.p2_px, p.clearance_px, p.finger_width_px,
                                                 p.min_opening_px, p.max_opening_px))},
  };
}

nlohmann::json objectGraspsJson(const std::vector<ObjectGrasp>& objects, const GraspParams& p) {
  nlohmann::json out = nlohmann::json::array();
  for (const ObjectGrasp& o : objects)
    out.push_back({{"index", o.index},
                   {"selected", o.selected},
                   {"eligible", o.eligible},
                   {"touches_border", o.touches_border},
                   {"area", num(o.area_px2)},
                   {"centroid", pointJson(o.centroid_px)},
                   {"grasp_status", name(o.status)},
                   {"grasp", o.has_grasp ? graspJson(o.grasp, p) : nlohmann::json(nullptr)}});
  return out;
}

namespace {

/// How the image was segmented: threshold, method and its reason, the wall search.
nlohmann::json segmentationJson(const PerceptionResult& per) {
  nlohmann::json j = {{"method", toString(per.segmentation.used)},
                      {"reason", per.segmentation.reason},
                      {"polarity", toString(per.binarization.polarity)},
                      {"competing_objects", per.competing_objects},
                      {"perception_message", per.message}};
  if (per.walls.searched)
    j["walls"] = {{"applied", per.walls.applied},
                  {"offset_px", pointJson(per.walls.offset_px)},
                  {"convergence", num(per.walls.convergence)},
                  {"centre_px", pointJson(per.walls.centre_px)},
                  {"evidence_ratio", num(per.walls.evidence_ratio)},
                  {"sharpness", num(per.walls.sharpness)},
                  {"edge_on_the_way", num(per.walls.edge_on_the_way)},
                  {"added_px", per.walls.added_px},
                  {"message", per.walls.message}};
  return j;
}

/// The selected object's moments and contours (sampled points with `details`); null if none.
nlohmann::json selectedObjectJson(const PerceptionResult& per, bool details) {
  using nlohmann::json;
  const ObjectDescription* o = per.selectedObject();
  if (!o) return nullptr;
  json contours = json::array();
  for (const auto& c : o->contours) {
    json sampled = json::array();
    if (details)
      for (int r : c.reference) sampled.push_back(pointJson(c.points[static_cast<std::size_t>(r)]));
    contours.push_back({{"external", c.external},
                        {"points", c.points.size()},
                        {"touches_border", c.touches_border},
                        {"sampled", sampled}});
  }
  return {
      {"index", per.selected},
      {"area", num(o->moments.area_px2)},
      {"centroid", pointJson(o->moments.centroid_px)},
      {"theta_min_deg", num(o->moments.theta_min_rad * 180.0 / CV_PI)},
      {"bounding_box", {o->bounding_box.x, o->bounding_box.y, o->bounding_box.width, o->bounding_box.height}},
      {"contours", contours},
  };
}

/// The grasp regions and compatible pairs of algorithm 3.1 (empty arrays without `details`).
void regionsAndPairsJson(const GraspSearchResult& s, bool details, nlohmann::json& j) {
  using nlohmann::json;
  json regions = json::array();
  for (const auto& r : details ? s.regions : std::vector<GraspRegion>{})
    regions.push_back({{"contour", r.contour},
                       {"first", r.first},
                       {"last", r.last},
                       {"center", r.center},
                       {"points", r.count},
                       {"normal", pointJson(r.normal)},
                       {"accumulated_curvature_deg", num(r.accumulated_curvature)}});
  j["regions"] = regions;
  json pairs = json::array();
  for (const auto& p : details ? s.pairs : std::vector<CompatiblePair>{})
    pairs.push_back({{"regions", {p.region1, p.region2}}, {"type", name(p.type)}});
  j["pairs"] = pairs;
}

}  // namespace

nlohmann::json searchJson(const PerceptionResult& per, const GraspSearchResult& s, const GraspParams& p,
                          bool details, std::size_t max_grasps) {
  using nlohmann::json;
  json j;
  j["image"] = {{"width", per.image_size.width},
                {"height", per.image_size.height},
                {"working_scale", per.working_scale}};
  j["threshold"] = {{"value", per.binarization.threshold},
                    {"method", per.binarization.method},
                    {"bimodal", per.binarization.bimodal}};
  j["segmentation"] = segmentationJson(per);
  j["objects"] = per.objects.size();
  j["selected_object"] = selectedObjectJson(per, details);
  regionsAndPairsJson(s, details, j);
  json grasps = json::array();
  for (std::size_t i = 0; i < std::min(max_grasps, s.grasps.size()); ++i)
    grasps.push_back(graspJson(s.grasps[i], p));
  j["grasps"] = grasps;
  j["grasps_total"] = s.grasps.size();
  j["selected"] = s.selected >= 0 ? json(s.selected) : json(nullptr);
  std::string status = "ok";
  if (!per.selectedObject() || s.status == GraspSearchStatus::NoObject)
    status = "no_object";
  else if (s.status != GraspSearchStatus::Ok)
    status = "no_grasp";
  j["status"] = status;
  j["perception_status"] = toString(per.status);
  j["grasp_status"] = name(s.status);
  j["message"] = per.selectedObject() ? s.message : per.message;
  return j;
}

}  // namespace gw::cli
