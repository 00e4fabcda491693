#pragma once
// The contour representation filter (thesis 4.3-4.4): the selected object's
// contours as a polygonal approximation (the GA of 4.3, the optimal polygon or
// Douglas-Peucker at the same vertex budget) or as the automatic B-spline of
// 4.4. Plain result structs for the viewers; drawing is in widgets/.
//
// Vertex budget of the optimal polygon and of Douglas-Peucker: the GA's T_nd
// (ga_nd_threshold, else round(ga_nd_threshold_fraction * N), at least 3), so
// the three polygons are compared at equal n_d; dp_epsilon_px > 0 runs
// Douglas-Peucker with that tolerance instead. The optimal polygon of a contour
// above kDockOptimalExactLimit points (O(M N^3) with every start) tries 2 start
// vertices only and says so (PolygonApprox::exact = false). Parameters: group "contour"
// (contour_representation, contour_holes, dp_epsilon_px, the GA's ga_* and the
// spline's spline_*).
#include <optional>
#include <string>
#include <vector>

#include "bspline/bspline_fit.hpp"
#include "common/enum_table.hpp"
#include "perception/object_description.hpp"
#include "polygon/polygon_ga.hpp"

namespace gw {

enum class ContourMethod { None, GaPolygon, OptimalPolygon, DouglasPeucker, BSpline };
inline constexpr auto kContourMethodTable =
    makeEnumTable<ContourMethod>("contour_representation", {{ContourMethod::None, "none"},
                                                            {ContourMethod::GaPolygon, "ga"},
                                                            {ContourMethod::OptimalPolygon, "optimal"},
                                                            {ContourMethod::DouglasPeucker, "dp"},
                                                            {ContourMethod::BSpline, "bspline"}});
constexpr const auto& enumTable(ContourMethod) { return kContourMethodTable; }

/// Contours up to this many points get the exact optimal polygon (every start vertex).
inline constexpr int kDockOptimalExactLimit = 200;

struct ContourRepresentationParams {
  ContourMethod method = ContourMethod::None;
  bool holes = true;         ///< also represent the holes (else the external contour only)
  double dp_epsilon_px = 0;  ///< > 0: Douglas-Peucker tolerance instead of the vertex budget
  PolygonGaParams ga;
  BSplineFitParams spline;

  /// Own fields, then PolygonGaParams::specs() and BSplineFitParams::specs().
  static std::vector<ParamSpec> specs();
  static ContourRepresentationParams fromParameters(const ParameterSet& p);
  void toParameters(ParameterSet& p) const;
  /// The vertex budget on a contour of n points (see above).
  int vertexBudget(int n) const;
};

/// One contour's representation.
struct ContourShape {
  int contour = 0;                       ///< index in the object's contours (0 = external)
  std::optional<PolygonApprox> polygon;  ///< GA / optimal / DP: vertices index Contour::points
  std::optional<BSplineFitResult> spline;
  std::string error;  ///< why this contour has no representation (too few points, fit failed)
};

struct ContourRepresentationResult {
  ContourMethod method = ContourMethod::None;
  std::vector<ContourShape> contours;
  double time_ms = 0;
  bool reused = false;  ///< same contours and parameters as the previous frame: not recomputed
  bool empty() const { return method == ContourMethod::None || contours.empty(); }
};

/// Computes the representation of `obj` (no object: empty contours). `progress`
/// gets the GA's history per generation (contour index, result so far); false cancels.
using ContourGaProgress = std::function<bool(int contour, const GaResult&)>;
ContourRepresentationResult representContours(const ObjectDescription& obj,
                                              const ContourRepresentationParams& p,
                                              const ContourGaProgress& progress = {});

}  // namespace gw
