#pragma once
// Why the visual servo stopped the robot: declared once here, carried as the enum through
// the control output, the closed-loop sweeps and their summaries, and turned into text only
// for display (CSV, JSON, the GUI) through the table's names.
#include "common/enum_table.hpp"

namespace gw {

/// Why the control law of thesis 6.3 sent a zero velocity and stopped (ControlOutput::reason;
/// its numbers are in ControlOutput::reason_text).
enum class StopReason {
  None,
  NoGrasp,
  TrackingLost,
  NoTarget,
  TargetInfeasible,
  FeatureOutOfImage,
  ObjectOutOfImage,
  DepthImplausible,
  NotFinite,
  Singular,
  Stalled
};
inline constexpr auto kStopReasonTable =
    makeEnumTable<StopReason>("stop reason", {{StopReason::None, "none"},
                                              {StopReason::NoGrasp, "no grasp"},
                                              {StopReason::TrackingLost, "tracking lost"},
                                              {StopReason::NoTarget, "no target"},
                                              {StopReason::TargetInfeasible, "target infeasible"},
                                              {StopReason::FeatureOutOfImage, "feature out of image"},
                                              {StopReason::ObjectOutOfImage, "object out of image"},
                                              {StopReason::DepthImplausible, "depth implausible"},
                                              {StopReason::NotFinite, "not finite"},
                                              {StopReason::Singular, "singular interaction matrix"},
                                              {StopReason::Stalled, "stalled"}});
constexpr const auto& enumTable(StopReason) { return kStopReasonTable; }
inline const char* toString(StopReason r) { return enumName(r); }

}  // namespace gw
