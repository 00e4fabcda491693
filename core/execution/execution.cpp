#include "execution/execution.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "common/geometry.hpp"
#include "execution/contact_hold.hpp"
#include "execution/jaw_strip.hpp"
#include "execution/resistance.hpp"

namespace gw {

namespace {
std::string fmt(double v) {
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}
std::string fmt(cv::Point2d p) { return "(" + fmt(p.x) + ", " + fmt(p.y) + ")"; }

/// Of the points touching a pad (local frame), the one nearest to the grasp line.
cv::Point2d nearestToLine(const std::vector<StripPoint>& pts) {
  const auto it = std::min_element(pts.begin(), pts.end(), [](const StripPoint& a, const StripPoint& b) {
    return std::abs(a.local.y) < std::abs(b.local.y);
  });
  return it->local;
}

/// The simulation state and its steps (phases 1-3 of execution.hpp).
class Simulator {
 public:
  Simulator(const ExecutionObject& obj, const ExecutionGrasp& g, const GripperProfile& gr,
            const ExecutionParams& prm, ExecutionResult& r)
      : g_(g), gripper_(gr), prm_(prm), r_(r) {
    f_ = jawFrame(g.center_px, g.angle_deg, gr.jaw_width);
    signs_ = outwardSigns(obj.contours);
    pivot_ = materialCentroid(obj);
    length_ = characteristicLength(obj, pivot_);
    q_.resize(obj.contours.size());
    buf_.resize(obj.contours.size());
    for (std::size_t k = 0; k < obj.contours.size(); ++k)
      for (const auto& p : obj.contours[k]) q_[k].push_back(f_.toLocal(p) - f_.toLocal(pivot_));
    pivot_local_ = f_.toLocal(pivot_);
    r_.pose.pivot_px = pivot_;
    margin_ = 2 * prm.step_px + prm.contact_tolerance_px;
  }

  void run();

 private:
  const std::vector<std::vector<cv::Point2d>>& posed(double theta, cv::Point2d trans) {
    const double c = std::cos(theta), s = std::sin(theta);
    for (std::size_t k = 0; k < q_.size(); ++k) {
      buf_[k].resize(q_[k].size());
      for (std::size_t i = 0; i < q_[k].size(); ++i) {
        const cv::Point2d p = q_[k][i];
        buf_[k][i] = pivot_local_ + trans + cv::Point2d(c * p.x - s * p.y, s * p.x + c * p.y);
      }
    }
    return buf_;
  }
  StripExtent extent(double theta, cv::Point2d trans, double t_lo, double t_hi, bool collect) {
    return stripExtentLocal(posed(theta, trans), signs_, f_.half_width_px, t_lo, t_hi,
                            prm_.contact_tolerance_px, collect);
  }
  /// The box the jaws' contacts are looked for in: around the jaws, never behind their pre-grasp positions.
  double lo() const { return std::max(-h0_, -h_ - margin_); }
  double hi() const { return std::min(h0_, h_ + margin_); }
  ObjectPose pose() const {
    ObjectPose p;
    p.pivot_px = pivot_;
    p.rotation_deg = theta_ * kRadToDeg;
    p.translation_px = f_.dirToWorld(trans_);
    return p;
  }
  void record(const char* phase, const std::vector<ExecutionContact>& contacts) {
    if (!prm_.record_trace) return;
    r_.trace.push_back({h_, h_, pose(), contacts, phase});
  }
  std::vector<ExecutionContact> contactsOf(const StripExtent& x) const {
    return worldContacts(jawContact(x.at_min, 0, x.t_min), jawContact(x.at_max, 1, x.t_max), f_);
  }
  bool approach();
  void push(const StripExtent& x);
  void squeeze();
  bool descend(double S);
  void finish(ExecutionOutcome o, std::string message, std::string blocked_by = {}) {
    r_.outcome = o;
    r_.message = std::move(message);
    r_.blocked_by = std::move(blocked_by);
    r_.pose = pose();
  }

