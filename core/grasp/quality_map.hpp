#pragma once
// The quality map: the global quality (grasp.hpp, thesis 5.2.7, step 4) of EVERY
// pair of contour points of an object, the exhaustive optimum over all pairs,
// and how the grasp search's choice (algorithm 5.1, grasp_search.hpp) compares.
//
// Evaluation: PairEvaluator computes, once per contour, the curvature function
// alpha_i and the outward normals exactly as the search does (contourGeometry
// with k = kFromFingerWidth), then evaluates a pair with evaluateMeasures() --
// the function that gives the search's candidates their figures. So
// PairEvaluator(obj, prm).evaluate(g.p1_loc, g.p2_loc) equals g.eval for every
// grasp g of the search, and equals evaluateGrasp() for any pair.
//
// Admissible points: those of the contours the search uses (external contour
// with >= 8 points; holes with >= 8 points when use_holes), not on the image
// border (the search never places a finger there), and not on a flat run (alpha_i >=
// alpha_deg) shorter than min_region_length_px: the thesis's lower bound on a grasp
// region (thesis 5.2.7, step 1: too small to allow for the fingers' positioning tolerance), which
// no search can place a finger on. Pairs (a, b) and (b, a) have the same quality;
// a point with itself is not a grasp.
//
// Exhaustive optimum: the stable pair (every criterion holds) of lowest
// quality over all admissible pairs, O(N^2) evaluations for N points.
//
// Map: the admissible contours laid end to end (external first, then holes:
// one block per contour), sampled every `step` points so that the map has at
// most max_samples rows; cell (r, c) holds the quality of the pair (sample r,
// sample c) and its label: stable, or the FIRST criterion (enum order alpha1,
// alpha2, beta1, beta2, gamma, opening_min, opening_max) that fails.
#include <cstdint>
#include <vector>

#include "grasp/grasp_search.hpp"

namespace gw {

/// Evaluates arbitrary point pairs of one object with the search's measures.
class PairEvaluator {
 public:
  PairEvaluator(const ObjectDescription& obj, const GraspParams& params);
  /// Contours whose points may be grasp points (see above).
  bool contourUsed(int contour) const;
  /// The point is admissible (used contour, not on the image border).
  bool admissible(LocationCoord l) const;
  /// evaluateMeasures() of the pair. Throws std::out_of_range for a bad index or an unused contour.
  GraspEvaluation evaluate(LocationCoord p1, LocationCoord p2) const;
  const ObjectDescription& object() const { return *obj_; }
  const GraspParams& params() const { return prm_; }

 private:
  struct ContourMeasures {
    std::vector<double> curvature_deg;
    std::vector<cv::Point2d> normals;
    std::vector<double> fit_px;  ///< flatRunFits() (the jaw term), as in the search
    std::vector<double> run_px;  ///< length of the flat run holding each point, 0 off runs
  };
  const ObjectDescription* obj_;
  GraspParams prm_;
  QualityFrame frame_;                     ///< the gripper terms' per-object data, as in the search
  std::vector<ContourMeasures> measures_;  ///< empty for an unused contour
};

/// Label of a map cell: 0 stable, 1 + Criterion for the first failed criterion.
enum class PairLabel : std::uint8_t {
  Stable = 0,
  Alpha1,
  Alpha2,
  Beta1,
  Beta2,
  Gamma,
  OpeningMin,
  OpeningMax,
  SamePoint  ///< the diagonal
};
const char* name(PairLabel l);  ///< "stable", "alpha1", ..., "opening_max", "same_point"
PairLabel labelOf(const GraspEvaluation& e);

struct QualityMapBlock {
  int contour = 0;       ///< index in the object's contours
  int first_sample = 0;  ///< first row/column of the block
  int samples = 0;       ///< rows/columns of the block
};

struct PairOptimum {
  bool found = false;  ///< some admissible pair is stable
  LocationCoord p1, p2;
  GraspEvaluation eval;
};

struct QualityMapOptions {
  int max_samples = 300;    ///< rows (= columns) of the map at most; the step follows
  bool exhaustive = true;   ///< compute the exhaustive optimum (O(N^2))
  bool with_search = true;  ///< run the grasp search for comparison
  int search_repeats = 5;   ///< search timed as the median of this many runs
};

struct QualityMap {
  int step = 1;  ///< subsampling factor: one sample every `step` contour points
  std::vector<QualityMapBlock> blocks;
  std::vector<LocationCoord> samples;  ///< row/column -> contour point
  cv::Mat1f quality;                   ///< samples x samples, quality of each pair (NaN on the diagonal)
  cv::Mat1b label;                     ///< samples x samples, PairLabel

  PairOptimum optimum;  ///< exhaustive, over ALL admissible pairs (not only the samples)
  long long pairs_evaluated = 0;
  double exhaustive_ms = 0;  ///< CPU time of the calling thread
  int admissible_points = 0;

  GraspSearchResult search;  ///< the search's result on the same object (with_search)
  double search_ms = 0;      ///< median CPU time (calling thread) of one search

  /// Row/column of the sample nearest to contour point l (same contour), -1 if its contour is not mapped.
  int sampleIndex(LocationCoord l) const;
  /// search quality / optimum quality (1 = the optimum; NaN when either has no stable grasp).
  double qualityRatio() const;
  /// The search selected a grasp of the optimum's quality (within 1e-12 max(1, q_opt)).
  bool searchFindsOptimum() const;
};

QualityMap computeQualityMap(const ObjectDescription& obj, const GraspParams& params,
                             const QualityMapOptions& options = {});

/// The exhaustive optimum alone (also counts the pairs evaluated).
PairOptimum exhaustiveOptimum(const PairEvaluator& ev, long long* pairs_evaluated = nullptr);

/// Where the search's path loses the exhaustive optimum (first step that drops it):
/// none (the selection's quality equals the optimum's: |q_search - q_opt| <= 1e-12 max(1, q_opt),
/// or there is no optimum), a point of the optimum outside every grasp region (step 1),
/// its two regions not a compatible pair (step 2), the compatible pair's grasp type (from the
/// region centres' normals, step 2 (c)) not the optimum's, so its point pairs are scored as
/// the other type, or the pair refined to a worse grasp than the optimum (step 3: the branch
/// and bound is exact, so this names a wrong bound).
enum class SearchMiss { None, PointOutsideRegions, PairNotCompatible, PairTypeDiffers, RefinementMissed };
inline constexpr auto kSearchMissTable =
    makeEnumTable<SearchMiss>("search miss", {{SearchMiss::None, "none"},
                                              {SearchMiss::PointOutsideRegions, "point_outside_regions"},
                                              {SearchMiss::PairNotCompatible, "pair_not_compatible"},
                                              {SearchMiss::PairTypeDiffers, "pair_type_differs"},
                                              {SearchMiss::RefinementMissed, "refinement_missed"}});
constexpr const auto& enumTable(SearchMiss) { return kSearchMissTable; }
inline const char* name(SearchMiss m) { return enumName(m); }  ///< "none", "point_outside_regions", ...

struct SearchMissDiagnosis {
  SearchMiss cause = SearchMiss::None;
  int region1 = -1, region2 = -1;  ///< regions (search.regions) holding the optimum's points, -1 if none
  double refined_quality = 0;      ///< quality of the refined grasp of that pair (RefinementMissed)
  std::string refinement;          ///< that candidate's PairRefinement::reason() (RefinementMissed)
};
/// Diagnosis of map.search against map.optimum (both must have been computed).
SearchMissDiagnosis diagnoseSearchMiss(const QualityMap& map, const ObjectDescription& obj);

}  // namespace gw
