#include "pipeline/contour_representation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "common/param_table.hpp"
#include "polygon/polygon_baselines.hpp"

namespace gw {
namespace {

const ParamTable<ContourRepresentationParams>& ownTable() {
  using F = ParamFields<ContourRepresentationParams>;
  using P = ContourRepresentationParams;
  static const ParamTable<ContourRepresentationParams> t(
      "contour",
      {F::choice("contour_representation", &P::method, kContourMethodTable,
                 "representation of the selected object's contours: GA polygon (4.3), optimal polygon, "
                 "Douglas-Peucker, automatic B-spline (4.4) or none"),
       F::boolean("contour_holes", &P::holes, "also represent the holes (internal contours)"),
       F::real("dp_epsilon_px", &P::dp_epsilon_px, 0, 10000, "px",
               "Douglas-Peucker tolerance; 0 = the GA's vertex budget T_nd")});
  return t;
}

ContourShape representOne(const Contour& c, int index, const ContourRepresentationParams& p,
                          const ContourGaProgress& progress) {
  ContourShape s;
  s.contour = index;
  const int n = static_cast<int>(c.points.size());
  const int budget = p.vertexBudget(n);
  try {
    switch (p.method) {
      case ContourMethod::GaPolygon:
        s.polygon = approximatePolygonGa(c.points, p.ga,
                                         [&](const GaResult& r) { return !progress || progress(index, r); });
        break;
      case ContourMethod::OptimalPolygon:
        s.polygon =
            optimalPolygon(c.points, budget, {kDockOptimalExactLimit, 1});  // says exact = false above
        break;
      case ContourMethod::DouglasPeucker:
        s.polygon = p.dp_epsilon_px > 0 ? douglasPeucker(c.points, p.dp_epsilon_px)
                                        : douglasPeuckerVertices(c.points, budget);
        break;
      case ContourMethod::BSpline:
        s.spline = fitBSpline(c.points, p.spline);
        break;
      case ContourMethod::None:
        break;
    }
  } catch (const std::exception& e) {
    s.error = e.what();
  }
  return s;
}

}  // namespace

std::vector<ParamSpec> ContourRepresentationParams::specs() {
  std::vector<ParamSpec> s = ownTable().specs();
  for (const auto& v : {PolygonGaParams::specs(), BSplineFitParams::specs()})
    s.insert(s.end(), v.begin(), v.end());
  return s;
}

ContourRepresentationParams ContourRepresentationParams::fromParameters(const ParameterSet& p) {
  ContourRepresentationParams r = ownTable().fromParameters(p);
  r.ga = PolygonGaParams::fromParameters(p);
  r.spline = BSplineFitParams::fromParameters(p);
  return r;
}

void ContourRepresentationParams::toParameters(ParameterSet& p) const {
  ownTable().toParameters(*this, p);
  ga.toParameters(p);
  spline.toParameters(p);
}

int ContourRepresentationParams::vertexBudget(int n) const {
  const int t =
      ga.nd_threshold > 0 ? ga.nd_threshold : static_cast<int>(std::lround(ga.nd_threshold_fraction * n));
  return std::min(n, std::max(3, t));
}

ContourRepresentationResult representContours(const ObjectDescription& obj,
                                              const ContourRepresentationParams& p,
                                              const ContourGaProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  ContourRepresentationResult r;
  r.method = p.method;
  if (p.method == ContourMethod::None) return r;
  for (std::size_t i = 0; i < obj.contours.size(); ++i) {
    if (i > 0 && !p.holes) break;
    r.contours.push_back(representOne(obj.contours[i], static_cast<int>(i), p, progress));
  }
  r.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace gw
