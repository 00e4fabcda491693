#include "grasp/grasp_quality.hpp"

#include <algorithm>
#include <cmath>

#include "common/cyclic_index.hpp"
#include "common/error.hpp"
#include "common/geometry.hpp"

namespace gw {

QualityWeights presetWeights(QualityPreset p, const QualityWeights& custom) {
  switch (p) {
    case QualityPreset::Default:    // no opening term: it favours the shortest grasp (tips)
    case QualityPreset::Mechanics:  // the same cheap quality; robust_ranking.hpp reorders its best K
      return QualityWeights{1, 1, 1, 0, 1, 1, 1, 1, 1};
    case QualityPreset::Thesis:  // 5.2.7 step 4: alpha, beta, gamma, equal weights
      return QualityWeights{1, 1, 1, 0, 0, 0, 0, 0, 0};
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
  f.gap_index = std::make_shared<const GapIndex>(gapIndex(obj.contours));
  if (obj.empty()) return f;
  double lo = 1e300, hi = -1e300;
  for (const cv::Point2d& p : obj.external().points) {
    const double s = (p - f.centroid_px).dot(f.major_axis);
    lo = minOf(lo, s);
    hi = maxOf(hi, s);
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

/// Parameter t of the segment p1 + t d where it crosses edge (a, a + e), or -1.
inline double crossingT(cv::Point2d p1, cv::Point2d d, cv::Point2d a, cv::Point2d b) {
  const cv::Point2d e = b - a, w = a - p1;
  const double den = d.x * e.y - d.y * e.x;
  if (den == 0) return -1;
  const double t = (w.x * e.y - w.y * e.x) / den, s = (w.x * d.y - w.y * d.x) / den;
  return s >= 0 && s < 1 ? t : -1;
}

/// Whether the ray from q towards +u crosses edge (a, b) (even-odd rule).
inline bool rayCrosses(cv::Point2d q, cv::Point2d a, cv::Point2d b) {
  return (a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y);
}

/// Sums the lengths (in t) of the intervals between consecutive crossings `ts` (which
/// hold 0 and 1) whose midpoint's side (inside(q)) is not what the jaws close over.
template <class Inside>
double wrongShare(cv::Point2d p1, cv::Point2d d, std::vector<double>& ts, bool squeezing,
                  const Inside& inside) {
  std::sort(ts.begin(), ts.end());
  double wrong = 0;
  for (std::size_t k = 1; k < ts.size(); ++k) {
    const double a = ts[k - 1], b = ts[k];
    if (b - a <= 0) continue;
    if (inside(p1 + d * (0.5 * (a + b))) != squeezing) wrong += b - a;
  }
  return std::clamp(wrong, 0.0, 1.0);
}

}  // namespace

double gapFraction(cv::Point2d p1, cv::Point2d p2, const std::vector<Contour>& contours, bool squeezing) {
  const cv::Point2d d = p2 - p1;
  const double len2 = d.dot(d);
  if (!(len2 > 0)) return 0.0;
  // Crossings at t in (0, 1); the contacts' own edges (within half a pixel of either end) are not.
  const double eps = 0.5 / std::sqrt(len2);
  std::vector<double> ts{0.0, 1.0};
  for (const Contour& c : contours)
    for (std::size_t i = 0, j = c.points.size() - 1; i < c.points.size() && c.points.size() > 1; j = i++)
      if (const double t = crossingT(p1, d, c.points[j], c.points[i]); t > eps && t < 1 - eps)
        ts.push_back(t);
  return wrongShare(p1, d, ts, squeezing, [&](cv::Point2d q) {
    bool in = false;
    for (const Contour& c : contours)
      for (std::size_t i = 0, j = c.points.size() - 1; i < c.points.size(); j = i++)
        in = in != rayCrosses(q, c.points[i], c.points[j]);
    return in;
  });
}

namespace {

/// The box of point `before` and points [first, last) (a chunk's edge ends), the running
/// extremes in registers (not inlined: in the caller, live across its calls, they spill).
[[gnu::noinline]] GapIndex::Chunk chunkBox(const cv::Point2d* pts, int before, int first, int last) {
  const cv::Point2d p0 = pts[before];
  double u_lo = p0.x, u_hi = p0.x, v_lo = p0.y, v_hi = p0.y;
  for (int i = first; i < last; ++i) {
    const double x = pts[i].x, y = pts[i].y;
    u_lo = minOf(u_lo, x), u_hi = maxOf(u_hi, x);
    v_lo = minOf(v_lo, y), v_hi = maxOf(v_hi, y);
  }
  GapIndex::Chunk k;
  k.u_lo = u_lo, k.u_hi = u_hi, k.v_lo = v_lo, k.v_hi = v_hi;
  return k;
}

}  // namespace

GapIndex gapIndex(const std::vector<Contour>& contours) {
  GapIndex g;
  g.contours = &contours;
  std::size_t chunks = 0;
  for (const Contour& c : contours)
    chunks += (c.points.size() + GapIndex::kGapChunk - 1) / GapIndex::kGapChunk;
  g.chunks.reserve(chunks);
  for (std::size_t c = 0; c < contours.size(); ++c) {
    const auto& pts = contours[c].points;
    const int n = static_cast<int>(pts.size());
    if (n < 2) continue;
    for (int first = 0; first < n; first += GapIndex::kGapChunk) {
      const int last = std::min(n, first + GapIndex::kGapChunk);
      // The chunk's edges (p_{i-1}, p_i), i in [first, last): points first - 1 (wrapped) to
      // last - 1. The box in locals (registers), stored once.
      GapIndex::Chunk k = chunkBox(pts.data(), first > 0 ? first - 1 : n - 1, first, last);
      k.contour = static_cast<int>(c), k.first = first, k.last = last;
      g.chunks.push_back(k);
    }
  }
  return g;
}

namespace {

/// Whether the chunk's box lies wholly on one side of the line through p1 with direction d.
inline bool boxOffLine(const GapIndex::Chunk& k, cv::Point2d p1, cv::Point2d d) {
  const double c[4] = {cross(d, cv::Point2d(k.u_lo, k.v_lo) - p1), cross(d, cv::Point2d(k.u_hi, k.v_lo) - p1),
                       cross(d, cv::Point2d(k.u_lo, k.v_hi) - p1),
                       cross(d, cv::Point2d(k.u_hi, k.v_hi) - p1)};
  return (c[0] > 0 && c[1] > 0 && c[2] > 0 && c[3] > 0) || (c[0] < 0 && c[1] < 0 && c[2] < 0 && c[3] < 0);
}

}  // namespace

double gapFraction(cv::Point2d p1, cv::Point2d p2, const GapIndex& index, bool squeezing) {
  const cv::Point2d d = p2 - p1;
  const double len2 = d.dot(d);
  if (!(len2 > 0) || !index.contours) return 0.0;
  const double eps = 0.5 / std::sqrt(len2);
  const double u_lo = std::min(p1.x, p2.x), u_hi = std::max(p1.x, p2.x), v_lo = std::min(p1.y, p2.y),
               v_hi = std::max(p1.y, p2.y);
  const auto& cs = *index.contours;
  auto edge = [&](const GapIndex::Chunk& k, int i) {  // (p_{i-1}, p_i)
    const auto& pts = cs[static_cast<std::size_t>(k.contour)].points;
    const int n = static_cast<int>(pts.size());
    return std::pair<const cv::Point2d&, const cv::Point2d&>(
        pts[static_cast<std::size_t>(i > 0 ? i - 1 : n - 1)], pts[static_cast<std::size_t>(i)]);
  };
  thread_local std::vector<double> ts;  // reused: no allocation per call
  ts.assign({0.0, 1.0});
  for (const GapIndex::Chunk& k : index.chunks) {
    if (k.u_hi < u_lo || k.u_lo > u_hi || k.v_hi < v_lo || k.v_lo > v_hi || boxOffLine(k, p1, d)) continue;
    for (int i = k.first; i < k.last; ++i) {
      const auto [a, b] = edge(k, i);
      if (const double t = crossingT(p1, d, a, b); t > eps && t < 1 - eps) ts.push_back(t);
    }
  }
  auto inside = [&](cv::Point2d q) {
    bool in = false;
    for (const GapIndex::Chunk& k : index.chunks) {
      if (q.y < k.v_lo || q.y >= k.v_hi || q.x >= k.u_hi) continue;  // no edge can cross the ray
      for (int i = k.first; i < k.last; ++i) {
        const auto [a, b] = edge(k, i);
        in = in != rayCrosses(q, b, a);
      }
    }
    return in;
  };
  std::sort(ts.begin(), ts.end());
  // Even-odd: the side flips at each crossing. Two ray tests (first and last interval) check
  // it; a segment that touches a vertex or runs along an edge breaks it: every interval is
  // then tested on its own, as the reference does.
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());  // no empty intervals
  const std::size_t m = ts.size() - 1;                    // intervals
  if (m == 0) return 0.0;
  const bool first_in = inside(p1 + d * (0.5 * (ts[0] + ts[1])));
  const bool last_in = inside(p1 + d * (0.5 * (ts[m - 1] + ts[m])));
  if (first_in != (last_in != ((m - 1) % 2 == 1))) return wrongShare(p1, d, ts, squeezing, inside);
  double wrong = 0;
  bool in = first_in;
  for (std::size_t k = 0; k < m; ++k, in = !in)
    if (in != squeezing) wrong += ts[k + 1] - ts[k];
  return std::clamp(wrong, 0.0, 1.0);
}

std::vector<double> flatRunFits(const std::vector<double>& curv, double alpha_deg, double spacing) {
  const int n = static_cast<int>(curv.size());
  std::vector<double> fit(curv.size());
  // left[i] / right[i]: flat points just before / after i (n when every point is flat),
  // walked once around from a point that is not flat, so no run is cut by index 0.
  int z = -1;
  for (int i = 0; i < n && z < 0; ++i)
    if (!(curv[static_cast<std::size_t>(i)] >= alpha_deg)) z = i;
  if (z < 0) {
    for (double& f : fit) f = (2.0 * n + 1.0) * spacing;
    return fit;
  }
  std::vector<int> left(curv.size(), 0), right(curv.size(), 0);
  for (int s = 1, prev = z, i = z + 1 == n ? 0 : z + 1; s <= n; ++s, prev = i, i = i + 1 == n ? 0 : i + 1) {
    const auto up = static_cast<std::size_t>(prev);
    left[static_cast<std::size_t>(i)] = curv[up] >= alpha_deg ? left[up] + 1 : 0;
  }
  for (int s = 1, next = z, j = z == 0 ? n - 1 : z - 1; s <= n; ++s, next = j, j = j == 0 ? n - 1 : j - 1) {
    const auto un = static_cast<std::size_t>(next);
    right[static_cast<std::size_t>(j)] = curv[un] >= alpha_deg ? right[un] + 1 : 0;
  }
  for (std::size_t i = 0; i < curv.size(); ++i) fit[i] = (2.0 * std::min(left[i], right[i]) + 1.0) * spacing;
  return fit;
}

int flatPointsBeside(const std::vector<double>& curv, double alpha_deg, int i, int step) {
  const int n = static_cast<int>(curv.size());
  int count = 0;
  for (int j = wrapIndex(i + step, n); count < n && curv[static_cast<std::size_t>(j)] >= alpha_deg; ++count)
    j = step > 0 ? (j + 1 == n ? 0 : j + 1) : (j == 0 ? n - 1 : j - 1);
  return count;
}

void flatRunFitsFromCounts(int n, int before, int after, int count, double spacing, double* out) {
  if (before >= n) {  // every point flat: flatRunFits' value
    for (int o = 0; o < count; ++o) out[o] = (2.0 * n + 1.0) * spacing;
    return;
  }
  // min(before + o, after + count - 1 - o) is before + o up to o = (after + count - 1 - before) / 2:
  // two plain loops (they vectorize), the same values.
  const int d = after + count - 1 - before, split = d < 0 ? 0 : std::min(count, d / 2 + 1);
  for (int o = 0; o < split; ++o) out[o] = (2.0 * (before + o) + 1.0) * spacing;
  for (int o = split; o < count; ++o) out[o] = (2.0 * (after + count - 1 - o) + 1.0) * spacing;
}

void flatRunFitsOfRun(const std::vector<double>& curv, double alpha_deg, double spacing, int first, int count,
                      double* out) {
  const int n = static_cast<int>(curv.size());
  if (count <= 0 || n == 0) return;
  const int before = flatPointsBeside(curv, alpha_deg, first, -1);
  const int after = before >= n ? 0 : flatPointsBeside(curv, alpha_deg, first + count - 1, +1);
  flatRunFitsFromCounts(n, before, after, count, spacing, out);
}

}  // namespace gw
