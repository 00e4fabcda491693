// Initialisation step of the automatic B-spline setup (thesis 4.4.2).
#include <algorithm>
#include <cmath>

#include "bspline/bspline_fit.hpp"
#include "common/cyclic_index.hpp"
#include "grasp/curvature.hpp"

namespace gw {

const char* name(CharacteristicType t) {
  switch (t) {
    case CharacteristicType::Convexity:
      return "convexity";
    case CharacteristicType::Concavity:
      return "concavity";
    case CharacteristicType::Inflexion:
      return "inflexion";
    case CharacteristicType::Added:
      return "added";
  }
  return "?";
}

namespace {

/// kappa_i = sign_i (180 - KCos_i), smoothed over +-w points.
std::vector<double> signedCurvature(const std::vector<cv::Point2d>& c, int k) {
  const int n = static_cast<int>(c.size());
  const auto kcos = curvatureFunction(c, k, CurvatureFunction::KCosine);
  const auto sign = turnSigns(c, k);
  std::vector<double> raw(c.size()), out(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) raw[i] = sign[i] * (180.0 - kcos[i]);
  const int w = std::max(1, k / 2);
  for (int i = 0; i < n; ++i) {
    double s = 0;
    for (int d = -w; d <= w; ++d) s += raw[static_cast<std::size_t>(wrapIndex(i + d, n))];
    out[static_cast<std::size_t>(i)] = s / (2 * w + 1);
  }
  return out;
}

bool isExtremum(const std::vector<double>& v, int i, int w, double sgn) {
  const int n = static_cast<int>(v.size());
  const double x = sgn * v[static_cast<std::size_t>(i)];
  for (int d = -w; d <= w; ++d) {
    if (d == 0) continue;
    const double y = sgn * v[static_cast<std::size_t>(wrapIndex(i + d, n))];
    if (y > x || (y == x && d < 0)) return false;  // plateaus: first point wins
  }
  return true;
}

void addInflexions(const std::vector<double>& kappa, std::vector<CharacteristicPoint>& ext) {
  const int n = static_cast<int>(kappa.size());
  std::vector<CharacteristicPoint> out;
  for (std::size_t e = 0; e < ext.size(); ++e) {
    out.push_back(ext[e]);
    const CharacteristicPoint& a = ext[e];
    const CharacteristicPoint& b = ext[(e + 1) % ext.size()];
    if (ext.size() < 2 || a.type == b.type) continue;
    int span = b.index - a.index;
    if (span <= 0) span += n;
    int best = a.index;
    for (int d = 1; d < span; ++d) {
      const int i = wrapIndex(a.index + d, n);
      if (std::abs(kappa[static_cast<std::size_t>(i)]) < std::abs(kappa[static_cast<std::size_t>(best)]))
        best = i;
    }
    out.push_back({best, CharacteristicType::Inflexion, true});
  }
  ext = std::move(out);
}

void applySelectionRules(std::vector<CharacteristicPoint>& pts) {
  const std::size_t m = pts.size();
  for (std::size_t i = 0; i < m; ++i) {
    if (pts[i].type != CharacteristicType::Concavity) continue;
    const bool prev_concave = pts[(i + m - 1) % m].type == CharacteristicType::Concavity;
    const bool next_concave = pts[(i + 1) % m].type == CharacteristicType::Concavity;
    pts[i].selected = m > 1 && (prev_concave || next_concave);  // a single concavity is skipped
  }
}

void fillLongArcs(int n, std::vector<CharacteristicPoint>& pts) {
  for (;;) {
    std::vector<int> sites;
    for (const auto& p : pts)
      if (p.selected) sites.push_back(p.index);
    std::sort(sites.begin(), sites.end());
    if (sites.empty()) {
      pts.push_back({0, CharacteristicType::Added, true});
      continue;
    }
    int gap = 0, from = 0;
    for (std::size_t s = 0; s < sites.size(); ++s) {
      int g = (s + 1 < sites.size() ? sites[s + 1] : sites[0] + n) - sites[s];
      if (g > gap) gap = g, from = sites[s];
    }
    if (sites.size() >= 4 && gap <= n / 4) return;
    pts.push_back({wrapIndex(from + gap / 2, n), CharacteristicType::Added, true});
    std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
  }
}

}  // namespace

std::vector<CharacteristicPoint> characteristicPoints(const std::vector<cv::Point2d>& c,
                                                      const BSplineFitParams& p, int* k_used) {
  const int n = static_cast<int>(c.size());
  const int k = std::clamp(static_cast<int>(std::lround(p.k_fraction * n)), std::max(1, p.k_min),
                           std::max(1, (n - 1) / 2));
  if (k_used) *k_used = k;
  const auto kappa = signedCurvature(c, k);
  const int w = std::max(1, k / 2);
  std::vector<CharacteristicPoint> pts;
  for (int i = 0; i < n; ++i) {
    const double v = kappa[static_cast<std::size_t>(i)];
    if (v > p.flat_threshold_deg && isExtremum(kappa, i, w, +1))
      pts.push_back({i, CharacteristicType::Convexity, true});
    else if (v < -p.flat_threshold_deg && isExtremum(kappa, i, w, -1))
      pts.push_back({i, CharacteristicType::Concavity, true});
  }
  addInflexions(kappa, pts);
  applySelectionRules(pts);
  fillLongArcs(n, pts);
  return pts;
}

cv::Point2d contourTangent(const std::vector<cv::Point2d>& c, int i, int h) {
  const int n = static_cast<int>(c.size());
  return c[static_cast<std::size_t>(wrapIndex(i + h, n))] - c[static_cast<std::size_t>(wrapIndex(i - h, n))];
}

QuadraticBSpline initialSpline(const std::vector<cv::Point2d>& c, const std::vector<CharacteristicPoint>& pts,
                               int k) {
  const int n = static_cast<int>(c.size());
  const int h = std::max(1, k / 2);
  std::vector<int> sites;
  for (const auto& p : pts)
    if (p.selected) sites.push_back(p.index);
  std::sort(sites.begin(), sites.end());
  sites.erase(std::unique(sites.begin(), sites.end()), sites.end());
  QuadraticBSpline s;
  for (std::size_t j = 0; j < sites.size(); ++j) {
    const int a = sites[j], b = sites[(j + 1) % sites.size()];
    const cv::Point2d pa = c[static_cast<std::size_t>(a)], pb = c[static_cast<std::size_t>(b)];
    const cv::Point2d ta = contourTangent(c, a, h), tb = contourTangent(c, b, h);
    cv::Point2d q;
    double la = 0, lb = 0;
    int arc = b - a;
    if (arc <= 0) arc += n;
    const double chord = cv::norm(pb - pa);
    if (!intersectLines(pa, ta, pb, tb, q, &la, &lb) || la < 0 || lb > 0 || cv::norm(q - pa) > 2 * chord + 1)
      q = c[static_cast<std::size_t>(wrapIndex(a + arc / 2, n))];
    s.control.push_back(q);
  }
  return s;
}

}  // namespace gw
