#pragma once
// Property sweep over the closed loop: seeded random scenes (shape kind,
// object pose, image noise, start pose, gain lambda, 4 or 6 d.o.f.) run headless
// through the Engine. A run ends
//   Converged        the control law reports convergence,
//   Stopped          the control stopped (zero velocity + reason) for kStopFrames frames,
//   BudgetExhausted  still moving after its frame budget,
//   Violation        a property failed: exception, non-finite or over-limit velocity at
//                    the actuator, a stop without a reason or with a non-zero velocity, a
//                    robot still moving after the grasp closed.
// With SweepCase::execute a converged run then closes the gripper (one more frame) and
// keeps the outcome of the grasp (SweepRun::execution).
// Everything random derives from the case seed (std::mt19937_64), so a case is
// reproducible from its seed alone: sweepCase(seed).
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "common/enum_table.hpp"
#include "common/parameters.hpp"
#include "common/stop_reason.hpp"
#include "simulation/scene.hpp"

namespace gw {

/// The scene kinds: the shipped scenes with an object (by file stem) plus "random_polygon"
/// (a random star-shaped polygon, 5-12 vertices, radius 2.5-5 cm, in the default scene).
const std::vector<std::string>& sweepKinds();

struct SweepCase {
  std::uint64_t seed = 0;
  std::string kind = "default";
  std::string scene_path;  ///< when set: this scene file instead of kind's (robustness_sweep.hpp)
  int dof = 4;
  double lambda_per_s = 1.0;
  double start_x_m = 0, start_y_m = 0, start_z_m = 0, start_yaw_deg = 0;  ///< gripper start (wMe0)
  double object_dx_m = 0, object_dy_m = 0, object_dyaw_deg = 0, object_ddepth_m = 0;
  double noise_sigma_gray = 2, blur_sigma_px = 0.7;
  int frame_budget = 600;
  /// Close the gripper when the loop converges (parameter servo_execute,
  /// pipeline/loop_execution.hpp) and record the outcome: the sweeps report grasp
  /// success next to convergence.
  bool execute = true;
  /// Parameters set on the engine after the case's own (grasp-cli sweep --property --param):
  /// the same seeded cases run with another setting.
  std::vector<std::pair<std::string, ParamValue>> params;
};

/// The case of `seed`: kind uniform over sweepKinds(), dof 4 or 6, lambda in [0.6, 1.5] 1/s,
/// start x, y in +-5 cm, z in +-3 cm, yaw in +-150 deg; object offset +-1 cm, yaw +-30 deg,
/// depth +-3 cm; noise 0-3 gray, blur 0-1 px; budget = 200 + 300 / lambda frames.
SweepCase sweepCase(std::uint64_t seed);

/// The scene of a case (`scenes_dir` holds samples/scenes). InputError for a missing file.
Scene sweepScene(const SweepCase& c, const std::string& scenes_dir);

enum class SweepOutcome { Converged, Stopped, BudgetExhausted, Violation };
inline constexpr auto kSweepOutcomeTable =
    makeEnumTable<SweepOutcome>("sweep outcome", {{SweepOutcome::Converged, "converged"},
                                                  {SweepOutcome::Stopped, "stopped"},
                                                  {SweepOutcome::BudgetExhausted, "budget exhausted"},
                                                  {SweepOutcome::Violation, "VIOLATION"}});
constexpr const auto& enumTable(SweepOutcome) { return kSweepOutcomeTable; }
inline const char* toString(SweepOutcome o) { return enumName(o); }

/// The property a Violation run failed (closed_loop_sweep.hpp's header lists them).
enum class SweepViolation {
  None,
  NonFiniteVelocity,
  OverLimitVelocity,
  StopWithoutReason,
  ConvergedMoving,
  NotExecuted,
  MovesAfterGrasp,
  Exception
};
inline constexpr auto kSweepViolationTable = makeEnumTable<SweepViolation>(
    "sweep violation",
    {{SweepViolation::None, "none"},
     {SweepViolation::NonFiniteVelocity, "non-finite velocity"},
     {SweepViolation::OverLimitVelocity, "over-limit velocity"},
     {SweepViolation::StopWithoutReason, "stop without a reason or with a non-zero velocity"},
     {SweepViolation::ConvergedMoving, "converged with a non-zero velocity"},
     {SweepViolation::NotExecuted, "converged but no grasp was executed"},
     {SweepViolation::MovesAfterGrasp, "the robot moves after the grasp closed"},
     {SweepViolation::Exception, "exception"}});
constexpr const auto& enumTable(SweepViolation) { return kSweepViolationTable; }
inline const char* toString(SweepViolation v) { return enumName(v); }

struct SweepRun {
  SweepCase c;
  SweepOutcome outcome = SweepOutcome::Violation;
  int frames = 0;
  /// Why the run ended, as values: the control's stop reason (outcome Stopped), the property
  /// failed (outcome Violation), and `detail`, the numbers (the control's reason_text, the
  /// velocities, the exception's message). reason() formats them (sweep_status.hpp).
  StopReason stop_reason = StopReason::None;
  SweepViolation violation = SweepViolation::None;
  std::string detail;
  std::string reason() const;  ///< sweepReasonText(*this)
  double final_pixel_error_px = 0;
  /// Ground-truth pose error of the last frame with a known target (m, deg), NaN if none.
  double final_position_error_m = NAN, final_yaw_error_deg = NAN;
  /// The first frame already failed a restriction of thesis 6.3.1 (object not fully in view,
  /// target infeasible): the start is outside the loop's domain (thesis 6.3.1), not a loop failure.
  bool start_outside_restrictions = false;
  /// The first grasp search (frame 1, object in view) found no stable grasp on the object:
  /// the loop has nothing to servo on and stops with "tracking lost: lost: no stable grasp"
  /// (a property of the random polygon under alg. 5.1's criteria, not a loop failure).
  bool no_stable_grasp = false;
  /// A start the convergence aim is measured on: inside the restrictions, with a stable grasp.
  bool servoable() const { return !start_outside_restrictions && !no_stable_grasp; }
  /// The grasp closed at convergence (c.execute): "holds", "slips", "blocked", "misses";
  /// empty when not executed. execution_reason: the simulator's message or blocked_by.
  std::string execution;
  std::string execution_reason;
  bool holds() const { return execution == "holds"; }
};

inline constexpr int kStopFrames = 10;  ///< consecutive stopped frames that end a run

/// Runs one case; never throws (an exception is a Violation with its message).
SweepRun runSweepCase(const SweepCase& c, const std::string& scenes_dir);

/// Runs sweepCase(first_seed + i), i < n, on `jobs` threads; results in seed order.
/// `on_run`, when given, sees each run as soon as it ends (in the order they end, one call
/// at a time), so a long sweep can report as it goes.
/// `params` go into every case's SweepCase::params.
std::vector<SweepRun> runSweep(std::uint64_t first_seed, int n, int jobs, const std::string& scenes_dir,
                               const std::function<void(const SweepRun&)>& on_run = {},
                               const std::vector<std::pair<std::string, ParamValue>>& params = {});

/// Per kind and d.o.f.: runs, converged %, stopped, budget, violations, the converged %
/// of the starts inside the restrictions, the converged % of the servoable starts
/// (inside the restrictions and with a stable grasp), and of the converged runs that
/// executed the grasp the % that hold with the other outcomes' counts (text table).
std::string sweepSummary(const std::vector<SweepRun>& runs);

}  // namespace gw
