#pragma once
// What `grasp-cli execute` and the Python module's execute() share: the request (which
// grasp, the opening, the gripper), its checks with the CLI's messages, and the run from a
// perceived image to the execution document (execute_report.hpp).
#include <atomic>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "common/parameters.hpp"
#include "execute_report.hpp"
#include "perception/perception.hpp"

namespace gw::cli {

/// The grasp to execute and the gripper: a search candidate (`grasp`, -1 = the selected
/// one) or the grasp centred at `center_px` closing at `angle_deg` (deg from +u towards +v).
struct ExecuteRequest {
  long grasp = -1;
  std::optional<cv::Point2d> center_px;
  std::optional<double> angle_deg;
  std::optional<double> opening_px;  ///< pre-grasp opening (px); default: executionGraspOf's
  std::string gripper;               ///< gripper profile file (samples/grippers/*.json), "" = none
  double px_per_mm = 0;              ///< image scale for a gripper in mm (focal_px / depth_mm)
  bool trace = false;                ///< the document holds every simulation step
  /// Optional: once true, the robust success draws no further sample (the Python module's
  /// Ctrl-C; the document is then not used).
  const std::atomic<bool>* cancel = nullptr;
};

/// The parameters of `grasp-cli execute`: perception (4.2), grasp search (5.2), execution.
ParameterSet executeParameters();

/// UsageError with the CLI's message when the request is inconsistent ("--grasp and
/// --grasp-center exclude each other", "--grasp-center needs --grasp-angle DEG", ...).
void checkExecuteRequest(const ExecuteRequest& r);

/// Applies the request's gripper profile to `set` (InputError naming the file when it is in
/// mm without px_per_mm > 0).
void applyExecuteGripper(const ExecuteRequest& r, ParameterSet& set);

/// An executed grasp: the simulation's result, where the grasp came from, the execution
/// parameters and executionJson's document with "file" (the image, null for an array) and,
/// with a gripper, "gripper"."file".
struct ExecuteRun {
  GraspExecution execution;
  ExecutedGraspSource source;
  ExecutionParams params;
  nlohmann::json document;
};

/// Searches the selected object of `per` (GraspSearch, as grasp-cli execute: no re-ranking),
/// chooses the grasp and closes the gripper on it. InputError naming
/// `image` when there is no object or no candidate; UsageError for a candidate index out of
/// range. `set` holds executeParameters() (and the gripper, applyExecuteGripper).
ExecuteRun executeOnPerception(const ExecuteRequest& r, const PerceptionResult& per, const ParameterSet& set,
                               const std::string& image);

}  // namespace gw::cli
