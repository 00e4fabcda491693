#include "tracking/curvature_matching.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/cyclic_index.hpp"
#include "tracking/contour_geometry.hpp"

namespace gw {
namespace {

double wrapd(double s, double n) {
  double w = std::fmod(s, n);
  return w < 0 ? w + n : w;
}

/// Vertex of the parabola through (-1, a), (0, b), (1, c), clamped to [-0.5, 0.5].
double parabolaOffset(double a, double b, double c) {
  const double den = a - 2 * b + c;
  if (std::abs(den) < 1e-12) return 0.0;
  return std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
}

/// Fractional index into the original list for fractional sample s.
double sourceIndex(const ResampledContour& r, std::size_t m, double s) {
  const int n = static_cast<int>(r.points.size());
  s = wrapd(s, n);
  const int k0 = static_cast<int>(std::floor(s)) % n, k1 = (k0 + 1) % n;
  const double f = s - std::floor(s);
  double a = r.source_index[static_cast<std::size_t>(k0)], b = r.source_index[static_cast<std::size_t>(k1)];
  if (b < a) b += static_cast<double>(m);
  return wrapd(a + f * (b - a), static_cast<double>(m));
}

double atWrapped(const std::vector<double>& v, int i) {
  return v[static_cast<std::size_t>(wrapIndex(i, static_cast<int>(v.size())))];
}

/// Peaks of |kappa| on the reference (greedy non-maximum suppression), at most p.count, sorted
/// by index. Well separated: at least min_separation samples apart along the contour and no
/// three selected points (nearly) collinear, so that H is well conditioned.
std::vector<int> selectPeaks(const std::vector<double>& kr, const std::vector<cv::Point2d>& pts,
                             const CurvatureMatchParams& p) {
  const int n = static_cast<int>(kr.size());
  std::vector<int> cand;
  for (int k = 0; k < n; ++k) {
    const double a = std::abs(kr[static_cast<std::size_t>(k)]);
    if (a >= p.min_peak_rad && a >= std::abs(atWrapped(kr, k - 1)) && a > std::abs(atWrapped(kr, k + 1)))
      cand.push_back(k);
  }
  std::sort(cand.begin(), cand.end(), [&](int a, int b) {
    return std::abs(kr[static_cast<std::size_t>(a)]) > std::abs(kr[static_cast<std::size_t>(b)]);
  });
  double diam2 = 0;
  for (int i = 0; i < n; i += 4)
    for (int j = i + 4; j < n; j += 4) {
      const cv::Point2d e = pts[static_cast<std::size_t>(i)] - pts[static_cast<std::size_t>(j)];
      diam2 = std::max(diam2, e.dot(e));
    }
  auto pt = [&](int k) { return pts[static_cast<std::size_t>(k)]; };
  std::vector<int> peaks;
  for (int k : cand) {
    bool ok = true;
    for (int q : peaks) {
      const int dk = std::abs(k - q);
      if (std::min(dk, n - dk) < p.min_separation) ok = false;
    }
    for (std::size_t a = 0; ok && a < peaks.size(); ++a)
      for (std::size_t b = a + 1; ok && b < peaks.size(); ++b) {
        const cv::Point2d u = pt(peaks[a]) - pt(k), v = pt(peaks[b]) - pt(k);
        if (std::abs(u.x * v.y - u.y * v.x) < p.min_triangle_rel * diam2) ok = false;
      }
    if (ok) peaks.push_back(k);
    if (static_cast<int>(peaks.size()) >= p.count) break;
  }
  std::sort(peaks.begin(), peaks.end());
  return peaks;
}

/// Global cyclic alignment of the curvature functions: the shift d minimizing
/// sum_k (kr[k] - kt[k + d])^2.
int bestShift(const std::vector<double>& kr, const std::vector<double>& kt) {
  const int n = static_cast<int>(kr.size());
  double best = std::numeric_limits<double>::infinity();
  int shift = 0;
  for (int d = 0; d < n; ++d) {
    double c = 0;
    for (int k = 0; k < n && c < best; ++k) {
      const double e = kr[static_cast<std::size_t>(k)] - kt[static_cast<std::size_t>((k + d) % n)];
      c += e * e;
    }
    if (c < best) {
      best = c;
      shift = d;
    }
  }
  return shift;
}

/// The target sample matching reference peak k near k + shift (local curvature cost plus a
/// position penalty), refined to sub-sample positions, mapped back to the source contours.
PointCorrespondence matchPeak(int k, int shift, const ResampledContour& rr, const ResampledContour& rt,
                              const std::vector<cv::Point2d>& ref, const std::vector<cv::Point2d>& target,
                              const std::vector<double>& kr, const std::vector<double>& kt,
                              const CurvatureMatchParams& p) {
  const int h = std::max(1, p.neighbourhood);
  auto cost = [&](int k, int j) {
    double c = 0;
    for (int m = -h; m <= h; ++m) {
      const double e = atWrapped(kr, k + m) - atWrapped(kt, j + m);
      c += e * e;
    }
    return c;
  };
  const double kf = k + parabolaOffset(std::abs(atWrapped(kr, k - 1)), std::abs(atWrapped(kr, k)),
                                       std::abs(atWrapped(kr, k + 1)));
  int jbest = k + shift;
  double cbest = std::numeric_limits<double>::infinity();
  for (int j = k + shift - p.search; j <= k + shift + p.search; ++j) {
    const double dev = static_cast<double>(j - k - shift) / std::max(1, p.search);
    const double c = cost(k, j) + p.position_weight * dev * dev;
    if (c < cbest) {
      cbest = c;
      jbest = j;
    }
  }
  const double jf = jbest + parabolaOffset(cost(k, jbest - 1), cost(k, jbest), cost(k, jbest + 1)) + (kf - k);
  PointCorrespondence pc;
  pc.ref_index = sourceIndex(rr, ref.size(), kf);
  pc.target_index = sourceIndex(rt, target.size(), jf);
  pc.ref_px = pointAtFractionalIndex(ref, pc.ref_index);
  pc.target_px = pointAtFractionalIndex(target, pc.target_index);
  pc.cost = cbest;
  return pc;
}

/// Cyclic order: target positions, unrolled from the first, must increase.
bool keepsCyclicOrder(const std::vector<PointCorrespondence>& matches, std::size_t target_size) {
  const double m = static_cast<double>(target_size);
  double prev = 0;
  for (std::size_t i = 1; i < matches.size(); ++i) {
    const double rel = wrapd(matches[i].target_index - matches[0].target_index, m);
    if (rel <= prev) return false;
    prev = rel;
  }
  return true;
}

}  // namespace

CurvatureMatchResult matchCurvaturePeaks(const std::vector<cv::Point2d>& ref,
                                         const std::vector<cv::Point2d>& target,
                                         const CurvatureMatchParams& p) {
  CurvatureMatchResult res;
  const int n = std::max(16, p.samples);
  if (ref.size() < 8 || target.size() < 8) {
    res.reason = TranslationFailure::EmptyContour;
    res.message = "contours too short for curvature matching (< 8 points)";
    return res;
  }
  const ResampledContour rr = resampleByArcLength(ref, n), rt = resampleByArcLength(target, n);
  if (rr.points.size() != static_cast<std::size_t>(n) || rt.points.size() != static_cast<std::size_t>(n)) {
    res.reason = TranslationFailure::EmptyContour;
    res.message = "contour of zero length";
    return res;
  }
  const auto& kr = res.ref_curvature = turningAngles(rr.points, p.support);
  const auto& kt = res.target_curvature = turningAngles(rt.points, p.support);
  const std::vector<int> peaks = selectPeaks(kr, rr.points, p);
  if (peaks.size() < 4) {
    std::ostringstream s;
    s << "only " << peaks.size() << " curvature peaks with |kappa| >= " << p.min_peak_rad << " rad at least "
      << p.min_separation << " samples apart (4 needed)";
    res.reason = TranslationFailure::TooFewCorrespondences;
    res.message = s.str();
    return res;
  }
  res.shift = bestShift(kr, kt);
  for (int k : peaks) res.matches.push_back(matchPeak(k, res.shift, rr, rt, ref, target, kr, kt, p));
  if (!keepsCyclicOrder(res.matches, target.size())) {
    res.reason = TranslationFailure::InconsistentCorrespondences;
    res.message = "curvature matches break the cyclic order of the contour";
    return res;
  }
  res.ok = true;
  return res;
}

}  // namespace gw
