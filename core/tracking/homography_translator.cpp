#include "tracking/homography_translator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <sstream>

#include "common/geometry.hpp"
#include "perception/contour_ops.hpp"
#include "tracking/contour_geometry.hpp"

namespace gw {
namespace {

/// True if some three of the points are (nearly) collinear relative to their spread.
bool hasCollinearTriple(const std::vector<cv::Point2d>& p) {
  double spread = 0;
  for (const auto& a : p)
    for (const auto& b : p) spread = std::max(spread, cv::norm(a - b));
  if (spread <= 0) return true;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      for (std::size_t k = j + 1; k < p.size(); ++k)
        if (std::abs(cross(p[j] - p[i], p[k] - p[i])) < 1e-3 * spread * spread) return true;
  return false;
}

double pointSegmentDistance(cv::Point2d p, cv::Point2d a, cv::Point2d b, cv::Point2d* closest) {
  const cv::Point2d d = b - a;
  const double l2 = d.dot(d);
  const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  const cv::Point2d c = a + t * d;
  if (closest) *closest = c;
  return cv::norm(p - c);
}

/// Closest point on the closed polyline q to p.
double closestOnPolyline(const std::vector<cv::Point2d>& q, cv::Point2d p, cv::Point2d* closest) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < q.size(); ++i) {
    cv::Point2d c;
    const double d = pointSegmentDistance(p, q[i], q[(i + 1) % q.size()], &c);
    if (d < best) {
      best = d;
      if (closest) *closest = c;
    }
  }
  return best;
}

}  // namespace

