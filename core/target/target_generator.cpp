#include "target/target_generator.hpp"

#include "common/geometry.hpp"
#include "common/param_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

namespace gw {

const ParamTable<TargetParams>& TargetParams::table() {
  using F = ParamFields<TargetParams>;
  using P = TargetParams;
  static const ParamTable<TargetParams> t(
      "target",
      {
          F::real("observability_margin_px", &P::observability_margin_px, 0.0, 200.0, "px",
                  "the target bounding box must lie this far inside both images (observability test)"),
          F::real("extra_clearance_m", &P::extra_clearance_m, -0.5, 0.5, "m",
                  "added to the landmark-grasp distance d_ln,g (eq. 6.7)"),
          F::boolean("recompute_target_every_frame", &P::recompute_every_frame,
                     "recompute the target every frame (thesis: only for a new grasp, thesis 6.4)"),
          F::real("landmark_depth_m", &P::landmark_depth_m, 0.01, 10.0, "m",
                  "default landmark (when none is learned or loaded): target depth from the left camera"),
          F::real("landmark_offset_y_m", &P::landmark_offset_y_m, -2.0, 2.0, "m",
                  "default landmark: offset along Y of the gripper frame (towards the finger border)"),
          F::real("landmark_length_m", &P::landmark_length_m, 0.001, 2.0, "m",
                  "default landmark: length = maximum finger opening"),
      });
  return t;
}

std::vector<ParamSpec> TargetParams::specs() { return table().specs(); }
TargetParams TargetParams::fromParameters(const ParameterSet& p) { return table().fromParameters(p); }
void TargetParams::toParameters(ParameterSet& p) const { table().toParameters(*this, p); }

namespace {
const char* kCam[2] = {"left", "right"};
constexpr CameraSide kSide[2] = {CameraSide::Left, CameraSide::Right};
constexpr double kRotationTieDeg = 1.0;  ///< the other base must save more than this to be chosen

cv::Point2d rotate(const cv::Point2d& p, double c, double s) {
  return {c * p.x - s * p.y, s * p.x + c * p.y};
}

/// Corners of the box of `obj` aligned with angle a (rad): rotate by -a, min/max, rotate back.
/// Order in the rotated frame: (min,min), (max,min), (max,max), (min,max).
std::array<cv::Point2d, 4> alignedBox(const ObjectDescription& obj, double a, double* vmin, double* vmax) {
  const double c = std::cos(a), s = std::sin(a);
  double u0 = std::numeric_limits<double>::max(), u1 = -u0, v0 = u0, v1 = -u0;
  for (const cv::Point2d& p : obj.external().points) {
    const cv::Point2d q = rotate(p, c, -s);
    u0 = std::min(u0, q.x), u1 = std::max(u1, q.x), v0 = std::min(v0, q.y), v1 = std::max(v1, q.y);
  }
  *vmin = v0;
  *vmax = v1;
  return {rotate({u0, v0}, c, s), rotate({u1, v0}, c, s), rotate({u1, v1}, c, s), rotate({u0, v1}, c, s)};
}

bool insideImage(const CameraIntrinsics& K, const cv::Point2d& p, double m) {
  return p.x >= m - 0.5 && p.y >= m - 0.5 && p.x <= K.width_px - 0.5 - m && p.y <= K.height_px - 0.5 - m;
}

TargetResult fail(TargetResult r, TargetStatus s, std::string msg) {
  r.status = s;
  r.message = std::move(msg);
  return r;
}

/// Alg. 6.3 on the current grasp, in the left camera frame.
struct GraspMeasure {
  Eigen::Vector3d Pgc, g;            ///< grasp centre, unit P_g1 -> P_g2
  std::array<Eigen::Vector3d, 4> B;  ///< aligned-box corners (alignedBox order)
  bool near_is_min = true;           ///< the box side closer to the grasp line is the (min,min)-(max,min) one
};

/// The base-dependent parameters of alg. 6.3-6.4 for the base segment A-Bc (far side Oa-Ob).
struct BaseModel {
  double d_lng_m = 0, h_bb_m = 0, w_bb1_m = 0, w_bb2_m = 0;
  Eigen::Vector3d D{0, 0, 0};  ///< unit, from the grasp centre towards the base
};

std::optional<BaseModel> baseModel(const GraspMeasure& m, const Eigen::Vector3d& A, const Eigen::Vector3d& Bc,
                                   const Eigen::Vector3d& Oa, const Eigen::Vector3d& Ob) {
  Eigen::Vector3d b = Bc - A;
  if (b.norm() < 1e-12) return std::nullopt;
  b.normalize();
  auto foot = [&](const Eigen::Vector3d& P, const Eigen::Vector3d& Q) { return Q + ((P - Q).dot(b)) * b; };
  const Eigen::Vector3d Pblt = foot(m.Pgc, A);
  BaseModel bm;
  bm.d_lng_m = (m.Pgc - Pblt).norm();
  Eigen::Vector3d D = Pblt - foot(m.Pgc, Oa);  // from the far side towards the base
  if (D.norm() < 1e-12) return std::nullopt;
  D.normalize();
  bm.D = D;
  bm.h_bb_m = 0.5 * (std::abs((Oa - Pblt).dot(D)) + std::abs((Ob - Pblt).dot(D)));
  const double ta = (A - Pblt).dot(m.g), tb = (Bc - Pblt).dot(m.g);
  bm.w_bb1_m = -std::min(ta, tb);
  bm.w_bb2_m = std::max(ta, tb);
  return bm;
}

/// Alg. 6.3: triangulated grasp points, mean inclination, aligned boxes (fills `r`).
/// Empty on success, else the failed result.
std::optional<TargetResult> measureGrasp(const TargetInput& in, const StereoCalibration& calib,
                                         TargetResult& r, GraspMeasure& m) {
  std::array<Eigen::Vector3d, 2> Pg;
  for (int i = 0; i < 2; ++i) {
    const StereoPoint sp = triangulate(calib, in.grasp_px[0][i], in.grasp_px[1][i]);
    if (!sp.valid || !(sp.disparity > 0)) {
      std::ostringstream ss;
      ss << "grasp point " << i + 1 << ": disparity " << sp.disparity_px << " px (must be > 0)";
      return fail(r, TargetStatus::TriangulationFailed, ss.str());
    }
    Pg[i] = sp.P_l_m;
    r.current_P_m[0][i] = sp.P_l_m;
    r.current_P_m[1][i] = sp.P_r_m;
  }
  r.d_g12_m = (Pg[1] - Pg[0]).norm();
  if (!(r.d_g12_m > 0))
    return fail(r, TargetStatus::TriangulationFailed, "the two grasp points coincide in 3D");
  m.g = (Pg[1] - Pg[0]) / r.d_g12_m;
  m.Pgc = 0.5 * (Pg[0] + Pg[1]);
  double sx = 0, sy = 0;  // circular mean of the grasp-line inclinations of both images
  for (int c = 0; c < 2; ++c) {
    const cv::Point2d d = in.grasp_px[c][1] - in.grasp_px[c][0];
    const double a = std::atan2(d.y, d.x);
    sx += std::cos(a), sy += std::sin(a);
  }
  const double alpha = std::atan2(sy, sx);
  r.alpha_deg = alpha * kRadToDeg;
  double vmin[2], vmax[2];
  for (int c = 0; c < 2; ++c) r.current_box_px[c] = alignedBox(*in.objects[c], alpha, &vmin[c], &vmax[c]);
  for (int k = 0; k < 4; ++k) {
    const StereoPoint sp = triangulate(calib, r.current_box_px[0][k], r.current_box_px[1][k]);
    if (!sp.valid || !(sp.disparity > 0))
      return fail(r, TargetStatus::TriangulationFailed,
                  "bounding-box corner " + std::to_string(k + 1) + ": disparity " +
                      std::to_string(sp.disparity_px) + " px");
    m.B[k] = sp.P_l_m;
  }
  // Base segment: the side parallel to the grasp line closest to it (left image, rotated frame).
  const double c0 = std::cos(alpha), s0 = std::sin(alpha);
  const double vg = 0.5 * (rotate(in.grasp_px[0][0], c0, -s0).y + rotate(in.grasp_px[0][1], c0, -s0).y);
  m.near_is_min = std::abs(vg - vmin[0]) <= std::abs(vmax[0] - vg);
  return std::nullopt;
}

/// Eq. 6.7-6.17 for one base model and the feasibility tests of 6.4.4 (fills `r`).
void placeTarget(TargetResult& r, const BaseModel& bm, const Eigen::Vector3d& g,
                 const StereoCalibration& calib, const LandmarkSegment& lm, const TargetParams& params) {
  const Eigen::Vector3d z(0, 0, 1);
  const LandmarkFrame lml = landmarkFrame(lm, calib, CameraSide::Left);
  const double o_cur = g.cross(bm.D).dot(z) >= 0 ? 1.0 : -1.0;
  const double o_lm = lml.V_ln.cross(lml.V_lnn).dot(z) >= 0 ? 1.0 : -1.0;
  r.side = static_cast<int>(o_cur * o_lm);
  r.d_lng_m = bm.d_lng_m, r.h_bb_m = bm.h_bb_m, r.w_bb1_m = bm.w_bb1_m, r.w_bb2_m = bm.w_bb2_m;
  r.d_ln12_m = lml.length_m;
  const double dlng = r.d_lng_m + params.extra_clearance_m;
  std::vector<std::string> not_observable;
  for (int c = 0; c < 2; ++c) {
    const LandmarkFrame L = landmarkFrame(lm, calib, kSide[c]);
    const CameraIntrinsics& K = calib.camera(kSide[c]);
    const Eigen::Vector3d Pgc_t = L.Pc + dlng * L.V_lnn;             // (6.7)
    r.target_P_m[c][0] = Pgc_t + r.side * 0.5 * r.d_g12_m * L.V_ln;  // (6.8)
    r.target_P_m[c][1] = Pgc_t - r.side * 0.5 * r.d_g12_m * L.V_ln;  // (6.9)
    std::array<Eigen::Vector3d, 4> Pbb;
    Pbb[0] = L.Pc + r.side * r.w_bb1_m * L.V_ln;  // (6.12)
    Pbb[3] = L.Pc - r.side * r.w_bb2_m * L.V_ln;  // (6.13)
    Pbb[1] = Pbb[0] + r.h_bb_m * L.V_lnn;         // (6.14)
    Pbb[2] = Pbb[3] + r.h_bb_m * L.V_lnn;         // (6.15)
    for (int i = 0; i < 2; ++i) {
      auto p = project(K, r.target_P_m[c][i]);  // (6.10-6.11)
      r.target_px[c][i] = p ? *p : cv::Point2d(NAN, NAN);
      if (!p || !insideImage(K, *p, params.observability_margin_px))
        not_observable.push_back(std::string("target grasp point ") + std::to_string(i + 1) +
                                 " outside the " + kCam[c] + " image");
    }
    for (int k = 0; k < 4; ++k) {
      auto p = project(K, Pbb[k]);  // (6.16-6.17)
      r.target_box_px[c][k] = p ? *p : cv::Point2d(NAN, NAN);
      if (!p || !insideImage(K, *p, params.observability_margin_px)) {
        std::ostringstream ss;
        ss << "target box corner " << k + 1 << " at (" << r.target_box_px[c][k].x << ", "
           << r.target_box_px[c][k].y << ") px outside the " << kCam[c] << " image";
        not_observable.push_back(ss.str());
      }
    }
  }
  r.size_test_ok = r.d_g12_m <= r.d_ln12_m;
  r.observability_test_ok = not_observable.empty();
  std::ostringstream why;
  if (!r.size_test_ok)
    why << "grasp-size test: grasp " << r.d_g12_m * 1000 << " mm longer than the landmark "
        << r.d_ln12_m * 1000 << " mm";
  if (!r.observability_test_ok) {
    if (!r.size_test_ok) why << "; ";
    why << "observability test: " << not_observable.front();
    if (not_observable.size() > 1) why << " (+" << not_observable.size() - 1 << " more)";
  }
  r.status = r.size_test_ok && r.observability_test_ok ? TargetStatus::Ok : TargetStatus::Infeasible;
  r.message = why.str();
}

/// Signed rotation (deg, (-180, 180]) of the grasp line p1 -> p2 onto p1* -> p2*, left image.
double lineRotationDeg(const std::array<cv::Point2d, 2>& cur, const std::array<cv::Point2d, 2>& tgt) {
  const cv::Point2d a = cur[1] - cur[0], b = tgt[1] - tgt[0];
  const double d = std::atan2(a.x * b.y - a.y * b.x, a.x * b.x + a.y * b.y) * 180.0 / M_PI;
  return std::isfinite(d) ? d : 180.0;
}
}  // namespace

TargetResult computeTarget(const TargetInput& in, const StereoCalibration& calib, const LandmarkSegment& lm,
                           const TargetParams& params) {
  TargetResult r;
  r.computed_this_frame = true;
  r.landmark_px = lm.p_px;
  if (!in.grasp_valid) return fail(r, TargetStatus::NoGrasp, "no grasp in both images");
  for (int c = 0; c < 2; ++c)
    if (!in.objects[c] || in.objects[c]->empty())
      return fail(r, TargetStatus::NoObject,
                  std::string("no object description in the ") + kCam[c] + " image");
  GraspMeasure m;
  if (auto failed = measureGrasp(in, calib, r, m)) return *failed;
  const auto& B = m.B;
  // Thesis base (the box side closer to the grasp line) and the gripper-symmetric one
  // (the farther side: the object turned by 180 deg, p1 and p2 swap their targets).
  const std::optional<BaseModel> near =
      m.near_is_min ? baseModel(m, B[0], B[1], B[3], B[2]) : baseModel(m, B[3], B[2], B[0], B[1]);
  const std::optional<BaseModel> far =
      m.near_is_min ? baseModel(m, B[3], B[2], B[0], B[1]) : baseModel(m, B[0], B[1], B[3], B[2]);
  if (!near || !far) return fail(r, TargetStatus::NoObject, "degenerate object bounding box");
  TargetResult rn = r, rf = r;
  placeTarget(rn, *near, m.g, calib, lm, params);
  placeTarget(rf, *far, m.g, calib, lm, params);
  rn.rotation_deg = rf.alternative_rotation_deg = lineRotationDeg(in.grasp_px[0], rn.target_px[0]);
  rf.rotation_deg = rn.alternative_rotation_deg = lineRotationDeg(in.grasp_px[0], rf.target_px[0]);
  rn.alternative_feasible = rf.feasible();
  rf.alternative_feasible = rn.feasible();
  rf.far_base = true;
  // Feasible first; then the smaller rotation (the thesis's base unless the other saves > 1 deg).
  const bool take_far = rf.feasible() != rn.feasible()
                            ? rf.feasible()
                            : std::abs(rf.rotation_deg) < std::abs(rn.rotation_deg) - kRotationTieDeg;
  return take_far ? rf : rn;
}

TargetResult TargetGenerator::update(const TargetInput& in, const StereoCalibration& calib) {
  if (!landmark_) {
    TargetResult r;
    r.status = TargetStatus::NoLandmark;
    r.message =
        "no landmark segment: learn one (grasp-cli landmark) or load a calibration file with a landmark "
        "section";
    return r;
  }
  if (!in.grasp_valid) {
    TargetResult r;
    r.status = TargetStatus::NoGrasp;
    r.message = "no grasp tracked in both images";
    r.landmark_px = landmark_->p_px;
    return r;
  }
  if (last_ && !in.new_grasp && !params_.recompute_every_frame) {
    TargetResult r = *last_;
    r.computed_this_frame = false;
    return r;
  }
  TargetResult r = computeTarget(in, calib, *landmark_, params_);
  if (r.valid())
    last_ = r;
  else
    last_.reset();
  return r;
}

}  // namespace gw