  ExecutionGrasp g_;
  GripperProfile gripper_;
  ExecutionParams prm_;
  ExecutionResult& r_;
  JawFrame f_;
  std::vector<double> signs_;
  std::vector<std::vector<cv::Point2d>> q_, buf_;
  cv::Point2d pivot_, pivot_local_;
  double length_ = 1, margin_ = 1;
  double theta_ = 0, h0_ = 0, h_ = 0;  ///< object rotation (rad), pre-grasp / current half opening (px)
  cv::Point2d trans_;                  ///< object translation, local frame (px)
};

/// Phase 1: stroke, landing, first touches, approach. False when it ends the run.
bool Simulator::approach() {
  const double open = g_.opening_px, tol = 1e-9;
  if (open > gripper_.max_opening + tol || open < gripper_.min_opening - tol) {
    const std::string why = "the pre-grasp opening " + fmt(open) + " px is outside the gripper's stroke [" +
                            fmt(gripper_.min_opening) + ", " + fmt(gripper_.max_opening) + "] px";
    finish(ExecutionOutcome::Blocked, why, why);
    return false;
  }
  h0_ = h_ = open / 2;
  record("approach", {});
  const auto& local = posed(0, {});
  const bool land1 = jawOnMaterial(local, -h0_, f_.half_width_px);
  const bool land2 = jawOnMaterial(local, h0_, f_.half_width_px);
  if (land1 || land2) {
    const int jaw = land1 ? 1 : 2;
    const cv::Point2d at = f_.toWorld({jaw == 1 ? -h0_ : h0_, 0});
    const std::string why =
        std::string(land1 && land2 ? "both jaws land" : "jaw " + std::to_string(jaw) + " lands") +
        " on the object at its pre-grasp position " + fmt(at) + " (opening " + fmt(open) +
        " px): another part of the object is in the way, or the object does not fit";
    finish(ExecutionOutcome::Blocked, why, why);
    return false;
  }
  const StripExtent x = extent(0, {}, -h0_, h0_, true);
  if (!x.any) {
    finish(ExecutionOutcome::Misses, "nothing lies between the jaws within their width (" +
                                         fmt(gripper_.jaw_width) + " px): no contact within the stroke");
    return false;
  }
  // The first jaw to touch meets the object where it lies; the other meets it once pushed (phase 2).
  const double shift = -(x.t_min + x.t_max) / 2, half = (x.t_max - x.t_min) / 2;
  r_.first_touch[0] = {true, f_.toWorld(nearestToLine(x.at_min) + cv::Point2d(std::min(0.0, shift), 0)),
                       shift > 0 ? -x.t_min : half};
  r_.first_touch[1] = {true, f_.toWorld(nearestToLine(x.at_max) + cv::Point2d(std::max(0.0, shift), 0)),
                       shift < 0 ? x.t_max : half};
  if (x.t_max - x.t_min < gripper_.min_opening - tol) {
    finish(ExecutionOutcome::Misses, "the object is " + fmt(x.t_max - x.t_min) +
                                         " px across, less than the gripper's minimum opening " +
                                         fmt(gripper_.min_opening) + " px");
    return false;
  }
  const double touch = std::max(-x.t_min, x.t_max);
  const double step = std::max(prm_.step_px, (h0_ - touch) / 100);
  for (h_ = h0_ - step; h_ > touch; h_ -= step) record("approach", {});
  h_ = touch;
  push(x);
  return true;
}

/// Phase 2: the first jaw to touch pushes the object along d until it is centred.
void Simulator::push(const StripExtent& x) {
  const double shift = -(x.t_min + x.t_max) / 2, total = std::abs(shift);
  const double step = std::max(prm_.step_px, total / 100);
  const double sign = shift >= 0 ? 1 : -1;
  for (double done = 0; done < total; done = std::min(total, done + step)) {
    trans_.x = sign * done;
    h_ = std::max(-x.t_min - done * sign, x.t_max + done * sign);
    if (prm_.record_trace) record("push", contactsOf(extent(theta_, trans_, lo(), hi(), true)));
  }
  trans_.x = shift;
  h_ = (x.t_max - x.t_min) / 2;
}

/// One descent step of the squeeze function S(theta, y) (Goldberg 1993): the move of
/// the object that most decreases the jaw separation; false at a local minimum.
bool Simulator::descend(double S) {
  static const double kR = 1 / std::sqrt(2.0);
  static const cv::Point2d kDirs[] = {{1, 0},   {-1, 0},   {0, 1},    {0, -1},
                                      {kR, kR}, {kR, -kR}, {-kR, kR}, {-kR, -kR}};
  for (double scale = 1; scale >= 1.0 / 64; scale /= 2) {
    double best = S - 1e-7;
    int pick = -1;
    const double dy = prm_.step_px * scale, dth = dy / length_;
    for (int i = 0; i < 8; ++i) {
      const double th = theta_ + kDirs[i].x * dth;
      const cv::Point2d tr = trans_ + cv::Point2d(0, kDirs[i].y * dy);
      const StripExtent x = extent(th, tr, lo(), hi(), false);
      if (x.crosses_lo || x.crosses_hi) continue;  // a jaw would cut into the object
      const double s = x.any ? x.t_max - x.t_min : 0;
      if (s < best) best = s, pick = i;
    }
    if (pick >= 0) {
      theta_ += kDirs[pick].x * dth;
      trans_.y += kDirs[pick].y * dy;
      return true;
    }
  }
  return false;
}

/// Phase 3: squeeze until the contacts are antipodal, the object leaves the pads,
/// or no move decreases the separation.
void Simulator::squeeze() {
  const double mu = prm_.mu;
  for (int k = 0; k < prm_.max_steps; ++k) {
    StripExtent x = extent(theta_, trans_, lo(), hi(), true);
    if (!x.any) {
      record("squeeze", {});
      finish(ExecutionOutcome::Slips,
             "the object was squeezed out of the pads (turned " + fmt(theta_ * kRadToDeg) + " deg)");
      return;
    }
    const double dx = -(x.t_min + x.t_max) / 2;
    trans_.x += dx;
    for (auto* v : {&x.at_min, &x.at_max})
      for (auto& p : *v) p.local.x += dx;
    x.t_min += dx;
    x.t_max += dx;
    const double S = x.t_max - x.t_min;
    h_ = S / 2;
    const JawContact j1 = jawContact(x.at_min, 0, x.t_min), j2 = jawContact(x.at_max, 1, x.t_max);
    r_.contacts = worldContacts(j1, j2, f_);
    r_.final_opening_px = S;
    if (S < gripper_.min_opening) {
      record("squeeze", r_.contacts);
      finish(ExecutionOutcome::Slips,
             "the jaws closed to the gripper's minimum opening without a stable grip");
      return;
    }
    if (antipodal(j1, j2, mu)) {
      record("held", r_.contacts);
      finish(ExecutionOutcome::Holds,
             "held: the line between the contacts lies inside both friction cones (mu = " + fmt(mu) +
                 ") after turning " + fmt(theta_ * kRadToDeg) + " deg");
      const cv::Point2d centroid = pivot_ + f_.dirToWorld(trans_);
      r_.epsilon = resistanceEpsilon(r_.contacts, mu, centroid, length_);
      return;
    }
    record("squeeze", r_.contacts);
    if (!descend(S)) {
      finish(ExecutionOutcome::Slips, "no stable grip: the contacts are outside the friction cones (mu = " +
                                          fmt(mu) + ") and no motion of the object narrows the jaws");
      return;
    }
  }
  finish(ExecutionOutcome::Slips,
         "no stable grip after " + std::to_string(prm_.max_steps) + " squeeze steps");
}

void Simulator::run() {
  if (approach()) squeeze();
}

bool finiteGeometry(const ExecutionObject& obj, const ExecutionGrasp& g, const GripperProfile& gr) {
  if (!std::isfinite(g.center_px.x) || !std::isfinite(g.center_px.y) || !std::isfinite(g.angle_deg) ||
      !std::isfinite(g.opening_px) || g.opening_px < 0)
    return false;
  for (const auto& c : obj.contours)
    for (const auto& p : c)
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  return std::isfinite(gr.jaw_width) && gr.jaw_width > 0;
}
}  // namespace

ExecutionResult simulateExecution(const ExecutionObject& obj, const ExecutionGrasp& g,
                                  const GripperProfile& gripper, const ExecutionParams& params) {
  if (!(params.mu >= 0) || !std::isfinite(params.mu))
    throw ParameterError("execution: mu must be >= 0 (resolve its default with frictionFor), got " +
                         std::to_string(params.mu));
  if (gripper.unit != LengthUnit::Px)
    throw ParameterError("execution: the gripper profile must be in px (toPx)");
  if (!(params.step_px > 0) || !(params.contact_tolerance_px > 0))
    throw ParameterError("execution: step_px and contact_tolerance_px must be > 0");
  ExecutionResult r;
  r.mu = params.mu;
  if (!finiteGeometry(obj, g, gripper)) {
    r.message = "invalid input: non-finite grasp, contour point or jaw width";
    return r;
  }
  Simulator sim(obj, g, gripper, params, r);
  sim.run();
  return r;
}

}  // namespace gw
