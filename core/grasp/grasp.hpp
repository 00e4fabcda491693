#pragma once
// Grasp description, evaluation and search results (thesis 5.2.5-5.2.7,
// fig. 5.2, tables 5.1-5.2).
//
// Frames and units: image pixels, u right, v DOWN (see
// perception/object_description.hpp). Contours keep the object on the right of
// travel; the outward unit normal at a point is n = (t.y, -t.x)/|t|.
//
// Stability criteria of a grasp (p1, p2) (thesis 5.2.6, fig. 5.2):
//  - gripper adaptation: alpha_i = curvature angle at p_i (180 = flat), must be
//    >= alpha_deg (table 5.2: 160 deg). Curvature function: curvature.hpp.
//  - force closure: beta_i = signed angle (deg, in (-180, 180]) from the ideal
//    finger direction to the outward normal N_i, |beta_i| <= beta_deg (10 deg).
//    The ideal outward normal is the direction from the other grasp point to
//    p_i for a squeezing grasp (the finger pushes along -N_i towards the other
//    point), and the direction from p_i to the other point for an expansion
//    grasp. Positive beta = the normal is rotated from +u towards +v
//    (clockwise on screen) relative to the ideal direction.
//  - distance to centroid: gamma = distance (px) from the centroid to the
//    (infinite) grasp line through p1 and p2, must be <= gamma_px (25 px).
//  - jaw fit (with jaw_fit_check): fit_i >= finger_width_px, fit_i the flat
//    contour length centred on p_i (Q_jaw's, grasp_quality.hpp).
//  - gripper limits (feasibility): min_opening_px <= |p1 p2| <= max_opening_px;
//    an expansion grasp also needs |p1 p2| >= finger_width_px (both fingers
//    must fit in the gap), so its OpeningMin threshold is max(min_opening, finger width).
//
// Type of an evaluated pair (evaluateGrasp): with outward normals,
//   squeezing  <=> both normals point away from the other point
//                  (n1.(p2-p1) < 0 and n2.(p1-p2) < 0): object between the fingers;
//   expansion  <=> both normals point towards the other point (the space
//                  between the points is empty: a hole or a concavity).
// Mixed cases get the type with the smaller |beta1| + |beta2| (they fail beta).
//
// Global quality (thesis 5.2.7, step 4; the thesis does not give its normalization):
//   Q_alpha = mean_i (180 - alpha_i) / (180 - alpha_deg)
//   Q_beta  = mean_i |beta_i| / beta_deg
//   Q_gamma = gamma / gamma_px
//   Q_open  = opening / sqrt(area)            (contact stability grows as the
//             points get closer, thesis 5.2.1; breaks the tie between the two
//             flat-sided grasps of a rectangle in favour of the short one)
//   quality = w_alpha Q_alpha + w_beta Q_beta + w_gamma Q_gamma + w_open Q_open
//           + w_torque Q_torque + w_jaw Q_jaw + w_range Q_range + w_ends Q_ends   (0 = best)
// Q_alpha, Q_beta, Q_gamma are <= 1 when their criterion holds. The gripper
// terms (torque arm, jaw fit, opening range, distance from the ends) and the
// presets "default" / "thesis" / "custom" are defined in grasp_quality.hpp;
// parameters quality_preset and quality_weight_*. The struct's default weights
// are the "default" preset's.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/enum_table.hpp"
#include "common/parameters.hpp"
#include "grasp/curvature.hpp"
#include "grasp/grasp_quality.hpp"
#include "perception/object_description.hpp"

