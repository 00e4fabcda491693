#include "control/control_law.hpp"

#include "common/param_table.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

namespace gw {

namespace {
/// Parameter control_dof: "4" or "6".
inline constexpr auto kDofTable = makeEnumTable<int>("control_dof", {{4, "4"}, {6, "6"}});
}  // namespace

const ParamTable<ControlParams>& ControlParams::table() {
  using F = ParamFields<ControlParams>;
  using P = ControlParams;
  static const ParamTable<ControlParams> t(
      "control",
      {
          F::real("lambda_per_s", &P::lambda_per_s, 0.0, 10.0, "1/s",
                  "gain lambda of the proportional law (eq. 6.34)"),
          F::choice("control_dof", &P::dof, kDofTable,
                    "controlled d.o.f.: 4 = Vx,Vy,Vz,wz (eq. 6.5), 6 = all (6.6)"),
          F::choice("interaction_matrix", &P::interaction, kInteractionAtTable,
                    "where the interaction matrix is evaluated: at the targets (eq. 6.24), current, or mean"),
          F::real("max_linear_mps", &P::max_linear_mps, 0.0, 2.0, "m/s",
                  "saturation of the linear velocity norm"),
          F::real("max_angular_radps", &P::max_angular_radps, 0.0, 10.0, "rad/s",
                  "saturation of the angular velocity norm"),
          F::real("convergence_threshold_px", &P::convergence_threshold_px, 0.0, 100.0, "px",
                  "converged when every grasp point is closer than this to its target..."),
          F::integer("convergence_frames", &P::convergence_frames, 1, 1000, "frames",
                     "...for this many consecutive frames"),
          F::boolean("error_smoothing", &P::smoothing, "smooth the features over two frames (eq. 6.33)"),
          F::real("min_depth_m", &P::min_depth_m, 0.0, 100.0, "m",
                  "a grasp-point depth below this is implausible (stop)"),
          F::real("max_depth_m", &P::max_depth_m, 0.0, 1000.0, "m",
                  "a grasp-point depth above this is implausible (stop)"),
          F::real("image_margin_px", &P::image_margin_px, 0.0, 100.0, "px",
                  "a grasp point closer than this to the border has left the image (stop)"),
          F::real("rank_tolerance", &P::rank_tolerance, 1e-12, 1e-1, "",
                  "relative singular-value threshold of the pseudo-inverse"),
          F::integer("stall_frames", &P::stall_frames, 0, 100000, "frames",
                     "stop when the pixel error has not improved by 1 % for this many frames (0 = never)"),
      });
  return t;
}

std::vector<ParamSpec> ControlParams::specs() { return table().specs(); }
ControlParams ControlParams::fromParameters(const ParameterSet& p) { return table().fromParameters(p); }
void ControlParams::toParameters(ParameterSet& p) const { table().toParameters(*this, p); }

std::array<ControlCamera, 2> controlCameras(const StereoCalibration& calib) {
  std::array<ControlCamera, 2> out;
  for (int c = 0; c < 2; ++c) {
    const CameraSide side = c == 0 ? CameraSide::Left : CameraSide::Right;
    const CameraIntrinsics& K = calib.camera(side);
    out[c] = ControlCamera{
        K.fx_px(), K.fy_px(), K.u0_px, K.v0_px, K.width_px, K.height_px, calib.mount(side).cMe()};
  }
  return out;
}

std::string ControlLaw::stallCheck(double error_px) {
  if (params_.stall_frames <= 0) return {};
  if (since_best_ == 0 && best_error_px_ == 0) best_error_px_ = error_px;
  if (!stalled_) {
    if (error_px < 0.99 * best_error_px_) {
      best_error_px_ = error_px;
      since_best_ = 1;
    } else if (++since_best_ > params_.stall_frames) {
      stalled_ = true;
    }
  }
  if (!stalled_) return {};
  std::ostringstream ss;
  ss << "stalled: the pixel error (best " << best_error_px_ << " px, now " << error_px
     << " px) did not improve by 1 % in " << params_.stall_frames << " frames";
  return ss.str();
}

void ControlLaw::reset() {
  have_prev_ = false;
  below_ = 0;
}

namespace {
const char* kCam[2] = {"left", "right"};

void stop(ControlOutput& o, StopReason r, std::string text) {
  o.state = ControlState::Stopped;
  o.reason = r;
  o.reason_text = std::move(text);
  o.velocity.setZero();
}

/// `o` as a default ControlOutput; its strings are emptied by assignment, which keeps their storage.
void clearKeepingText(ControlOutput& o) {
  static const ControlOutput kDefault;
  o = kDefault;
}

bool finite(const cv::Point2d& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

/// Full observability (thesis 6.3.1): the whole tracked object inside
/// both images, `margin_px` from the border. Empty when it is, else the reason.
std::string objectObservability(const std::array<ObjectView, 2>& obj,
                                const std::array<ControlCamera, 2>& cams, double margin_px) {
  for (int c = 0; c < 2; ++c) {
    const ObjectView& v = obj[c];
    if (!v.known) continue;
    const cv::Rect2d& b = v.box_px;
    const double m = margin_px;
    const bool outside = !(b.x >= m && b.y >= m && b.x + b.width - 1 <= cams[c].width_px - 1 - m &&
                           b.y + b.height - 1 <= cams[c].height_px - 1 - m);
    if (!v.touches_border && !outside) continue;
    std::ostringstream ss;
    ss << "the tracked object " << (v.touches_border ? "touches the border of" : "leaves") << " the "
       << kCam[c] << " image (box u " << b.x << ".." << b.x + b.width - 1 << ", v " << b.y << ".."
       << b.y + b.height - 1 << " px, margin " << m
       << " px): full observability of the object is required (thesis 6.3.1)";
    return ss.str();
  }
  return {};
}

/// The d.o.f. restriction of thesis 6.3.1: empty when `dof` is allowed.
std::string dofRestriction(int dof, const ControlInput& in) {
  if (dof <= in.translation_dof) return {};
  std::ostringstream ss;
  ss << dof << "-d.o.f. control on a " << in.translation_dof << "-d.o.f. grasp translation ("
     << in.translation_name
     << "): the tracked grasp points are only valid for image-plane translation, rotation and scale; "
        "roll and pitch of the head are not (thesis 6.3.1). Use 4 d.o.f. or the homography translation";
  return ss.str();
}
/// Normalized features (6.2-6.4) of the current and target points, with the checks that
/// stop the robot (non-finite, out of the image, implausible depth): the stop reason, if any.
std::optional<std::pair<StopReason, std::string>> features(const ControlInput& in,
                                                           const std::array<ControlCamera, 2>& cams,
                                                           const ControlParams& P, ControlOutput& o,
                                                           std::array<std::array<PointFeature, 2>, 2>& cur,
                                                           std::array<std::array<PointFeature, 2>, 2>& des) {
  double error2_px2 = 0;  ///< max squared pixel distance to the target
  for (int c = 0; c < 2; ++c)
    for (int i = 0; i < 2; ++i) {
      const cv::Point2d& p = in.current_px[c][i];
      const cv::Point2d& q = in.target_px[c][i];
      if (!finite(p) || !finite(q) || !std::isfinite(in.target_Z_m[c][i]))
        return std::pair{StopReason::NotFinite,
                         std::string("non-finite grasp point or target in the ") + kCam[c] + " image"};
      const ControlCamera& K = cams[c];
      const double m = P.image_margin_px;
      if (p.x < m || p.y < m || p.x > K.width_px - 1 - m || p.y > K.height_px - 1 - m) {
        std::ostringstream ss;
        ss << "grasp point " << i + 1 << " at (" << p.x << ", " << p.y << ") px left the " << kCam[c]
           << " image";
        return std::pair{StopReason::FeatureOutOfImage, ss.str()};
      }
      const double Zt = in.target_Z_m[c][i];
      const double Zc = in.current_Z_m[c][i];
      auto implausible = [&](double Z) { return !(Z >= P.min_depth_m && Z <= P.max_depth_m); };
      const bool need_current = P.interaction != InteractionAt::Desired;
      if (implausible(Zt) || (std::isfinite(Zc) && implausible(Zc)) || (need_current && !std::isfinite(Zc))) {
        std::ostringstream ss;
        ss << kCam[c] << " grasp point " << i + 1 << ": depth target " << Zt << " m, current " << Zc
           << " m outside [" << P.min_depth_m << ", " << P.max_depth_m << "] m";
        return std::pair{StopReason::DepthImplausible, ss.str()};
      }
      const cv::Point2d n = normalize(K, p), nd = normalize(K, q);
      cur[c][i] = {n.x, n.y, std::isfinite(Zc) ? Zc : Zt};
      des[c][i] = {nd.x, nd.y, Zt};
      o.s.segment<2>(4 * c + 2 * i) << n.x, n.y;
      o.s_star.segment<2>(4 * c + 2 * i) << nd.x, nd.y;
      const double dx = p.x - q.x, dy = p.y - q.y;
      error2_px2 = std::max(error2_px2, dx * dx + dy * dy);
    }
  o.pixel_error_px = std::sqrt(error2_px2);  // max |p - p*| (sqrt is monotonic)
  return std::nullopt;
}

std::string rankNote(int dof, int rank) {
  std::ostringstream ss;
  ss << dof << "-dof interaction matrix has rank " << rank;
  if (dof == 6 && rank == 5)
    ss << ": the rotation about the 3D line through the two grasp points is unobservable (left "
          "uncontrolled)";
  else
    ss << ": motion along the unobservable direction is left uncontrolled";
  return ss.str();
}

/// The restrictions checked before any feature is computed (thesis 6.3): a grasp tracked in both
/// images, the whole object observable, a computed and feasible target. The stop reason, or none.
std::optional<std::pair<StopReason, std::string>> inputStop(const ControlInput& in,
                                                            const std::array<ControlCamera, 2>& cams,
                                                            double image_margin_px) {
  // Full observability first: an object cut by the image border also loses its grasp, and the
  // border is the reason to report.
  if (std::string why = objectObservability(in.object, cams, image_margin_px); !why.empty())
    return std::make_pair(StopReason::ObjectOutOfImage, std::move(why));
  if (!in.grasp_valid) {
    if (in.tracking_note.empty())
      return std::make_pair(StopReason::NoGrasp, std::string("no grasp is tracked in both images"));
    return std::make_pair(StopReason::TrackingLost, in.tracking_note);
  }
  if (!in.target_valid)
    return std::make_pair(StopReason::NoTarget,
                          in.target_note.empty() ? std::string("no target grasp computed") : in.target_note);
  if (!in.target_feasible)
    return std::make_pair(StopReason::TargetInfeasible, "target infeasible: " + in.target_note);
  return std::nullopt;
}
}  // namespace

ControlOutput ControlLaw::compute(const ControlInput& in, const std::array<ControlCamera, 2>& cams) {
  ControlOutput o;
  compute(in, cams, o);
  return o;
}

void ControlLaw::compute(const ControlInput& in, const std::array<ControlCamera, 2>& cams, ControlOutput& o) {
  const ControlParams& P = params_;
  clearKeepingText(o);
  o.dof = P.dof;
  o.dof_warning = dofWarning(in);
  if (in.new_grasp) {
    reset();
    stalled_ = false, since_best_ = 0, best_error_px_ = 0;
  }
  if (auto why = inputStop(in, cams, P.image_margin_px)) {
    reset();
    return stop(o, why->first, std::move(why->second));
  }
  // Features and finiteness.
  std::array<std::array<PointFeature, 2>, 2> cur{}, des{};
  if (auto why = features(in, cams, P, o, cur, des)) {
    reset();
    return stop(o, why->first, std::move(why->second));
  }
  if (std::string why = stallCheck(o.pixel_error_px); !why.empty()) {
    reset();
    return stop(o, StopReason::Stalled, std::move(why));
  }
  // Smoothing (6.33).
  o.s_bar = (P.smoothing && have_prev_) ? Vector8(0.5 * (o.s + s_prev_)) : o.s;
  s_prev_ = o.s;
  have_prev_ = true;
  o.error_norm = (o.s - o.s_star).norm();
  // Interaction matrix and its pseudo-inverse (6.28-6.31): once per target at the desired features.
  const InverseInteraction& inv =
      inverse_.update(cur, des, cams[0].cMe, cams[1].cMe, P.interaction, P.dof, P.rank_tolerance);
  o.rank = inv.rank;
  o.rank_deficient = inv.rank < P.dof;
  o.unobservable_motion = inv.unobservable_motion;
  if (o.rank_deficient) o.rank_note = rankNoteText(P.dof, inv.rank);
  if (inv.rank < 4) {
    reset();
    return stop(o, StopReason::Singular,
                "interaction matrix rank " + std::to_string(inv.rank) + " (grasp points coincide?)");
  }
  // The law (6.32, 6.34, 6.35): v_e = -lambda L^+ (s_bar - s*).
  const Vector6 v6 = inv.apply(o.s_bar - o.s_star, -P.lambda_per_s);
  if (!v6.allFinite()) {
    reset();
    return stop(o, StopReason::NotFinite, "the control law produced a non-finite velocity");
  }
  o.velocity_unsaturated = v6;
  // Saturation: one common factor keeps the direction of the whole screw.
  const double nl = v6.head<3>().norm(), na = v6.tail<3>().norm();
  double k = 1.0;
  if (nl > P.max_linear_mps) k = std::min(k, P.max_linear_mps / nl);
  if (na > P.max_angular_radps) k = std::min(k, P.max_angular_radps / na);
  o.saturated = k < 1.0;
  o.velocity = k * v6;
  // Convergence (K frames below the threshold).
  below_ = o.pixel_error_px < P.convergence_threshold_px ? below_ + 1 : 0;
  o.frames_below_threshold = below_;
  o.reason = StopReason::None;
  if (below_ >= P.convergence_frames && !in.grasp_ready) {
    o.state = ControlState::Moving;
    o.awaiting_grasp = true;
    o.reason_text = in.ready_note;
    return;
  }
  if (below_ >= P.convergence_frames) {
    o.state = ControlState::Converged;
    char text[160];  // written in place: after the first, a converged step allocates nothing
    std::snprintf(text, sizeof text, "converged: grasp-point error below %f px for %d frames",
                  P.convergence_threshold_px, below_);
    if (o.reason_text.capacity() < sizeof text) o.reason_text.reserve(sizeof text);
    o.reason_text.assign(text);
    o.velocity.setZero();
    return;
  }
  o.state = ControlState::Moving;
}

const std::string& ControlLaw::dofWarning(const ControlInput& in) {
  if (warning_dof_ != params_.dof || warning_translation_dof_ != in.translation_dof ||
      warning_name_ != in.translation_name) {
    warning_dof_ = params_.dof;
    warning_translation_dof_ = in.translation_dof;
    warning_name_ = in.translation_name;
    warning_ = dofRestriction(params_.dof, in);
  }
  return warning_;
}

const std::string& ControlLaw::rankNoteText(int dof, int rank) {
  if (note_dof_ != dof || note_rank_ != rank) {
    note_dof_ = dof;
    note_rank_ = rank;
    note_ = rankNote(dof, rank);
  }
  return note_;
}

}  // namespace gw
