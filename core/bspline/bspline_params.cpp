// Field table of the automatic B-spline setup's parameters (group "contour", names spline_*).
#include "bspline/bspline_fit.hpp"

namespace gw {

const ParamTable<BSplineFitParams>& BSplineFitParams::table() {
  using F = ParamFields<BSplineFitParams>;
  using P = BSplineFitParams;
  static const ParamTable<BSplineFitParams> t(
      "contour", {
                     F::real("spline_accuracy_px", &P::accuracy_px, 0.05, 1000, "px",
                             "degree of accuracy E: maximum spline-contour error (table 4.6: 3 px)"),
                     F::real("spline_k_fraction", &P::k_fraction, 0.001, 0.25, "of N",
                             "k of the k-cosine curvature (eq. 4.21) as a fraction of the contour points"),
                     F::integer("spline_k_min", &P::k_min, 1, 1000, "points", "smallest k of the k-cosine"),
                     F::real("spline_flat_threshold_deg", &P::flat_threshold_deg, 0, 90, "deg",
                             "curvature below this counts as flat (no convexity / concavity)"),
                     F::integer("spline_max_iterations", &P::max_iterations, 0, 1000, "iterations",
                                "refinement iterations at most"),
                     F::real("spline_search_px", &P::search_px, 0, 100000, "px",
                             "normal-correspondence search distance; 0 = max(10, 5 E, 0.1 sqrt(area))"),
                 });
  return t;
}

std::vector<ParamSpec> BSplineFitParams::specs() { return table().specs(); }
BSplineFitParams BSplineFitParams::fromParameters(const ParameterSet& p) { return table().fromParameters(p); }
void BSplineFitParams::toParameters(ParameterSet& p) const { table().toParameters(*this, p); }

}  // namespace gw