namespace gw {

enum class GraspType { Squeezing, Expansion };
/// "squeezing" / "expansion" (the JSON values).
inline constexpr auto kGraspTypeTable = makeEnumTable<GraspType>(
    "grasp type", {{GraspType::Squeezing, "squeezing"}, {GraspType::Expansion, "expansion"}});
constexpr const auto& enumTable(GraspType) { return kGraspTypeTable; }
inline const char* name(GraspType t) { return enumName(t); }

/// JawFit1/2: the flat contour (alpha >= alpha_deg) centred on contact i must be
/// at least as long as the jaw (finger_width_px): a pad wider than the flat region
/// it lands on rests on the region's ends. Enforced only with jaw_fit_check.
enum class Criterion { Alpha1, Alpha2, Beta1, Beta2, Gamma, OpeningMin, OpeningMax, JawFit1, JawFit2 };
/// "alpha1", "alpha2", "beta1", "beta2", "gamma", "opening_min", "opening_max", "jaw_fit1", "jaw_fit2".
inline constexpr auto kCriterionTable =
    makeEnumTable<Criterion>("criterion", {{Criterion::Alpha1, "alpha1"},
                                           {Criterion::Alpha2, "alpha2"},
                                           {Criterion::Beta1, "beta1"},
                                           {Criterion::Beta2, "beta2"},
                                           {Criterion::Gamma, "gamma"},
                                           {Criterion::OpeningMin, "opening_min"},
                                           {Criterion::OpeningMax, "opening_max"},
                                           {Criterion::JawFit1, "jaw_fit1"},
                                           {Criterion::JawFit2, "jaw_fit2"}});
constexpr const auto& enumTable(Criterion) { return kCriterionTable; }
inline const char* name(Criterion c) { return enumName(c); }
/// The criterion's measure must be >= its threshold (alpha, opening_min, jaw fit); otherwise <=.
constexpr bool criterionIsLowerBound(Criterion c) {
  return c == Criterion::Alpha1 || c == Criterion::Alpha2 || c == Criterion::OpeningMin ||
         c == Criterion::JawFit1 || c == Criterion::JawFit2;
}
/// The criterion's measure is a length in px (gamma, openings, jaw fit); otherwise an angle in deg.
constexpr bool criterionInPx(Criterion c) {
  return c == Criterion::Gamma || c == Criterion::OpeningMin || c == Criterion::OpeningMax ||
         c == Criterion::JawFit1 || c == Criterion::JawFit2;
}

/// How grasp regions are limited (thesis 5.2.7, step 1, see grasp_search.hpp).
enum class RegionAccumulation {
  Bending,  ///< accumulate the signed turning of the region (sign(turn) (180 - alpha_i) / gain); default
  Excess    ///< accumulate alpha_i - alpha (literal reading of thesis 5.2.7, step 1)
};
inline constexpr auto kRegionAccumulationTable = makeEnumTable<RegionAccumulation>(
    "region_accumulation",
    {{RegionAccumulation::Bending, "bending"}, {RegionAccumulation::Excess, "excess"}});
constexpr const auto& enumTable(RegionAccumulation) { return kRegionAccumulationTable; }

/// Parameters of grasp evaluation and search (group "grasp").
struct GraspParams {
  double alpha_deg = 160;      ///< curvature threshold (table 5.2)
  double beta_deg = 10;        ///< angular threshold (table 5.2)
  double gamma_px = 25;        ///< distance-to-centroid threshold (table 5.2)
  double finger_width_px = 9;  ///< projected finger width = 2k (fig. 5.2)
  CurvatureFunction curvature_function = CurvatureFunction::KTorsion;
  RegionAccumulation region_accumulation = RegionAccumulation::Bending;
  double region_bending_limit_deg = 40;  ///< Bending: close a region when it has turned by this much
  double region_excess_limit_deg = 600;  ///< Excess: close a region when sum(alpha_i - alpha) reaches this
  double min_region_length_px = 5;       ///< shorter regions are dropped (finger positioning tolerance)
  bool use_holes = true;                 ///< regions on internal contours too (thesis 5.2.7, step 1)
  bool exhaustive_refinement = false;    ///< score every point pair of each compatible pair, no bound
  // The gripper (min/max_opening_px, finger_width_px, clearance_px) is one
  // GripperProfile (grasp/gripper_profile.hpp: gripperOf / applyGripper, JSON files).
  double min_opening_px = 0;      ///< gripper: minimum finger distance
  double max_opening_px = 10000;  ///< gripper: maximum finger distance
  double clearance_px = 5;  ///< pre-grasp opening = contact distance + 2 clearance (grasp_rectangle.hpp)
  /// Enforce JawFit1/2 (off by default: the checks are reported, never failed, so the
  /// rankings of the default parameters do not change).
  bool jaw_fit_check = false;
  QualityPreset quality_preset = QualityPreset::Default;  ///< how fromParameters() sets the weights
  double quality_weight_alpha = 1, quality_weight_beta = 1, quality_weight_gamma = 1;
  double quality_weight_opening = 0;
  double quality_weight_torque = 1, quality_weight_jaw = 1, quality_weight_range = 1, quality_weight_ends = 1;
  double quality_weight_gap = 1;
  QualityWeights weights() const {
    return {quality_weight_alpha,   quality_weight_beta,   quality_weight_gamma,
            quality_weight_opening, quality_weight_torque, quality_weight_jaw,
            quality_weight_range,   quality_weight_ends,   quality_weight_gap};
  }
  /// Sets the quality_weight_* fields to `w`.
  void setWeights(const QualityWeights& w);