cv::Point2d applyHomography(const cv::Matx33d& h, cv::Point2d p) {
  const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

namespace {

/// Closest-point refinement: `iterations` times, H is refitted to the pairs (p, closest
/// point of the target polyline to H p) over the reference samples.
cv::Matx33d refineHomography(cv::Matx33d h, const std::vector<cv::Point2d>& ref,
                             const std::vector<cv::Point2d>& target, int iterations) {
  for (int it = 0; it < iterations; ++it) {
    std::vector<cv::Point2d> a, b;
    for (const auto& p : ref) {
      cv::Point2d c;
      closestOnPolyline(target, applyHomography(h, p), &c);
      a.push_back(p);
      b.push_back(c);
    }
    cv::Mat hr = cv::findHomography(a, b, 0);
    if (hr.empty()) break;
    h = cv::Matx33d(hr);
  }
  return h;
}

/// True when the projective weight w = h_3 . (x, y, 1) changes sign (or nearly vanishes)
/// over the contour: H maps it across the horizon line.
bool crossesHorizon(const cv::Matx33d& h, const std::vector<cv::Point2d>& contour) {
  const cv::Vec3d row(h(2, 0), h(2, 1), h(2, 2));
  double wmin = std::numeric_limits<double>::infinity(), wmax = -wmin;
  for (const auto& p : contour) {
    const double w = row.dot(cv::Vec3d(p.x, p.y, 1.0));
    wmin = std::min(wmin, w);
    wmax = std::max(wmax, w);
  }
  return wmin * wmax <= 0 ||
         std::min(std::abs(wmin), std::abs(wmax)) < 1e-6 * std::max(std::abs(wmin), std::abs(wmax));
}

/// Median distance (px) from every 4th mapped sample to the target polyline (the median needs no more).
double medianDistance(const std::vector<cv::Point2d>& mapped, const std::vector<cv::Point2d>& target) {
  std::vector<double> dist;
  for (std::size_t i = 0; i < mapped.size(); i += 4)
    dist.push_back(closestOnPolyline(target, mapped[i], nullptr));
  std::nth_element(dist.begin(), dist.begin() + static_cast<long>(dist.size() / 2), dist.end());
  return dist[dist.size() / 2];
}

}  // namespace

TranslationResult HomographyTranslator::translate(const GraspPoints& g, const ObjectDescription& ref,
                                                  const ObjectDescription& tgt) const {
  TranslationDiagnostics d;
  d.method = name();
  if (ref.empty() || ref.external().size() < 3)
    return TranslationResult::failure(TranslationFailure::EmptyContour,
                                      "reference description has no contour", d);
  if (tgt.empty() || tgt.external().size() < 3)
    return TranslationResult::failure(TranslationFailure::EmptyContour, "target description has no contour",
                                      d);
  const auto& cr = ref.external().points;
  const auto& ct = tgt.external().points;

  CurvatureMatchParams mp = params_.matching;
  mp.count = std::max(4, mp.count);
  const CurvatureMatchResult m = matchCurvaturePeaks(cr, ct, mp);
  d.correspondences = m.matches;
  if (!m.ok) return TranslationResult::failure(m.reason, m.message, d);

  std::vector<cv::Point2d> src, dst;
  for (const auto& c : m.matches) {
    src.push_back(c.ref_px);
    dst.push_back(c.target_px);
  }
  if (src.size() == 4 && (hasCollinearTriple(src) || hasCollinearTriple(dst)))
    return TranslationResult::failure(TranslationFailure::DegenerateHomography,
                                      "three of the four correspondences are collinear", d);
  cv::Mat mask;
  const bool robust = params_.ransac && src.size() > 4;
  cv::Mat hm = cv::findHomography(src, dst, robust ? cv::RANSAC : 0, params_.ransac_threshold_px, mask);
  if (hm.empty() || hm.rows != 3 || hm.cols != 3)
    return TranslationResult::failure(TranslationFailure::DegenerateHomography,
                                      "no homography from the correspondences", d);
  cv::Matx33d h(hm);
  d.inliers = mask.empty() ? static_cast<int>(src.size()) : cv::countNonZero(mask);
  if (d.inliers < 4)
    return TranslationResult::failure(TranslationFailure::TooFewCorrespondences,
                                      "fewer than 4 RANSAC inliers", d);

  const ResampledContour rs = resampleByArcLength(cr, std::max(64, mp.samples));
  const ResampledContour ts = resampleByArcLength(ct, std::max(64, mp.samples));
  h = refineHomography(h, rs.points, ts.points, params_.refine_iterations);
  // Validity of H over the whole reference contour.
  if (crossesHorizon(h, cr))
    return TranslationResult::failure(TranslationFailure::DegenerateHomography,
                                      "the homography maps the reference contour across the horizon line", d);
  d.has_homography = true;
  d.homography = h;
  std::vector<cv::Point2d> mapped;
  for (const auto& p : rs.points) mapped.push_back(applyHomography(h, p));
  const double am = signedAreaScreen(mapped), at = signedAreaScreen(ct);
  if (am * at <= 0)
    return TranslationResult::failure(TranslationFailure::DegenerateHomography,
                                      "the homography mirrors the contour", d);
  d.fit_error_px = medianDistance(mapped, ts.points);
  const double limit = params_.max_fit_error_rel * std::sqrt(std::abs(at));
  if (params_.max_fit_error_rel > 0 && d.fit_error_px > limit) {
    std::ostringstream s;
    s << "the homography fits the target contour poorly: median distance " << d.fit_error_px << " px > "
      << limit << " px";
    return TranslationResult::failure(TranslationFailure::DegenerateHomography, s.str(), d);
  }

  TranslationResult r;
  r.diagnostics = d;
  std::string msg;
  if (!snapToContour(tgt, applyHomography(h, g.p1_px), applyHomography(h, g.p2_px), r.grasp, msg))
    return TranslationResult::failure(TranslationFailure::GraspLineMissesContour, msg, d);
  r.ok = true;
  std::ostringstream s;
  s << "homography from " << src.size() << " correspondences (" << d.inliers << " inliers), fit "
    << d.fit_error_px << " px";
  r.message = s.str();
  return r;
}

}  // namespace gw
