#pragma once
// How a closed-loop run ended, formatted for display in one place: the text of the CSV
// `reason` column, the JSON `reason` key and the GUI's tables, and the status a summary
// counts runs by. The run itself carries the values (SweepRun::outcome, stop_reason,
// violation, detail); nothing parses this text back.
#include <map>
#include <string>

#include "pipeline/closed_loop_sweep.hpp"

namespace gw {

/// "<stop reason>: <detail>" (Stopped), "<violation>", "<violation> <detail>" (over-limit
/// velocity), "<violation>: <detail>" (exception), "still moving after N frames"
/// (BudgetExhausted), "" (Converged).
std::string sweepReasonText(const SweepRun& run);

/// What a summary counts a run by: its outcome and, when it stopped, the stop reason.
struct SweepStatus {
  SweepOutcome outcome = SweepOutcome::Violation;
  StopReason stop_reason = StopReason::None;
  auto operator<=>(const SweepStatus&) const = default;
};
SweepStatus sweepStatus(const SweepRun& run);
/// The stop reason's name for a stopped run, else the outcome's ("converged", "VIOLATION"..).
std::string sweepStatusText(SweepStatus s);
/// The counts keyed by sweepStatusText (as the robustness table and the GUI list them).
std::map<std::string, int> sweepStatusCountsText(const std::map<SweepStatus, int>& counts);

}  // namespace gw
