#include "grasp/grasp_quality.hpp"

#include <algorithm>
#include <cmath>

#include "common/cyclic_index.hpp"
#include "common/error.hpp"

namespace gw {

QualityWeights presetWeights(QualityPreset p, const QualityWeights& custom) {
  switch (p) {
    case QualityPreset::Default:  // no opening term: it favours the shortest grasp (tips)
      return QualityWeights{1, 1, 1, 0, 1, 1, 1, 1, 1};
    case QualityPreset::Thesis:
      return QualityWeights{1, 1, 1, 0.25, 0, 0, 0, 0, 0};
    case QualityPreset::Custom:
      return custom;
  }
  return custom;
}

QualityFrame qualityFrame(const ObjectDescription& obj) {
  QualityFrame f;
  const ShapeMoments& m = obj.moments;
  f.centroid_px = m.centroid_px;
  f.inv_sqrt_area = m.area_px2 > 0 ? 1.0 / std::sqrt(m.area_px2) : 1.0;
  f.gyration_radius_px = m.area_px2 > 0 ? std::max(1e-9, std::sqrt((m.mu20 + m.mu02) / m.area_px2)) : 1.0;
  f.major_axis = {std::cos(m.theta_min_rad), std::sin(m.theta_min_rad)};
  f.contours = &obj.contours;
  if (obj.empty()) return f;
  double lo = 1e300, hi = -1e300;
  for (const cv::Point2d& p : obj.external().points) {
    const double s = (p - f.centroid_px).dot(f.major_axis);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  if (hi > lo) f.major_lo_px = lo, f.major_hi_px = hi;
  return f;
}

void gripperTerms(cv::Point2d p1, cv::Point2d p2, double fit1_px, double fit2_px, const QualityFrame& f,
                  double finger_width_px, double clearance_px, double max_opening_px, QualityTerms& t) {
  const cv::Point2d mid = (p1 + p2) * 0.5, arm = mid - f.centroid_px;
  t.torque = std::sqrt(arm.dot(arm)) / f.gyration_radius_px;
  const double fw = std::max(1e-9, finger_width_px);
  t.jaw = 0.5 * (std::max(0.0, 1.0 - fit1_px / fw) + std::max(0.0, 1.0 - fit2_px / fw));
  const cv::Point2d d = p2 - p1;
  const double usable = std::min(max_opening_px, f.major_hi_px - f.major_lo_px);
  t.range = (std::sqrt(d.dot(d)) + 2.0 * clearance_px) / std::max(1e-9, usable);
  const double s = arm.dot(f.major_axis), half = 0.5 * (f.major_hi_px - f.major_lo_px);
  t.ends = std::clamp(1.0 - std::min(s - f.major_lo_px, f.major_hi_px - s) / std::max(1e-9, half), 0.0, 1.0);
}

namespace {

/// Even-odd inside test of q against every contour (holes included).
bool insideObject(cv::Point2d q, const std::vector<Contour>& contours) {
  bool in = false;
  for (const Contour& c : contours) {
    const std::size_t n = c.points.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const cv::Point2d &a = c.points[i], &b = c.points[j];
      if ((a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
    }
  }
  return in;
}

}  // namespace

double gapFraction(cv::Point2d p1, cv::Point2d p2, const std::vector<Contour>& contours, bool squeezing) {
  const cv::Point2d d = p2 - p1;
  const double len2 = d.dot(d);
  if (!(len2 > 0)) return 0.0;
  // Parameters t in (0, 1) where the segment crosses a contour edge; the contacts' own
  // edges (within half a pixel of either end) are not crossings.
  const double eps = 0.5 / std::sqrt(len2);
  std::vector<double> ts{0.0, 1.0};
  for (const Contour& c : contours) {
    const std::size_t n = c.points.size();
    for (std::size_t i = 0, j = n - 1; i < n && n > 1; j = i++) {
      const cv::Point2d a = c.points[j], e = c.points[i] - a, w = a - p1;
      const double den = d.x * e.y - d.y * e.x;
      if (den == 0) continue;
      const double t = (w.x * e.y - w.y * e.x) / den, s = (w.x * d.y - w.y * d.x) / den;
      if (t > eps && t < 1 - eps && s >= 0 && s < 1) ts.push_back(t);
    }
  }
  std::sort(ts.begin(), ts.end());
  double wrong = 0;
  for (std::size_t k = 1; k < ts.size(); ++k) {
    const double a = ts[k - 1], b = ts[k];
    if (b - a <= 0) continue;
    const bool in = insideObject(p1 + d * (0.5 * (a + b)), contours);
    if (in != squeezing) wrong += b - a;
  }
  return std::clamp(wrong, 0.0, 1.0);
}

std::vector<double> flatRunFits(const std::vector<double>& curv, double alpha_deg, double spacing) {
  const int n = static_cast<int>(curv.size());
  std::vector<int> left(curv.size(), 0), right(curv.size(), 0);
  auto flat = [&](int i) { return curv[static_cast<std::size_t>(wrapIndex(i, n))] >= alpha_deg; };
  for (int pass = 0; pass < 2; ++pass)  // twice around so that runs crossing index 0 are counted
    for (int i = 0; i < n; ++i) {
      left[static_cast<std::size_t>(i)] =
          flat(i - 1) ? std::min(n, left[static_cast<std::size_t>(wrapIndex(i - 1, n))] + 1) : 0;
      const int j = n - 1 - i;
      right[static_cast<std::size_t>(j)] =
          flat(j + 1) ? std::min(n, right[static_cast<std::size_t>(wrapIndex(j + 1, n))] + 1) : 0;
    }
  std::vector<double> fit(curv.size());
  for (std::size_t i = 0; i < curv.size(); ++i) fit[i] = (2.0 * std::min(left[i], right[i]) + 1.0) * spacing;
  return fit;
}

}  // namespace gw
