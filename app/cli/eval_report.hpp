#pragma once
// The reports of `grasp-cli eval` (the grasp benchmark, core/evaluation): the table it prints,
// its CSV and its JSON document, shared with the Python module, whose distributed evaluation
// (grasp_workbench.distributed) gathers the views' rows from many processes and reports them
// with these same functions.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/parameters.hpp"
#include "evaluation/grasp_evaluation.hpp"

namespace gw::cli {

/// One row per view: view,success_top1,success_topk,iou,angle_error_deg,segmentation_iou,
/// time_ms,predictions,status (iostream's default number format, booleans 0/1, an empty
/// segmentation_iou without a true mask).
std::string evaluationCsv(const std::vector<ViewEvaluation>& rows);

/// The text table grasp-cli eval prints: a header, one line per view, the summary line.
std::string evaluationTable(const std::vector<ViewEvaluation>& rows, const EvaluationSummary& s, int top_k);

/// The line under the table naming the gripper the views were scored with: its stroke, jaw and
/// clearance in px, and `profile_file` (the --gripper file) or, when "", that they are the
/// grasp parameters'.
std::string evaluationGripperLine(const GraspParams& g, const std::string& profile_file);

/// grasp-cli eval --json's document: {dataset, format "jacquard", input, predictor, top_k,
/// summary, parameters, views}.
nlohmann::json evaluationDocument(const std::string& dataset, const EvaluationOptions& eo,
                                  const ParameterSet& set, const std::vector<ViewEvaluation>& rows);

/// The row of viewEvaluationJson's document (result_json.hpp) back: every field the table,
/// the CSV and summarize() read (the ground truths are not in the document).
ViewEvaluation viewEvaluationFromJson(const nlohmann::json& j);

}  // namespace gw::cli
