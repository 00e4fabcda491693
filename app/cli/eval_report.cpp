#include "eval_report.hpp"

#include <cstdio>
#include <sstream>

#include "common/enum_table.hpp"
#include "result_json.hpp"

namespace gw::cli {

std::string evaluationCsv(const std::vector<ViewEvaluation>& rows) {
  std::ostringstream o;
  o << "view,success_top1,success_topk,iou,angle_error_deg,segmentation_iou,time_ms,predictions,status\n";
  for (const ViewEvaluation& r : rows)
    o << r.name << "," << r.success_top1 << "," << r.success_topk << "," << r.iou << "," << r.angle_error_deg
      << "," << (r.segmentation_iou >= 0 ? std::to_string(r.segmentation_iou) : std::string()) << ","
      << r.time_ms << "," << r.predictions << "," << r.status << "\n";
  return o.str();
}

std::string evaluationTable(const std::vector<ViewEvaluation>& rows, const EvaluationSummary& s, int k) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-42s %4s %4s %6s %7s %7s %8s  %s\n", "view", "top1", "topk", "iou",
                "angle", "seg_iou", "time_ms", "status");
  out += line;
  for (const ViewEvaluation& r : rows) {
    char seg[16] = "      -";  // no true mask beside the view
    if (r.segmentation_iou >= 0) std::snprintf(seg, sizeof seg, "%7.3f", r.segmentation_iou);
    std::snprintf(line, sizeof line, "%-42.42s %4s %4s %6.3f %7.1f %s %8.1f  %s", r.name.c_str(),
                  r.success_top1 ? "yes" : "no", r.success_topk ? "yes" : "no", r.iou, r.angle_error_deg, seg,
                  r.time_ms, r.status.c_str());
    out += line;
    out += (r.status == "ok" ? "" : ": " + r.message) + "\n";
  }
  std::snprintf(line, sizeof line,
                "summary: %d views, top-1 %d/%d (%.1f%%), top-%d %d/%d (%.1f%%), mean IoU %.3f", s.views,
                s.success_top1, s.views, 100 * s.rate_top1, k, s.success_topk, s.views, 100 * s.rate_topk,
                s.mean_iou);
  out += line;
  if (s.mean_segmentation_iou >= 0) {
    std::snprintf(line, sizeof line, ", segmentation IoU mean %.3f min %.3f", s.mean_segmentation_iou,
                  s.min_segmentation_iou);
    out += line;
  }
  std::snprintf(line, sizeof line, ", %d without prediction, median %.1f ms/view\n", s.failed_views,
                s.median_time_ms);
  return out + line;
}

nlohmann::json evaluationDocument(const std::string& dataset, const EvaluationOptions& eo,
                                  const ParameterSet& set, const std::vector<ViewEvaluation>& rows) {
  nlohmann::json j = {{"dataset", dataset},
                      {"format", "jacquard"},
                      {"input", enumName(eo.predictor.input)},
                      {"predictor", enumName(eo.predictor.predictor)},
                      {"top_k", eo.top_k},
                      {"summary", evaluationSummaryJson(summarize(rows))},
                      {"parameters", set.toJson()}};
  j["views"] = nlohmann::json::array();
  for (const ViewEvaluation& r : rows) j["views"].push_back(viewEvaluationJson(r));
  return j;
}

ViewEvaluation viewEvaluationFromJson(const nlohmann::json& j) {
  ViewEvaluation r;
  r.name = j.at("view").get<std::string>();
  r.success_top1 = j.at("success_top1").get<bool>();
  r.success_topk = j.at("success_topk").get<bool>();
  r.iou = j.at("iou").get<double>();
  r.angle_error_deg = j.at("angle_error_deg").get<double>();
  const nlohmann::json& seg = j.at("segmentation_iou");
  r.segmentation_iou = seg.is_null() ? -1 : seg.get<double>();
  r.time_ms = j.at("time_ms").get<double>();
  r.predictions = j.at("predictions").get<int>();
  r.status = j.at("status").get<std::string>();
  r.message = j.at("message").get<std::string>();
  for (const nlohmann::json& t : j.at("top")) {
    GraspRectangle g;
    g.center_px = {t.at("center").at(0).get<double>(), t.at("center").at(1).get<double>()};
    g.angle_deg = t.at("angle_deg").get<double>();
    g.opening_px = t.at("opening_px").get<double>();
    g.jaw_px = t.at("jaw_px").get<double>();
    r.top.push_back(g);
  }
  return r;
}

std::string evaluationGripperLine(const GraspParams& g, const std::string& profile_file) {
  std::ostringstream out;
  out << "gripper (px): stroke " << g.min_opening_px << "-" << g.max_opening_px << ", jaw "
      << g.finger_width_px << ", clearance " << g.clearance_px << " ("
      << (profile_file.empty() ? std::string("the grasp parameters; Jacquard's: --gripper "
                                             "samples/grippers/jacquard_px.json")
                               : profile_file)
      << ")\n";
  return out.str();
}

}  // namespace gw::cli
