#include "result_json.hpp"

#include <cmath>
#include <map>

#include "grasp_json.hpp"

namespace gw::cli {

nlohmann::json qualityMapJson(const QualityMap& m, const ObjectDescription& obj, const GraspParams& gp) {
  using nlohmann::json;
  json j;
  j["step"] = m.step;
  j["samples"] = m.samples.size();
  j["admissible_points"] = m.admissible_points;
  j["pairs_evaluated"] = m.pairs_evaluated;
  json blocks = json::array();
  for (const QualityMapBlock& b : m.blocks)
    blocks.push_back({{"contour", b.contour}, {"first_sample", b.first_sample}, {"samples", b.samples}});
  j["blocks"] = blocks;
  std::map<std::string, long> counts;
  for (int r = 0; r < m.label.rows; ++r)
    for (int c = r + 1; c < m.label.cols; ++c) ++counts[name(static_cast<PairLabel>(m.label(r, c)))];
  j["sampled_pairs_by_label"] = counts;
  if (m.optimum.found) {
    const Grasp g = makeGrasp(obj, m.optimum.p1, m.optimum.p2, gp);
    j["optimum"] = graspJson(g, gp);
  } else {
    j["optimum"] = nullptr;
  }
  const Grasp* s = m.search.selectedGrasp();
  j["search"] = {{"status", name(m.search.status)},
                 {"grasps", m.search.grasps.size()},
                 {"selected", s ? graspJson(*s, gp) : json(nullptr)}};
  const double ratio = m.qualityRatio();
  j["quality_ratio"] = std::isfinite(ratio) ? json(ratio) : json(nullptr);
  j["search_finds_optimum"] = m.searchFindsOptimum();
  if (m.optimum.found) {
    const SearchMissDiagnosis d = diagnoseSearchMiss(m, obj);
    j["search_miss"] = {{"cause", name(d.cause)}, {"region1", d.region1}, {"region2", d.region2}};
    if (d.cause == SearchMiss::RefinementMissed) {
      j["search_miss"]["refined_quality"] = d.refined_quality;
      j["search_miss"]["refinement"] = d.refinement;
    }
  }
  j["exhaustive_ms"] = m.exhaustive_ms;
  j["search_ms"] = m.search_ms;
  j["time_ratio"] = m.search_ms > 0 ? json(m.exhaustive_ms / m.search_ms) : json(nullptr);
  return j;
}

nlohmann::json viewEvaluationJson(const ViewEvaluation& r) {
  nlohmann::json top = nlohmann::json::array();
  for (const GraspRectangle& g : r.top) top.push_back(rectangleJson(g));
  return {
      {"view", r.name},
      {"success_top1", r.success_top1},
      {"success_topk", r.success_topk},
      {"iou", r.iou},
      {"angle_error_deg", r.angle_error_deg},
      {"segmentation_iou", r.segmentation_iou >= 0 ? nlohmann::json(r.segmentation_iou) : nlohmann::json()},
      {"time_ms", r.time_ms},
      {"predictions", r.predictions},
      {"status", r.status},
      {"message", r.message},
      {"top", top}};
}

nlohmann::json evaluationSummaryJson(const EvaluationSummary& s) {
  auto opt = [](double v) { return v >= 0 ? nlohmann::json(v) : nlohmann::json(); };
  return {{"views", s.views},
          {"success_top1", s.success_top1},
          {"success_topk", s.success_topk},
          {"rate_top1", s.rate_top1},
          {"rate_topk", s.rate_topk},
          {"mean_iou", s.mean_iou},
          {"failed_views", s.failed_views},
          {"mean_segmentation_iou", opt(s.mean_segmentation_iou)},
          {"min_segmentation_iou", opt(s.min_segmentation_iou)},
          {"median_time_ms", s.median_time_ms}};
}

}  // namespace gw::cli