  /// The field table (common/param_table.hpp) behind specs(), fromParameters() and toParameters().
  static const ParamTable<GraspParams>& table();
  static std::vector<ParamSpec> specs();
  /// Names absent from `p` keep their default; min_opening_px > max_opening_px is a ParameterError.
  static GraspParams fromParameters(const ParameterSet& p);
  void toParameters(ParameterSet& p) const;  ///< `p` must hold specs()
};

struct CriterionCheck {
  Criterion criterion = Criterion::Alpha1;
  double value = 0;      ///< the measure (deg or px; beta as |beta_i|)
  double threshold = 0;  ///< the limit it is compared with
  double excess = 0;     ///< how much it fails by (>= 0; 0 when ok)
  bool failed = false;
};

struct GraspEvaluation {
  double alpha1_deg = 180, alpha2_deg = 180;
  double beta1_deg = 0, beta2_deg = 0;  ///< signed, see above
  double gamma_px = 0;
  double opening_px = 0;  ///< |p1 p2|
  GraspType type = GraspType::Squeezing;
  std::vector<CriterionCheck> checks;  ///< one per Criterion, in enum order
  int failed_count = 0;
  double quality = 0;    ///< 0 = best, see above
  QualityTerms terms;    ///< every normalised term of the quality
  bool feasible = true;  ///< opening within the gripper limits

