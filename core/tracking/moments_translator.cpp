#include "tracking/moments_translator.hpp"

#include <cmath>
#include <sstream>

#include "common/geometry.hpp"
#include "perception/contour_ops.hpp"
#include "tracking/contour_geometry.hpp"

namespace gw {
namespace {

struct Frame {
  cv::Point2d c, e;
  double scale = 1;  // sqrt(area)
  double skew = 0;
  cv::Point2d perp() const { return {-e.y, e.x}; }
};

/// f.skew = skew (the skewness along the cue axis), turned to >= 0 with f.e.
void orientBySkew(Frame& f, double skew) {
  f.skew = skew;
  if (f.skew < 0) {
    f.e = -f.e;
    f.skew = -f.skew;
  }
}

bool usable(const ObjectDescription& o) { return !o.empty() && o.external().size() >= 3; }

double anisotropy(const ShapeMoments& m) {
  const double s = m.inertia_max + m.inertia_min;
  return s > 0 ? (m.inertia_max - m.inertia_min) / s : 0.0;
}

/// Frame with the axis direction of the moments (sign not yet fixed) and the
/// skewness along the major (0) and minor (1) axes.
Frame frameOf(const ShapeMoments& m) {
  Frame f;
  f.c = m.centroid_px;
  f.e = {std::cos(m.theta_min_rad), std::sin(m.theta_min_rad)};
  f.scale = std::sqrt(m.area_px2);
  return f;
}

/// Fixes the sign of f.e so that the skewness along the cue axis (0 = I_min
/// axis, 1 = the perpendicular one; both flip with a 180 deg turn) is >= 0.
void orientFrame(const ObjectDescription& obj, Frame& f, int cue) {
  const cv::Point2d axis = cue == 0 ? f.e : f.perp();
  orientBySkew(f, axisSkewness(obj, f.c, axis));
}

}  // namespace

ShapeMoments descriptionMoments(const ObjectDescription& obj) {
  if (obj.moments.area_px2 > 0) return obj.moments;
  return polygonMoments(obj.contours, 0.0);
}

TranslationResult MomentsTranslator::translate(const GraspPoints& g, const ObjectDescription& ref,
                                               const ObjectDescription& tgt) const {
  TranslationDiagnostics d;
  d.method = name();
  if (!usable(ref))
    return TranslationResult::failure(TranslationFailure::EmptyContour,
                                      "reference description has no contour", d);
  if (!usable(tgt))
    return TranslationResult::failure(TranslationFailure::EmptyContour, "target description has no contour",
                                      d);
  const ShapeMoments mr = descriptionMoments(ref), mt = descriptionMoments(tgt);
  if (mr.area_px2 <= 0 || mt.area_px2 <= 0)
    return TranslationResult::failure(TranslationFailure::EmptyContour, "a description has zero area", d);
  const double ar = anisotropy(mr), at = anisotropy(mt);
  if (ar < params_.anisotropy_min || at < params_.anisotropy_min) {
    std::ostringstream s;
    s << "inertia axes undefined: (Imax-Imin)/(Imax+Imin) = " << (ar < at ? ar : at) << " < "
      << params_.anisotropy_min;
    return TranslationResult::failure(TranslationFailure::IsotropicShape, s.str(), d);
  }
  Frame fr = frameOf(mr), ft = frameOf(mt);
  // Cue for the axis direction: the third-order moment along the axis (major
  // or minor) where the reference is more skewed; the same cue on the target.
  const double ref_major = axisSkewness(ref, fr.c, fr.e), ref_minor = axisSkewness(ref, fr.c, fr.perp());
  const int cue = std::abs(ref_major) >= std::abs(ref_minor) ? 0 : 1;
  orientBySkew(fr, cue == 0 ? ref_major : ref_minor);  // the reference's skewness along the cue axis
  orientFrame(tgt, ft, cue);
  d.ref_skew = fr.skew;
  d.target_skew = ft.skew;
  d.scale = ft.scale / fr.scale;
  d.axis_ambiguous = fr.skew < params_.skew_min || ft.skew < params_.skew_min;

  auto local = [&](cv::Point2d p) {
    const cv::Point2d r = p - fr.c;
    return cv::Point2d(r.dot(fr.e) / fr.scale, r.dot(fr.perp()) / fr.scale);
  };
  const cv::Point2d l1 = local(g.p1_px), l2 = local(g.p2_px);
  auto place = [&](cv::Point2d e, cv::Point2d l) {
    const cv::Point2d perp(-e.y, e.x);
    return ft.c + ft.scale * (l.x * e + l.y * perp);
  };
  cv::Point2d e_primary = ft.e;  // skew sign; the flipped direction is the alternative
  d.rotation_deg = std::atan2(fr.e.x * e_primary.y - fr.e.y * e_primary.x, fr.e.dot(e_primary)) * kRadToDeg;

  TranslationResult r;
  r.diagnostics = d;
  std::string msg;
  TranslatedGrasp primary, flipped;
  const bool ok1 = snapToContour(tgt, place(e_primary, l1), place(e_primary, l2), primary, msg);
  bool ok2 = false;
  std::string msg2;
  if (d.axis_ambiguous) ok2 = snapToContour(tgt, place(-e_primary, l1), place(-e_primary, l2), flipped, msg2);
  if (ok1) {
    r.ok = true;
    r.grasp = primary;
    if (ok2) r.alternatives.push_back(flipped);
  } else if (ok2) {
    r.ok = true;
    r.grasp = flipped;
    r.diagnostics.rotation_deg += r.diagnostics.rotation_deg > 0 ? -180.0 : 180.0;
  } else {
    return TranslationResult::failure(TranslationFailure::GraspLineMissesContour, msg, r.diagnostics);
  }
  std::ostringstream s;
  s << "moments: rotation " << r.diagnostics.rotation_deg << " deg, scale " << d.scale
    << (d.axis_ambiguous ? ", axis direction ambiguous (both tried)" : "");
  r.message = s.str();
  return r;
}

}  // namespace gw
