#pragma once
// Extended global quality of a grasp (thesis 5.2.6 extended for a real
// two-finger gripper). Every term is normalised so that 0 is best and about
// 1 is the limit of what is acceptable; quality = sum_t w_t Q_t.
//
// Thesis terms (grasp.hpp): Q_alpha, Q_beta, Q_gamma, Q_open = opening / sqrt(area).
// New terms, with p1, p2 the contacts, m = (p1 + p2) / 2 the grasp centre,
// c the centroid, r_g = sqrt((mu20 + mu02) / area) the radius of gyration (px):
//   Q_torque = |m - c| / r_g
//              (torque arm of gravity about the grasp centre; gamma only
//              measures the distance to the grasp LINE)
//   Q_jaw    = mean_i max(0, 1 - fit_i / finger_width_px)
//              (fit_i = length of flat contour (alpha_i >= alpha_deg) centred
//              on contact i, px: both jaws must sit on their regions)
//   Q_range  = (|p1 p2| + 2 clearance_px) / min(max_opening_px, L)
//              (share of the usable range the pre-grasp opening takes: the
//              gripper's range, or the object's length L = s_hi - s_lo below
//              when the gripper opens wider than that -- the default
//              max_opening_px is "no limit", and a grasp across the object's
//              narrow side is then still preferred to one along its length)
//   Q_ends   = 1 - min(s - s_lo, s_hi - s) / ((s_hi - s_lo) / 2)
//              (s = projection of m on the major (minimum-inertia) axis,
//              [s_lo, s_hi] the object's extent along it: 0 in the middle,
//              1 at an end)
//   Q_gap    = share of the segment p1 p2 that is not what the jaws close
//              over: free space (hole or outside) for a squeezing grasp,
//              object for an expansion grasp (gapFraction(): exact, from the
//              segment's crossings with every contour). A squeeze across a
//              ladder's whole width over a hole, or across a mug and its
//              handle, is worse than one across a single rail or the body.
//              It is computed for stable pairs only (the others rank by their
//              failures first), and by the search only for a pair that would
//              beat its rival without it (>= 0), at most 32 per grid (pair_score.hpp).
//
// Presets (parameter quality_preset): "default" = all terms, weight 1 each,
// Q_gap included,
// Q_open 0 (no tie-break towards short grasps on tips); "thesis" = the
// thesis's literal ranking (5.2.7 step 4: alpha, beta, gamma normalised, equal
// weights: w_alpha = w_beta = w_gamma = 1, every other term 0); "mechanics" =
// the default weights here (the cheap bound), then its best K candidates
// reordered by simulated robust success one level up
// (evaluation/robust_ranking.hpp: core/grasp does not see the simulator);
// "custom" = the quality_weight_* parameters.
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/enum_table.hpp"
#include "perception/object_description.hpp"

namespace gw {

enum class QualityPreset { Default, Thesis, Custom, Mechanics };
inline constexpr auto kQualityPresetTable =
    makeEnumTable<QualityPreset>("quality_preset", {{QualityPreset::Default, "default"},
                                                    {QualityPreset::Thesis, "thesis"},
                                                    {QualityPreset::Custom, "custom"},
                                                    {QualityPreset::Mechanics, "mechanics"}});
constexpr const auto& enumTable(QualityPreset) { return kQualityPresetTable; }

struct QualityWeights {
  double alpha = 1, beta = 1, gamma = 1, opening = 1;
  double torque = 1, jaw = 1, range = 1, ends = 1;
  double gap = 1;
};
/// The weights of a preset (Custom: the argument returned unchanged).
QualityWeights presetWeights(QualityPreset p, const QualityWeights& custom = {});

/// Per-object data of the new terms, computed once per object.
struct QualityFrame {
  cv::Point2d centroid_px;
  double gyration_radius_px = 1;
  double inv_sqrt_area = 1;                          ///< 1 / sqrt(area), 1/px
  cv::Point2d major_axis{1, 0};                      ///< unit e_min
  double major_lo_px = -1, major_hi_px = 1;          ///< extent of the external contour along e_min, from c
  std::shared_ptr<const struct GapIndex> gap_index;  ///< Q_gap's index of the object's contours
};
QualityFrame qualityFrame(const ObjectDescription& obj);

/// Every term of a candidate (what the grasp table and the JSON show).
struct QualityTerms {
  double alpha = 0, beta = 0, gamma = 0, opening = 0;
  double torque = 0, jaw = 0, range = 0, ends = 0;
  double gap = 0;
  double total(const QualityWeights& w) const {
    return w.alpha * alpha + w.beta * beta + w.gamma * gamma + w.opening * opening + w.torque * torque +
           w.jaw * jaw + w.range * range + w.ends * ends + w.gap * gap;
  }
};

/// The four new terms of contacts p1, p2 (formulas above).
void gripperTerms(cv::Point2d p1, cv::Point2d p2, double fit1_px, double fit2_px, const QualityFrame& f,
                  double finger_width_px, double clearance_px, double max_opening_px, QualityTerms& t);

/// Q_gap (formula above): the share (0-1) of the open segment p1 p2 inside the
/// object (even-odd over `contours`, holes included) when !squeezing, outside
/// it when squeezing. O(contour points x (crossings + 1)).
/// The reference implementation, over every contour edge.
double gapFraction(cv::Point2d p1, cv::Point2d p2, const std::vector<Contour>& contours, bool squeezing);

/// The contours' edges in runs of kGapChunk with their bounding boxes: the crossing and
/// inside tests skip the runs a segment or a ray cannot meet. Points to `contours`.
struct GapIndex {
  static constexpr int kGapChunk = 32;
  struct Chunk {
    int contour = 0, first = 0, last = 0;  ///< edges (i - 1, i) for i in [first, last)
    double u_lo = 0, u_hi = 0, v_lo = 0, v_hi = 0;
  };
  const std::vector<Contour>* contours = nullptr;
  std::vector<Chunk> chunks;
};
GapIndex gapIndex(const std::vector<Contour>& contours);
/// Same value as the reference (tests/grasp/quality_test.cpp compares them), usually in
/// O(contour points / kGapChunk) instead of O(contour points).
double gapFraction(cv::Point2d p1, cv::Point2d p2, const GapIndex& index, bool squeezing);

/// Q_jaw's fit_i for every point of a contour from its curvature angles (deg):
/// (2 min(left, right) + 1) spacing_px, left/right = consecutive points with
/// alpha >= alpha_deg on each side (the run may wrap around the contour start).
std::vector<double> flatRunFits(const std::vector<double>& curvature_deg, double alpha_deg,
                                double spacing_px);

/// flatRunFits' values at the `count` consecutive points from index `first` (wrapping),
/// every one of them flat (alpha >= alpha_deg), into out[0, count): the run's ends are
/// found by walking out from the two ends, so the cost is the run's length, not the
/// contour's (the search needs the fits of its grasp regions' points only).
void flatRunFitsOfRun(const std::vector<double>& curvature_deg, double alpha_deg, double spacing_px,
                      int first, int count, double* out);
/// The number of consecutive flat points just before index i (step -1) or after it (+1),
/// wrapping; n (the contour's size) when every point is flat.
int flatPointsBeside(const std::vector<double>& curvature_deg, double alpha_deg, int i, int step);
/// flatRunFitsOfRun from the flat points `before` the stretch's first and `after` its last
/// point (flatPointsBeside), for a contour of n points.
void flatRunFitsFromCounts(int n, int before, int after, int count, double spacing_px, double* out);

}  // namespace gw