  bool stable() const { return failed_count == 0; }
  /// Names of failed criteria, e.g. "gamma (+54.0 px), beta2 (+5.5 deg)".
  std::string reasons() const;
};

/// Relative location of the grasp line w.r.t. the moments (table 5.1, thesis 5.2.5).
/// Lengths are divided by s = sqrt(area_px2) so that the description is
/// invariant to translation, rotation AND scale (the thesis says "normalized
/// with respect to the area"; its table 5.1 magnitudes suggest dividing by the
/// area itself, which is not scale invariant, so we use sqrt(area)).
/// X = intersection of the grasp line with the I_min axis (through the centroid,
/// direction e_min = (cos theta_min, sin theta_min)); d = unit vector p1 -> p2.
struct RelativeGraspCoords {
  double dist_c = 0;            ///< (X - centroid) . e_min / s
  double angle_w_imin_deg = 0;  ///< angle from e_min to d, deg in (-180, 180], +u towards +v
  double dist_gp1 = 0;          ///< (p1 - X) . d / s (negative when X lies after p1)
  double dist_gp2 = 0;          ///< (p2 - X) . d / s
};

/// Computes the relative coordinates. If the grasp line is parallel to the
/// I_min axis (|sin| < 1e-12), X is taken as the foot of the perpendicular from the centroid.
RelativeGraspCoords relativeCoords(const ShapeMoments& m, cv::Point2d p1, cv::Point2d p2);
/// Inverse: the grasp points (px) of relative coordinates on an object with moments m
/// (translation of a grasp via moments, thesis 5.3).
std::pair<cv::Point2d, cv::Point2d> graspLineFromRelative(const ShapeMoments& m,
                                                          const RelativeGraspCoords& r);

/// How the search's exact refinement (grasp/pair_refinement.hpp) ended on a candidate's
/// region pair: not pruned (the candidate is the pair's best point pair), or pruned by a
/// bound that did not beat the selected grasp (the candidate is then the best point pair
/// scored before the prune, or the points at the region centres).
struct PairRefinement {
  bool pruned = false;
  int bound_failed = 0;      ///< lower bound of the failed criteria of the pruned point pairs
  double bound_quality = 0;  ///< lower bound of their quality
  int best_failed = 0;       ///< the search's best grasp (the selected one when stable)
  double best_quality = 0;
  /// "" when not pruned, else e.g. "pruned: bound 0.812 >= best 0.640" or
  /// "pruned: bound fails 1 >= best fails 0".
  std::string reason() const;
};

/// A grasp: two contact points in all descriptions plus its evaluation.
struct Grasp {
  LocationCoord p1_loc, p2_loc;
  RrpCoord p1_rrp, p2_rrp;
  cv::Point2d p1_px, p2_px;
  cv::Point2d n1, n2;  ///< outward unit normals at p1, p2
  GraspType type = GraspType::Squeezing;
  GraspEvaluation eval;
  RelativeGraspCoords relative;
  int region1 = -1, region2 = -1;  ///< indices into GraspSearchResult::regions, -1 if n/a
  PairRefinement refinement;       ///< how the search's refinement ended on this pair
};

/// Evaluates the pair (p1, p2) on `obj` (thesis 5.2.6): computes alpha_i and
/// the normals on the points' contours with the params' curvature function and
/// neighbourhood, beta_i, gamma (centroid from obj.moments), the type, the
/// checks and the quality. Throws std::out_of_range for bad indices.
GraspEvaluation evaluateGrasp(const ObjectDescription& obj, LocationCoord p1, LocationCoord p2,
                              const GraspParams& params);
/// Same, from already computed measures (used by the search; evaluateGrasp calls it).
/// With `frame` (qualityFrame(obj)) the gripper terms are computed too, fit1_px
/// and fit2_px being the flat contour lengths centred on the contacts (Q_jaw);
/// without it they are 0.
GraspEvaluation evaluateMeasures(cv::Point2d p1, cv::Point2d p2, cv::Point2d n1, cv::Point2d n2,
                                 double alpha1_deg, double alpha2_deg, const ShapeMoments& moments,
                                 const GraspParams& params, const QualityFrame* frame = nullptr,
                                 double fit1_px = 0, double fit2_px = 0);
/// Builds a complete Grasp (all descriptions + evaluation) for two contour points.
Grasp makeGrasp(const ObjectDescription& obj, LocationCoord p1, LocationCoord p2, const GraspParams& params);
/// The same with `frame` = qualityFrame(obj) computed once for several grasps on obj.
Grasp makeGrasp(const ObjectDescription& obj, LocationCoord p1, LocationCoord p2, const GraspParams& params,
                const QualityFrame& frame);

/// A grasp region: consecutive contour points with alpha_i >= alpha (thesis 5.2.7, step 1).
struct GraspRegion {
  int contour = 0;
  int first = 0, last = 0,
      center = 0;                    ///< indices into the contour's complete points; may wrap (last < first)
  cv::Point2d normal;                ///< mean outward unit normal
  double accumulated_curvature = 0;  ///< |accumulated quantity| (deg), see RegionAccumulation
  int count = 0;                     ///< number of points in the region
};

struct CompatiblePair {
  int region1 = 0, region2 = 0;  ///< indices into regions
  GraspType type = GraspType::Squeezing;
};

enum class GraspSearchStatus { Ok, NoObject, ContourTooSmall, NoRegions, NoCompatiblePair, NoStableGrasp };
/// "ok", "no_object", "contour_too_small", "no_regions", "no_compatible_pair", "no_stable_grasp".
inline constexpr auto kGraspSearchStatusTable = makeEnumTable<GraspSearchStatus>(
    "grasp search status", {{GraspSearchStatus::Ok, "ok"},
                            {GraspSearchStatus::NoObject, "no_object"},
                            {GraspSearchStatus::ContourTooSmall, "contour_too_small"},
                            {GraspSearchStatus::NoRegions, "no_regions"},
                            {GraspSearchStatus::NoCompatiblePair, "no_compatible_pair"},
                            {GraspSearchStatus::NoStableGrasp, "no_stable_grasp"}});
constexpr const auto& enumTable(GraspSearchStatus) { return kGraspSearchStatusTable; }
inline const char* name(GraspSearchStatus s) { return enumName(s); }

struct GraspSearchResult {
  /// Curvature function (deg, 180 = flat) of each contour, index-aligned with
  /// contours[c].points (what the GUI's curvature plot shows). Empty for a
  /// contour skipped (holes when use_holes is false).
  std::vector<std::vector<double>> curvature_deg;
  std::vector<int> k_points;  ///< neighbourhood k used on each contour
  std::vector<GraspRegion> regions;
  std::vector<CompatiblePair> pairs;
  /// One candidate per compatible pair, best first (fewer failed criteria, then quality,
  /// then the pairs not pruned first)
  std::vector<Grasp> grasps;
  int selected = -1;  ///< index into grasps of the selected grasp, -1 if none is stable
  GraspSearchStatus status = GraspSearchStatus::NoObject;
  std::string message;  ///< human-readable explanation of the status

  const Grasp* selectedGrasp() const {
    return selected >= 0 ? &grasps[static_cast<std::size_t>(selected)] : nullptr;
  }
};

}  // namespace gw
