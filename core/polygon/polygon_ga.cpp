#include "polygon/polygon_ga.hpp"

#include <algorithm>
#include <random>
#include <stdexcept>

#include "common/error.hpp"

namespace gw {

const char* name(PolygonEvaluation e) { return enumName(e); }
PolygonEvaluation polygonEvaluationFromName(const std::string& s) { return kPolygonEvaluationTable.parse(s); }
const char* name(GaInitialPopulation i) { return enumName(i); }
GaInitialPopulation gaInitialPopulationFromName(const std::string& s) {
  return kGaInitialPopulationTable.parse(s);
}

std::vector<int> bitsToVertices(const BitString& bits) {
  std::vector<int> v;
  for (std::size_t i = 0; i < bits.size(); ++i)
    if (bits[i]) v.push_back(static_cast<int>(i));
  return v;
}

BitString nonZeroCurvatureIndividual(const std::vector<cv::Point2d>& points) {
  const std::size_t n = points.size();
  BitString b(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2d d1 = points[i] - points[(i + n - 1) % n], d2 = points[(i + 1) % n] - points[i];
    b[i] = std::abs(d1.x * d2.y - d1.y * d2.x) > 1e-9 ? 1 : 0;
  }
  return b;
}

namespace {

class Evaluator {
 public:
  Evaluator(const std::vector<cv::Point2d>& pts, const PolygonGaParams& p) : pts_(pts), cost_(pts), p_(p) {
    const int n = static_cast<int>(pts.size());
    const cv::Rect2d bb = boundingBox(pts);
    const double d2 = bb.width * bb.width + bb.height * bb.height + 1.0;
    bound_ = p.error == PolygonErrorFunction::E2     ? n * d2
             : p.error == PolygonErrorFunction::EInf ? std::sqrt(d2)
                                                     : d2;
    nd_max_ = p.nd_threshold > 0 ? p.nd_threshold
                                 : std::max(3, static_cast<int>(p.nd_threshold_fraction * n + 0.5));
  }
  int ndThreshold() const { return nd_max_; }

  PolygonErrors errors(const BitString& b) const {
    return polygonErrors(pts_, cost_, bitsToVertices(b), p_.error == PolygonErrorFunction::EInf);
  }

  double operator()(const BitString& b) const {
    const std::vector<int> v = bitsToVertices(b);
    const int n = static_cast<int>(pts_.size());
    if (v.size() < 3) return bound_ * (n + 1);
    const PolygonErrors e = polygonErrors(pts_, cost_, v, p_.error == PolygonErrorFunction::EInf);
    const double err = e.value(p_.error);
    switch (p_.evaluation) {
      case PolygonEvaluation::Error:
        return err;
      case PolygonEvaluation::ErrorNd:
        if (e.n_d <= nd_max_) return err + 1e-6 * bound_ * nd_max_ / e.n_d;
        return err + bound_ * (1 + e.n_d - nd_max_);
      case PolygonEvaluation::NdError: {
        const double r = err / std::max(p_.error_threshold, 1e-12);
        return err <= p_.error_threshold ? e.n_d + 1.0 / (1.0 + r) : e.n_d + n + 1 + r;
      }
    }
    return err;
  }

  /// The memetic step (polygon_improve.hpp): budget repair for error_nd(), vertex shift
  /// for error() and error_nd() on E2 or Eo; then the evaluation.
  double improve(BitString& b) const {
    if (p_.improvement == GaImprovement::None || p_.evaluation == PolygonEvaluation::NdError)
      return (*this)(b);
    std::vector<int> v = bitsToVertices(b);
    if (p_.evaluation == PolygonEvaluation::ErrorNd) v = repairVertexBudget(cost_, std::move(v), nd_max_);
    if (p_.error != PolygonErrorFunction::EInf) shiftVertices(cost_, v);
    std::fill(b.begin(), b.end(), 0);
    for (int i : v) b[static_cast<std::size_t>(i)] = 1;
    return (*this)(b);
  }

  bool thresholdMet(const BitString& b) const {
    const PolygonErrors e = errors(b);
    const bool err_ok = e.value(p_.error) <= p_.error_threshold;
    if (p_.evaluation == PolygonEvaluation::Error) return err_ok;
    return err_ok && e.n_d <= nd_max_;
  }

 private:
  const std::vector<cv::Point2d>& pts_;
  ChordCost cost_;
  const PolygonGaParams& p_;
  double bound_ = 1;
  int nd_max_ = 3;
};

std::vector<BitString> initialPopulation(const std::vector<cv::Point2d>& pts, const PolygonGaParams& p) {
  const std::size_t n = pts.size();
  const int size = std::max(2, p.ga.population);
  std::mt19937_64 rng(p.ga.seed ^ 0x9e3779b97f4a7c15ULL);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<BitString> pop;
  const BitString seed = nonZeroCurvatureIndividual(pts);
  for (int k = 0; k < size; ++k) {
    BitString b(n, 0);
    if (p.initial == GaInitialPopulation::Random) {
      for (auto& bit : b) bit = u(rng) < 0.5 ? 1 : 0;
    } else {
      b = seed;
      if (k > 0)
        for (auto& bit : b)
          if (u(rng) < p.seed_mutation_prob) bit ^= 1;
    }
    pop.push_back(std::move(b));
  }
  return pop;
}

}  // namespace

PolygonApprox approximatePolygonGa(const std::vector<cv::Point2d>& points, const PolygonGaParams& params,
                                   const GaProgress& progress) {
  if (points.size() < 3)
    throw std::invalid_argument("polygonal approximation needs at least 3 contour points");
  const auto t0 = std::chrono::steady_clock::now();
  const Evaluator eval(points, params);
  GaParams ga = params.ga;
  const bool improving = params.improvement != GaImprovement::None;
  const double work =
      static_cast<double>(points.size()) * ga.population * ga.replace_fraction * (improving ? 8 : 1);
  if (ga.threads > 1 && work < 20000) ga.threads = 1;  // thread start-up costs more than the evaluations
  GaImprove improve;
  if (improving) improve = [&](BitString& b) { return eval.improve(b); };
  const GaResult r = runGenetic(
      initialPopulation(points, params), [&](const BitString& b) { return eval(b); }, ga,
      [&](const BitString& b, double) { return eval.thresholdMet(b); }, progress, improve);
  PolygonApprox out;
  out.method = "ga";
  out.vertices = bitsToVertices(r.best);
  if (out.vertices.empty()) out.vertices.push_back(0);
  out.errors = polygonErrors(points, out.vertices);
  out.generations = r.generations;
  out.stop_reason = r.stop_reason;
  out.improvement = enumName(params.improvement);
  out.history = r.history;
  out.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace gw
