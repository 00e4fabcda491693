#pragma once
// JSON form of the quality map (`grasp-cli qualitymap --json`) and of the grasp benchmark's
// rows and summary (`grasp-cli eval --json`); the Python module (app/python) returns the
// same documents as typed records. Pixels [u, v]; angles in degrees; times in ms.
#include <nlohmann/json.hpp>

#include "evaluation/grasp_evaluation.hpp"
#include "grasp/quality_map.hpp"

namespace gw::cli {

/// {"step", "samples", "admissible_points", "pairs_evaluated", "blocks", "sampled_pairs_by_label",
///  "optimum" (graspJson or null), "search" {status, grasps, selected}, "quality_ratio",
///  "search_miss" (with an optimum), "exhaustive_ms", "search_ms", "time_ratio"}.
nlohmann::json qualityMapJson(const QualityMap& m, const ObjectDescription& obj, const GraspParams& gp);

/// One view: {"view", "success_top1", "success_topk", "iou", "angle_error_deg",
///  "segmentation_iou" (null without a true mask), "time_ms", "predictions", "status",
///  "message", "top" [rectangleJson]}.
nlohmann::json viewEvaluationJson(const ViewEvaluation& r);

/// {"views", "success_top1", "success_topk", "rate_top1", "rate_topk", "mean_iou",
///  "failed_views", "mean_segmentation_iou", "min_segmentation_iou", "median_time_ms"}.
nlohmann::json evaluationSummaryJson(const EvaluationSummary& s);

}  // namespace gw::cli
