#include "pipeline/sweep_status.hpp"

namespace gw {

std::string sweepReasonText(const SweepRun& run) {
  switch (run.outcome) {
    case SweepOutcome::Converged:
      return {};
    case SweepOutcome::Stopped:
      return std::string(toString(run.stop_reason)) + ": " + run.detail;
    case SweepOutcome::BudgetExhausted:
      return "still moving after " + std::to_string(run.frames) + " frames";
    case SweepOutcome::Violation:
      break;
  }
  const std::string name = toString(run.violation);
  if (run.detail.empty()) return name;
  return name + (run.violation == SweepViolation::Exception ? ": " : " ") + run.detail;
}

SweepStatus sweepStatus(const SweepRun& run) {
  return {run.outcome, run.outcome == SweepOutcome::Stopped ? run.stop_reason : StopReason::None};
}

std::string sweepStatusText(SweepStatus s) {
  return s.outcome == SweepOutcome::Stopped ? toString(s.stop_reason) : toString(s.outcome);
}

std::map<std::string, int> sweepStatusCountsText(const std::map<SweepStatus, int>& counts) {
  std::map<std::string, int> out;
  for (const auto& [status, n] : counts) out[sweepStatusText(status)] += n;
  return out;
}

}  // namespace gw
