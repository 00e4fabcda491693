#pragma once
// The report of `grasp-cli execute`: its JSON document and its text summary.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "execution/grasp_execution.hpp"

namespace gw::cli {

/// Where the executed grasp came from: "search" (candidate `index`) or "given" (-1).
struct ExecutedGraspSource {
  std::string kind = "search";
  long index = -1;
};

/// {"grasp" {source, index, center, angle_deg, opening_px}, "gripper" {min_opening_px,
///  max_opening_px, jaw_width_px, clearance_px}, "mu", "outcome", "message",
///  "blocked_by" (only when blocked), "rotation_deg", "translation_px" [u, v],
///  "contacts" [{jaw, point, normal, on_pad_face}], "first_touch" [{jaw, touched,
///  point, half_opening_px}], "final_opening_px", "epsilon", "steps",
///  "success_probability" and "robust" {samples, seed, holds, by_outcome} (with
///  samples), "trace" (with `trace`: [{phase, half_opening_px [jaw 1, jaw 2],
///  rotation_deg, translation_px, contacts}]).
nlohmann::json executionJson(const GraspExecution& ex, const ExecutedGraspSource& src, const GraspParams& gp,
                             const ExecutionParams& ep, bool trace);

/// A few lines: the grasp, the first touches, the closing, the verdict.
void printExecutionSummary(std::ostream& out, const std::string& image, const GraspExecution& ex,
                           const ExecutedGraspSource& src, const ExecutionParams& ep);

}  // namespace gw::cli
