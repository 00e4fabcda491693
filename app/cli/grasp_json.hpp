#pragma once
// JSON form of perception and grasp-search results, as written by
// `grasp-cli search --json` (the keys of docs/cli.md). Pixels: [u, v],
// u right, v down; angles in degrees.
#include <nlohmann/json.hpp>

#include "evaluation/object_grasps.hpp"
#include "grasp/grasp.hpp"
#include "grasp/grasp_rectangle.hpp"
#include "perception/perception.hpp"

namespace gw::cli {

nlohmann::json pointJson(cv::Point2d p);
/// {"p1", "p2", "type", "alpha", "beta", "gamma", "opening", "quality",
///  "failed_criteria" (count), "failed" [{criterion, value, threshold, excess}],
///  "reasons", "location", "rrp", "relative", "regions", "quality_terms" {alpha,
///  beta, gamma, opening, torque, jaw, range, ends}, "rectangle" {center,
///  angle_deg, opening_px, jaw_px} (grasp/grasp_rectangle.hpp with p's clearance,
///  finger width and opening range)}.
nlohmann::json graspJson(const Grasp& g, const GraspParams& p);
/// Every object with its own grasp (evaluation/object_grasps.hpp): one entry per object,
/// {index, selected, eligible, touches_border, area, centroid, grasp_status, grasp (or null)}.
nlohmann::json objectGraspsJson(const std::vector<ObjectGrasp>& objects, const GraspParams& p);
/// {"center": [u, v], "angle_deg", "opening_px", "jaw_px"}.
nlohmann::json rectangleJson(const GraspRectangle& r);
/// The whole `search` document: image, threshold, objects, selected_object,
/// grasps, selected, status ("ok" | "no_object" | "no_grasp"), grasp_status
/// (detailed), message, regions, pairs, segmentation {method, reason, polarity,
/// competing_objects}. Without `details` the regions, pairs and sampled contour
/// points are left empty (batch JSON lines). At most `max_grasps` candidates are
/// written (the best first, as the search sorts them; "grasps_total" has the count).
nlohmann::json searchJson(const PerceptionResult& perception, const GraspSearchResult& search,
                          const GraspParams& params, bool details = true,
                          std::size_t max_grasps = static_cast<std::size_t>(-1));

}  // namespace gw::cli
