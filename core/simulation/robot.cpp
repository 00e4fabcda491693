#include "simulation/robot.hpp"

#include "common/param_table.hpp"

#include <cmath>
#include <sstream>

namespace gw {

VelocityScrew VelocityScrew::fourDof(double vx, double vy, double vz, double wz) {
  VelocityScrew s;
  s.v_mps = Eigen::Vector3d(vx, vy, vz);
  s.w_radps = Eigen::Vector3d(0, 0, wz);
  return s;
}

namespace {
Eigen::Matrix3d hat(const Eigen::Vector3d& u) {
  Eigen::Matrix3d m;
  m << 0, -u.z(), u.y(), u.z(), 0, -u.x(), -u.y(), u.x(), 0;
  return m;
}
}  // namespace

Eigen::Isometry3d se3Exp(const VelocityScrew& xi, double dt) {
  const Eigen::Vector3d u = xi.w_radps * dt;
  const Eigen::Vector3d p = xi.v_mps * dt;
  const double th2 = u.squaredNorm();
  const double th = std::sqrt(th2);
  double A, B, C;  // sin(th)/th, (1-cos th)/th^2, (th - sin th)/th^3
  if (th < 1e-2) {
    const double th4 = th2 * th2;
    A = 1.0 - th2 / 6.0 + th4 / 120.0 - th4 * th2 / 5040.0;
    B = 0.5 - th2 / 24.0 + th4 / 720.0 - th4 * th2 / 40320.0;
    C = 1.0 / 6.0 - th2 / 120.0 + th4 / 5040.0 - th4 * th2 / 362880.0;
  } else {
    A = std::sin(th) / th;
    B = (1.0 - std::cos(th)) / th2;
    C = (th - std::sin(th)) / (th2 * th);
  }
  const Eigen::Matrix3d U = hat(u);
  const Eigen::Matrix3d U2 = U * U;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Matrix3d::Identity() + A * U + B * U2;
  T.translation() = (Eigen::Matrix3d::Identity() + B * U + C * U2) * p;
  return T;
}

const ParamTable<RobotLimits>& RobotLimits::table() {
  using F = ParamFields<RobotLimits>;
  using L = RobotLimits;
  static const ParamTable<RobotLimits> t(
      "simulation", {
                        F::real("sim_max_linear_mps", &L::max_linear_mps, 0, 10, "m/s",
                                "robot linear velocity limit |v| (0 = none)"),
                        F::real("sim_max_angular_deg_s", &L::max_angular_radps, 0, 3600, "deg/s",
                                "robot angular velocity limit |w| (0 = none)", 180 / M_PI),
                        F::real("sim_watchdog_timeout_s", &L::watchdog_timeout_s, 0, 60, "s",
                                "stop the robot when no command arrives for this long (0 = off)"),
                        F::boolean("sim_four_dof", &L::four_dof, "4 d.o.f. (Vx, Vy, Vz, wz): drop wx, wy"),
                    });
  return t;
}

std::vector<ParamSpec> RobotLimits::specs() { return table().specs(); }
RobotLimits RobotLimits::fromParameters(const ParameterSet& p) { return table().fromParameters(p); }
void RobotLimits::toParameters(ParameterSet& p) const { table().toParameters(*this, p); }

SimulatedRobot::SimulatedRobot(const Eigen::Isometry3d& wMe0, RobotLimits limits)
    : wMe_(wMe0), limits_(limits) {}

CommandResult SimulatedRobot::command(const VelocityScrew& eV) {
  CommandResult r;
  r.requested = eV;
  last_command_s_ = time_s_;
  if (!eV.allFinite()) {
    static const char* names[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
    std::string bad;
    for (int i = 0; i < 6; ++i) {
      const double x = i < 3 ? eV.v_mps[i] : eV.w_radps[i - 3];
      if (!std::isfinite(x)) bad += (bad.empty() ? "" : ", ") + std::string(names[i]);
    }
    r.status = CommandStatus::RejectedNonFinite;
    r.applied = VelocityScrew{};
    r.scale = 0.0;
    r.reason = "non-finite component(s) " + bad + ": robot stopped";
    current_ = VelocityScrew{};
    state_ = MotionState::Rejected;
    state_reason_ = r.reason;
    last_ = r;
    return r;
  }
  VelocityScrew a = eV;
  std::ostringstream why;
  if (limits_.four_dof && (a.w_radps.x() != 0.0 || a.w_radps.y() != 0.0)) {
    why << "wx = " << a.w_radps.x() << ", wy = " << a.w_radps.y() << " rad/s dropped (4-d.o.f. mode); ";
    a.w_radps.x() = a.w_radps.y() = 0.0;
    r.status = CommandStatus::Reduced;
  }
  const double nv = a.v_mps.norm(), nw = a.w_radps.norm();
  double scale = 1.0;
  if (limits_.max_linear_mps > 0 && nv > limits_.max_linear_mps) {
    scale = std::min(scale, limits_.max_linear_mps / nv);
    why << "|v| = " << nv << " m/s > max_linear_mps " << limits_.max_linear_mps << "; ";
  }
  if (limits_.max_angular_radps > 0 && nw > limits_.max_angular_radps) {
    scale = std::min(scale, limits_.max_angular_radps / nw);
    why << "|w| = " << nw << " rad/s > max_angular_radps " << limits_.max_angular_radps << "; ";
  }
  if (scale < 1.0) {
    a.v_mps *= scale;
    a.w_radps *= scale;
    why << "scaled by " << scale;
    if (r.status == CommandStatus::Accepted) r.status = CommandStatus::Saturated;
  }
  r.scale = scale;
  r.applied = a;
  r.reason = why.str();
  current_ = a;
  state_ = a.isZero() ? MotionState::Stopped : MotionState::Moving;
  state_reason_ = a.isZero() ? "zero velocity commanded" : "";
  last_ = r;
  return r;
}

void SimulatedRobot::stop() {
  current_ = VelocityScrew{};
  state_ = MotionState::Stopped;
  state_reason_ = "stop requested";
}

void SimulatedRobot::step(double dt) {
  if (!(dt > 0) || !std::isfinite(dt)) return;
  double move_dt = dt;
  bool expire = false;
  if (limits_.watchdog_timeout_s > 0 && !current_.isZero()) {
    const double remaining = last_command_s_ + limits_.watchdog_timeout_s - time_s_;
    if (remaining < dt) {
      move_dt = std::max(0.0, remaining);
      expire = true;
    }
  }
  if (!current_.isZero() && move_dt > 0) {
    wMe_ = wMe_ * se3Exp(current_, move_dt);
    // Re-orthonormalize to keep R in SO(3) over long runs.
    const Eigen::Quaterniond q(wMe_.linear());
    wMe_.linear() = q.normalized().toRotationMatrix();
  }
  time_s_ += dt;
  if (expire) {
    current_ = VelocityScrew{};
    state_ = MotionState::WatchdogStopped;
    std::ostringstream os;
    os << "no command for " << limits_.watchdog_timeout_s << " s (watchdog)";
    state_reason_ = os.str();
  }
}

void SimulatedRobot::reset(const Eigen::Isometry3d& wMe0) {
  wMe_ = wMe0;
  current_ = VelocityScrew{};
  last_ = CommandResult{};
  time_s_ = last_command_s_ = 0.0;
  state_ = MotionState::Stopped;
  state_reason_ = "no command yet";
}

}  // namespace gw
