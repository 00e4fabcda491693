#include "target/target_generator.hpp"

#include "common/geometry.hpp"
#include "common/param_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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
                     "recompute the target every frame (thesis: only for a new grasp, l. 1943)"),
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
  // Alg. 6.3: 3D grasp points.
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
  const Eigen::Vector3d g = (Pg[1] - Pg[0]) / r.d_g12_m;
  const Eigen::Vector3d Pgc = 0.5 * (Pg[0] + Pg[1]);
  // Mean inclination of the grasp line (circular mean of both images).
  double sx = 0, sy = 0;
  for (int c = 0; c < 2; ++c) {
    const cv::Point2d d = in.grasp_px[c][1] - in.grasp_px[c][0];
    const double a = std::atan2(d.y, d.x);
    sx += std::cos(a), sy += std::sin(a);
  }
  const double alpha = std::atan2(sy, sx);
  r.alpha_deg = alpha * kRadToDeg;
  // Aligned boxes, corners triangulated as correspondences.
  double vmin[2], vmax[2];
  for (int c = 0; c < 2; ++c) r.current_box_px[c] = alignedBox(*in.objects[c], alpha, &vmin[c], &vmax[c]);
  std::array<Eigen::Vector3d, 4> B;
  for (int k = 0; k < 4; ++k) {
    const StereoPoint sp = triangulate(calib, r.current_box_px[0][k], r.current_box_px[1][k]);
    if (!sp.valid || !(sp.disparity > 0))
      return fail(r, TargetStatus::TriangulationFailed,
                  "bounding-box corner " + std::to_string(k + 1) + ": disparity " +
                      std::to_string(sp.disparity_px) + " px");
    B[k] = sp.P_l_m;
  }
  // Base segment: the side parallel to the grasp line closest to it (left image, rotated frame).
  const double c0 = std::cos(alpha), s0 = std::sin(alpha);
  const double vg = 0.5 * (rotate(in.grasp_px[0][0], c0, -s0).y + rotate(in.grasp_px[0][1], c0, -s0).y);
  const bool base_is_min = std::abs(vg - vmin[0]) <= std::abs(vmax[0] - vg);
  const Eigen::Vector3d Ba = base_is_min ? B[0] : B[3], Bb = base_is_min ? B[1] : B[2];
  const Eigen::Vector3d Oa = base_is_min ? B[3] : B[0], Ob = base_is_min ? B[2] : B[1];
  Eigen::Vector3d b = Bb - Ba;
  if (b.norm() < 1e-12) return fail(r, TargetStatus::NoObject, "degenerate object bounding box");
  b.normalize();
  auto foot = [&](const Eigen::Vector3d& P, const Eigen::Vector3d& A) { return A + ((P - A).dot(b)) * b; };
  const Eigen::Vector3d Pblt = foot(Pgc, Ba);
  r.d_lng_m = (Pgc - Pblt).norm();
  Eigen::Vector3d D = Pblt - foot(Pgc, Oa);  // from the far side towards the base
  r.h_bb_m = 0.5 * (std::abs((Oa - Pblt).dot(D.normalized())) + std::abs((Ob - Pblt).dot(D.normalized())));
  if (D.norm() < 1e-12) return fail(r, TargetStatus::NoObject, "object bounding box has no height");
  D.normalize();
  const double ta = (Ba - Pblt).dot(g), tb = (Bb - Pblt).dot(g);
  r.w_bb1_m = -std::min(ta, tb);
  r.w_bb2_m = std::max(ta, tb);
  // Sign (rotation, not mirror image) and the target models per camera.
  const Eigen::Vector3d z(0, 0, 1);
  const LandmarkFrame lml = landmarkFrame(lm, calib, CameraSide::Left);
  const double o_cur = g.cross(D).dot(z) >= 0 ? 1.0 : -1.0;
  const double o_lm = lml.V_ln.cross(lml.V_lnn).dot(z) >= 0 ? 1.0 : -1.0;
  r.side = static_cast<int>(o_cur * o_lm);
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
  // Feasibility (6.4.4).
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
  return r;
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
