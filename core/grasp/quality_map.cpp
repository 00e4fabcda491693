#include "grasp/quality_map.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <stdexcept>

#include "common/cyclic_index.hpp"

namespace gw {
namespace {

/// CPU time of the calling thread, ms (a loaded machine does not inflate it).
double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

/// Length (px) of the flat run (alpha >= alpha_deg, consecutive, wrapping) holding each
/// point; 0 for the other points.
std::vector<double> flatRunLengths(const std::vector<double>& curv, double alpha_deg, double spacing_px) {
  const std::size_t n = curv.size();
  std::vector<double> len(n, 0.0);
  std::size_t start = n;  // a non-flat point: runs are walked from just after it
  for (std::size_t i = 0; i < n && start == n; ++i)
    if (curv[i] < alpha_deg) start = i;
  if (start == n) return std::vector<double>(n, static_cast<double>(n) * spacing_px);  // all flat
  for (std::size_t s = 1; s <= n;) {
    std::size_t e = s;
    while (e < n + 1 && curv[(start + e) % n] >= alpha_deg) ++e;
    for (std::size_t k = s; k < e; ++k) len[(start + k) % n] = static_cast<double>(e - s) * spacing_px;
    s = e + 1;
  }
  return len;
}

}  // namespace

PairEvaluator::PairEvaluator(const ObjectDescription& obj, const GraspParams& params)
    : obj_(&obj), prm_(params), frame_(qualityFrame(obj)), measures_(obj.contours.size()) {
  for (std::size_t c = 0; c < obj.contours.size(); ++c) {
    const Contour& ct = obj.contours[c];
    if ((c > 0 && !prm_.use_holes) || ct.points.size() < kMinSearchContourPoints) continue;
    const double spacing = std::max(1e-9, meanPointSpacing(ct.points));
    const int k = kFromFingerWidth(prm_.finger_width_px, spacing, ct.points.size());
    contourGeometry(ct.points, k, prm_.curvature_function, &measures_[c].curvature_deg, &measures_[c].normals,
                    nullptr);
    measures_[c].fit_px = flatRunFits(measures_[c].curvature_deg, prm_.alpha_deg, spacing);
    std::vector<double> region_curv = measures_[c].curvature_deg;  // as the search: the image
    if (ct.on_image_border.size() == region_curv.size())           // frame cuts a run
      for (std::size_t i = 0; i < region_curv.size(); ++i)
        if (ct.on_image_border[i]) region_curv[i] = -1;
    measures_[c].run_px = flatRunLengths(region_curv, prm_.alpha_deg, spacing);
  }
}

bool PairEvaluator::contourUsed(int contour) const {
  return contour >= 0 && static_cast<std::size_t>(contour) < measures_.size() &&
         !measures_[static_cast<std::size_t>(contour)].curvature_deg.empty();
}

bool PairEvaluator::admissible(LocationCoord l) const {
  if (!contourUsed(l.contour)) return false;
  const Contour& ct = obj_->contours[static_cast<std::size_t>(l.contour)];
  if (l.point < 0 || static_cast<std::size_t>(l.point) >= ct.points.size()) return false;
  const auto i = static_cast<std::size_t>(l.point);
  const ContourMeasures& m = measures_[static_cast<std::size_t>(l.contour)];
  if (m.curvature_deg[i] >= prm_.alpha_deg && m.run_px[i] < prm_.min_region_length_px) return false;
  return ct.on_image_border.size() != ct.points.size() || !ct.on_image_border[i];
}

GraspEvaluation PairEvaluator::evaluate(LocationCoord p1, LocationCoord p2) const {
  auto get = [&](LocationCoord l, double& alpha, cv::Point2d& n, double& fit) {
    if (!contourUsed(l.contour)) throw std::out_of_range("contour not used by the grasp search");
    const ContourMeasures& m = measures_[static_cast<std::size_t>(l.contour)];
    if (l.point < 0 || static_cast<std::size_t>(l.point) >= m.curvature_deg.size())
      throw std::out_of_range("grasp point index out of range");
    alpha = m.curvature_deg[static_cast<std::size_t>(l.point)];
    n = m.normals[static_cast<std::size_t>(l.point)];
    fit = m.fit_px[static_cast<std::size_t>(l.point)];
  };
  double a1 = 180, a2 = 180, f1 = 0, f2 = 0;
  cv::Point2d n1, n2;
  get(p1, a1, n1, f1);
  get(p2, a2, n2, f2);
  return evaluateMeasures(obj_->point(p1), obj_->point(p2), n1, n2, a1, a2, obj_->moments, prm_, &frame_, f1,
                          f2);
}

const char* name(PairLabel l) {
  switch (l) {
    case PairLabel::Stable:
      return "stable";
    case PairLabel::SamePoint:
      return "same_point";
    default:
      return name(static_cast<Criterion>(static_cast<int>(l) - 1));
  }
}

PairLabel labelOf(const GraspEvaluation& e) {
  for (const CriterionCheck& c : e.checks)
    if (c.failed) return static_cast<PairLabel>(static_cast<int>(c.criterion) + 1);
  return PairLabel::Stable;
}

PairOptimum exhaustiveOptimum(const PairEvaluator& ev, long long* pairs_evaluated) {
  std::vector<LocationCoord> pts;
  const ObjectDescription& obj = ev.object();
  for (std::size_t c = 0; c < obj.contours.size(); ++c)
    for (std::size_t i = 0; i < obj.contours[c].points.size(); ++i) {
      const LocationCoord l{static_cast<int>(c), static_cast<int>(i)};
      if (ev.admissible(l)) pts.push_back(l);
    }
  PairOptimum best;
  long long count = 0;
  for (std::size_t a = 0; a < pts.size(); ++a)
    for (std::size_t b = a + 1; b < pts.size(); ++b) {
      GraspEvaluation e = ev.evaluate(pts[a], pts[b]);
      ++count;
      if (!e.stable() || (best.found && e.quality >= best.eval.quality)) continue;
      best.found = true;
      best.p1 = pts[a];
      best.p2 = pts[b];
      best.eval = std::move(e);
    }
  if (pairs_evaluated) *pairs_evaluated = count;
  return best;
}

int QualityMap::sampleIndex(LocationCoord l) const {
  for (const QualityMapBlock& b : blocks) {
    if (b.contour != l.contour) continue;
    const int s =
        std::clamp(static_cast<int>(std::lround(static_cast<double>(l.point) / step)), 0, b.samples - 1);
    return b.first_sample + s;
  }
  return -1;
}

double QualityMap::qualityRatio() const {
  const Grasp* g = search.selectedGrasp();
  if (!g || !optimum.found) return std::numeric_limits<double>::quiet_NaN();
  return optimum.eval.quality > 0 ? g->eval.quality / optimum.eval.quality : 1.0;
}

bool QualityMap::searchFindsOptimum() const {
  const Grasp* g = search.selectedGrasp();
  if (!g || !optimum.found) return false;
  return std::abs(g->eval.quality - optimum.eval.quality) <=
         1e-12 * std::max(1.0, std::abs(optimum.eval.quality));
}

namespace {

/// Blocks, samples and cells of the map.
void fillMap(const PairEvaluator& ev, int max_samples, QualityMap& map) {
  const ObjectDescription& obj = ev.object();
  long long total = 0;
  for (std::size_t c = 0; c < obj.contours.size(); ++c)
    if (ev.contourUsed(static_cast<int>(c))) total += static_cast<long long>(obj.contours[c].points.size());
  map.step = std::max<int>(1, static_cast<int>((total + max_samples - 1) / std::max(1, max_samples)));
  for (std::size_t c = 0; c < obj.contours.size(); ++c) {
    if (!ev.contourUsed(static_cast<int>(c))) continue;
    QualityMapBlock b;
    b.contour = static_cast<int>(c);
    b.first_sample = static_cast<int>(map.samples.size());
    for (std::size_t i = 0; i < obj.contours[c].points.size(); i += static_cast<std::size_t>(map.step))
      map.samples.push_back({b.contour, static_cast<int>(i)});
    b.samples = static_cast<int>(map.samples.size()) - b.first_sample;
    map.blocks.push_back(b);
  }
  const int n = static_cast<int>(map.samples.size());
  map.quality.create(n, n);
  map.label.create(n, n);
  for (int r = 0; r < n; ++r) {
    map.quality(r, r) = std::numeric_limits<float>::quiet_NaN();
    map.label(r, r) = static_cast<std::uint8_t>(PairLabel::SamePoint);
    for (int c = r + 1; c < n; ++c) {
      const GraspEvaluation e =
          ev.evaluate(map.samples[static_cast<std::size_t>(r)], map.samples[static_cast<std::size_t>(c)]);
      map.quality(r, c) = map.quality(c, r) = static_cast<float>(e.quality);
      map.label(r, c) = map.label(c, r) = static_cast<std::uint8_t>(labelOf(e));
    }
  }
}

}  // namespace

QualityMap computeQualityMap(const ObjectDescription& obj, const GraspParams& params,
                             const QualityMapOptions& options) {
  QualityMap map;
  if (obj.empty()) return map;
  const PairEvaluator ev(obj, params);
  fillMap(ev, options.max_samples, map);
  for (std::size_t c = 0; c < obj.contours.size(); ++c)
    for (std::size_t i = 0; i < obj.contours[c].points.size(); ++i)
      map.admissible_points += ev.admissible({static_cast<int>(c), static_cast<int>(i)});
  if (options.exhaustive) {
    const double t0 = threadCpuMs();
    map.optimum = exhaustiveOptimum(ev, &map.pairs_evaluated);
    map.exhaustive_ms = threadCpuMs() - t0;
  }
  if (options.with_search) {
    std::vector<double> times;
    const GraspSearch search(params);
    for (int i = 0; i < std::max(1, options.search_repeats); ++i) {
      const double t0 = threadCpuMs();
      map.search = search.search(obj);
      times.push_back(threadCpuMs() - t0);
    }
    std::nth_element(times.begin(), times.begin() + static_cast<long>(times.size() / 2), times.end());
    map.search_ms = times[times.size() / 2];
  }
  return map;
}

namespace {

/// Index of the region of `res` holding contour point l, -1 if none.
int regionOf(const GraspSearchResult& res, const ObjectDescription& obj, LocationCoord l) {
  for (std::size_t r = 0; r < res.regions.size(); ++r) {
    const GraspRegion& g = res.regions[r];
    if (g.contour != l.contour) continue;
    const int n = static_cast<int>(obj.contours[static_cast<std::size_t>(g.contour)].points.size());
    if (wrapIndex(l.point - g.first, n) < g.count) return static_cast<int>(r);
  }
  return -1;
}

bool samePair(int a, int b, int x, int y) { return (a == x && b == y) || (a == y && b == x); }

}  // namespace

SearchMissDiagnosis diagnoseSearchMiss(const QualityMap& map, const ObjectDescription& obj) {
  SearchMissDiagnosis d;
  if (!map.optimum.found || map.searchFindsOptimum()) return d;
  const GraspSearchResult& res = map.search;
  d.region1 = regionOf(res, obj, map.optimum.p1);
  d.region2 = regionOf(res, obj, map.optimum.p2);
  if (d.region1 < 0 || d.region2 < 0) {
    d.cause = SearchMiss::PointOutsideRegions;
    return d;
  }
  const auto p = std::find_if(res.pairs.begin(), res.pairs.end(), [&](const CompatiblePair& x) {
    return samePair(x.region1, x.region2, d.region1, d.region2);
  });
  if (p == res.pairs.end()) {
    d.cause = SearchMiss::PairNotCompatible;
    return d;
  }
  if (p->type != map.optimum.eval.type) {
    d.cause = SearchMiss::PairTypeDiffers;
    return d;
  }
  d.cause = SearchMiss::RefinementMissed;
  const auto g = std::find_if(res.grasps.begin(), res.grasps.end(), [&](const Grasp& x) {
    return samePair(x.region1, x.region2, d.region1, d.region2);
  });
  if (g != res.grasps.end()) {
    d.refined_quality = g->eval.quality;
    d.refinement = g->refinement.reason();
  }
  return d;
}

}  // namespace gw
