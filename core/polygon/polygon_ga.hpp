#pragma once
// Polygonal approximation of a closed contour by the genetic algorithm of
// thesis 4.3.2 (defaults of table 4.5).
//
// Individual: one bit per contour point, 1 = the point is a vertex. The GA
// minimises an evaluation function of the polygon's error E (E2, Einf or Eo,
// polygon_error.hpp), its number of vertices n_d, and two thresholds:
// T_nd = nd_threshold_fraction * N (table 4.5: N/5) and T_E = error_threshold.
//  - error():    f = E
//  - error_nd(): f = E + delta * T_nd / n_d               if n_d <= T_nd
//                f = E + P * (1 + n_d - T_nd)              otherwise
//    ("a penalty if n_d exceeds the threshold, a value inversely proportional
//    to n_d otherwise"; P = an upper bound of E on this contour, so any
//    polygon within the vertex budget beats any polygon above it; delta = 1e-6 P)
//  - nd_error(): f = n_d + 1 / (1 + E / T_E)               if E <= T_E
//                f = n_d + N + 1 + E / T_E                 otherwise
//    (the term below the threshold is in [1/2, 1): n_d dominates, ties go to
//    the larger error, "inversely proportional to the error")
// Individuals with fewer than 3 vertices are evaluated as if infeasible
// (f = P * (N + 1), a polygon needs 3 vertices to enclose an area).
//
// Initial population (table 4.5): Random (each bit 1 with probability 1/2) or
// Seed = the non-zero-curvature individual (points where the contour turns:
// cross(p_i - p_{i-1}, p_{i+1} - p_i) != 0) copied once and, for the rest of
// the population, mutated with seed_mutation_prob per bit (default 0.1).
// Local improvement (not in the thesis; ga_improvement, polygon_improve.hpp):
// repair_shift repairs each new individual to the vertex budget T_nd
// (error_nd()) and shifts its vertices to a local minimum of E2 (error() and
// error_nd() with E2 or Eo; nd_error() and Einf are left to the GA alone);
// none = the thesis's GA. The `thesis` setting (thesisSetting()) is table 4.5's
// defaults with no improvement.
// Threshold stopping criterion (thesis 4.3.2, criterion 4): error() stops at
// E <= T_E; error_nd() at E <= T_E with n_d <= T_nd; nd_error() at
// n_d <= T_nd with E <= T_E.
#include <chrono>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/param_table.hpp"
#include "polygon/genetic.hpp"
#include "polygon/polygon_error.hpp"
#include "polygon/polygon_improve.hpp"

namespace gw {

enum class PolygonEvaluation { Error, ErrorNd, NdError };
inline constexpr auto kPolygonEvaluationTable =
    makeEnumTable<PolygonEvaluation>("ga_evaluation", {{PolygonEvaluation::Error, "error"},
                                                       {PolygonEvaluation::ErrorNd, "error_nd"},
                                                       {PolygonEvaluation::NdError, "nd_error"}});
constexpr const auto& enumTable(PolygonEvaluation) { return kPolygonEvaluationTable; }
const char* name(PolygonEvaluation e);                              ///< "error", "error_nd", "nd_error"
PolygonEvaluation polygonEvaluationFromName(const std::string& s);  ///< throws ParameterError

enum class GaInitialPopulation { Random, Seed };
inline constexpr auto kGaInitialPopulationTable = makeEnumTable<GaInitialPopulation>(
    "ga_initial", {{GaInitialPopulation::Random, "random"}, {GaInitialPopulation::Seed, "seed"}});
constexpr const auto& enumTable(GaInitialPopulation) { return kGaInitialPopulationTable; }
const char* name(GaInitialPopulation i);  ///< "random", "seed"
GaInitialPopulation gaInitialPopulationFromName(const std::string& s);

struct PolygonGaParams {
  PolygonErrorFunction error = PolygonErrorFunction::Eo;  ///< table 4.5 default Eo
  PolygonEvaluation evaluation = PolygonEvaluation::Error;
  double nd_threshold_fraction = 0.2;  ///< T_nd = fraction * N (N/5)
  int nd_threshold = 0;                ///< > 0: T_nd in vertices, overrides the fraction
  double error_threshold = 0.05;       ///< T_E, in the units of `error`
  GaInitialPopulation initial = GaInitialPopulation::Random;
  double seed_mutation_prob = 0.1;  ///< table 4.5: [0.05, 0.9], default 0.1
  GaImprovement improvement = GaImprovement::RepairShift;
  GaParams ga;  ///< population 500, 100 generations, ...

  /// Table 4.5's defaults with the thesis's plain GA (no local improvement).
  static PolygonGaParams thesisSetting();
  /// The field table (common/param_table.hpp, group "contour", names ga_*).
  static const ParamTable<PolygonGaParams>& table();
  static std::vector<ParamSpec> specs();
  static PolygonGaParams fromParameters(const ParameterSet& p);  ///< absent names keep their default
  void toParameters(ParameterSet& p) const;                      ///< `p` must hold specs()
};

/// A polygonal approximation with its errors; vertices index the contour.
struct PolygonApprox {
  std::string method;         ///< "ga", "optimal", "dp"
  std::vector<int> vertices;  ///< increasing indices into the contour's points
  PolygonErrors errors;
  int generations = 0;                ///< GA only
  std::string stop_reason;            ///< GA only
  std::string improvement;            ///< GA only: "repair_shift" or "none"
  std::vector<GaGeneration> history;  ///< GA only: best / mean evaluation per generation
  bool exact = true;                  ///< optimal only: false when not every start vertex was tried
  int starts_tried = 0;               ///< optimal only: start vertices tried by the DP
  double time_ms = 0;
};

/// The vertex indices of an individual (positions of its 1 bits).
std::vector<int> bitsToVertices(const BitString& bits);
/// The non-zero-curvature individual of `points` (see above).
BitString nonZeroCurvatureIndividual(const std::vector<cv::Point2d>& points);

/// Runs the GA on a closed contour (>= 3 points; std::invalid_argument otherwise).
PolygonApprox approximatePolygonGa(const std::vector<cv::Point2d>& points, const PolygonGaParams& params,
                                   const GaProgress& progress = {});

}  // namespace gw
