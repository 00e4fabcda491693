#pragma once
// Discrete curvature functions of a closed contour (thesis 5.2.7, step 1,
// eq. 5.2, thesis 5.2.7). Every function here returns an ANGLE in degrees in
// [0, 180] where 180 means "flat" (a straight line) and small values mean a
// sharp corner, so the same curvature threshold alpha_deg (default 160) applies
// to all of them. The contour is closed: indices wrap around.
//
// Neighbourhood: the thesis takes a neighbourhood of the size of the projected
// finger width (2k in fig. 5.2). With a mean point spacing s px,
//   k = max(1, round(finger_width_px / (2 s)))          (kFromFingerWidth)
// so that the k points before and the k points after p_i together span about
// one finger width along the contour.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/enum_table.hpp"

namespace gw {

enum class CurvatureFunction {
  KTorsion,   ///< eq. 5.2: angle between p_i->p_a and p_i->p_b, p_a / p_b = mean of the k points before /
              ///< after
  KCosine,    ///< angle between p_i->p_{i-k} and p_i->p_{i+k} (acos of the k-cosine of Rosenfeld-Johnston)
  KCurvature  ///< 180 - |mean direction of the k segments after p_i - mean direction of the k segments
              ///< before|
};

/// "k_torsion", "k_cosine", "k_curvature" (the values of parameter curvature_function).
inline constexpr auto kCurvatureFunctionTable =
    makeEnumTable<CurvatureFunction>("curvature_function", {{CurvatureFunction::KTorsion, "k_torsion"},
                                                            {CurvatureFunction::KCosine, "k_cosine"},
                                                            {CurvatureFunction::KCurvature, "k_curvature"}});
constexpr const auto& enumTable(CurvatureFunction) { return kCurvatureFunctionTable; }
inline const char* name(CurvatureFunction f) { return enumName(f); }
/// Inverse of name(); throws ParameterError for an unknown name.
inline CurvatureFunction curvatureFunctionFromName(const std::string& s) {
  return parseEnum<CurvatureFunction>(s);
}

/// Mean distance between consecutive points of the closed contour (px); 0 if fewer than 2 points.
double meanPointSpacing(const std::vector<cv::Point2d>& points);
/// k = max(1, round(finger_width_px / (2 * spacing_px))), and at most (n-1)/2 for n points.
int kFromFingerWidth(double finger_width_px, double spacing_px, std::size_t n_points);

/// Curvature angle (deg, 180 = flat) at point i of the closed contour, O(k).
/// Returns 180 for contours with fewer than 3 points.
double curvatureAt(const std::vector<cv::Point2d>& points, int i, int k, CurvatureFunction f);
/// The whole function, index-aligned with `points`, O(n) for KTorsion (prefix sums), O(n k) otherwise.
std::vector<double> curvatureFunction(const std::vector<cv::Point2d>& points, int k, CurvatureFunction f);

/// Sign of the turn at each point, from the same neighbourhood means as
/// k-torsion: +1 where the contour turns right on screen (convex under the
/// orientation convention: cross(p_i - p_a, p_b - p_i) > 0), -1 where it turns
/// left (concave), 0 when straight. O(n).
std::vector<int> turnSigns(const std::vector<cv::Point2d>& points, int k);
/// Ratio between the sum of (180 - alpha_i) over a run of points of an arc and
/// the arc's real turning angle, for points `spacing` apart: (2k+1)/3 for
/// k-torsion, k for k-cosine and k-curvature (small-angle approximation). Used
/// to express a region's accumulated curvature as its turning angle.
double bendingGain(CurvatureFunction f, int k);

/// Everything the grasp search needs from one contour, in one O(n) pass
/// sharing the prefix sums: curvature (as curvatureFunction), outward normals
/// (as normals) and turn signs (as turnSigns). Null outputs are skipped.
void contourGeometry(const std::vector<cv::Point2d>& points, int k, CurvatureFunction f,
                     std::vector<double>* curvature_deg, std::vector<cv::Point2d>* normals_out,
                     std::vector<int>* signs);

/// |angle| in degrees between two vectors from their dot product c and cross
/// product s (= atan2(|s|, c)), by a polynomial arctangent (|error| < 1e-3 deg).
/// All curvature functions use it; 0 when both are 0.
double angleFromDotCross(double c, double s);

/// Outward unit normal at point i estimated over the same neighbourhood:
/// t = p_b - p_a (means of the k points after / before), n = (t.y, -t.x)/|t|
/// (object on the right of travel, see object_description.hpp). Falls back to
/// the neighbouring points if the chord is degenerate; (0,0) if all coincide.
cv::Point2d normalAt(const std::vector<cv::Point2d>& points, int i, int k);
/// Normals for every point, O(n).
std::vector<cv::Point2d> normals(const std::vector<cv::Point2d>& points, int k);

}  // namespace gw
