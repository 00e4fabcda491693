#pragma once
// Errors of a polygonal approximation of a closed contour (thesis 4.3.2).
//
// A polygon is given by its vertices: increasing indices v_0 < ... < v_{n_d-1}
// into the contour's N points (a subset of the contour, the "1" bits of the
// GA's individual). Contour point p_i lies on the arc between two consecutive
// vertices a, b (cyclically); its error e_i is its distance to the line
// through p_a and p_b (the perpendicular distance used by the polygonal-
// approximation literature's ISE; vertices have e_i = 0; when p_a = p_b, the
// distance to p_a). Then
//   E2   = sum_i e_i^2                     (px^2, integral square error)
//   Einf = max_i e_i                       (px, maximum error)
//   Eo   = n_d / N            if E2 = 0    (optimisation error, [94])
//        = E2 * n_d / N^2     otherwise
// A polygon needs n_d >= 2 vertices; n_d = 1 gives the distances to that point.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/enum_table.hpp"

namespace gw {

enum class PolygonErrorFunction { E2, EInf, Eo };
inline constexpr auto kPolygonErrorFunctionTable =
    makeEnumTable<PolygonErrorFunction>("ga_error", {{PolygonErrorFunction::Eo, "eo"},
                                                     {PolygonErrorFunction::E2, "e2"},
                                                     {PolygonErrorFunction::EInf, "einf"}});
constexpr const auto& enumTable(PolygonErrorFunction) { return kPolygonErrorFunctionTable; }
const char* name(PolygonErrorFunction f);                                 ///< "e2", "einf", "eo"
PolygonErrorFunction polygonErrorFunctionFromName(const std::string& s);  ///< throws ParameterError

struct PolygonErrors {
  int n_d = 0;         ///< number of vertices
  int n_points = 0;    ///< N
  double e2_px2 = 0;   ///< E2
  double einf_px = 0;  ///< Einf
  double eo = 0;       ///< Eo (px^2 / point when E2 > 0)
  double value(PolygonErrorFunction f) const;
};

/// O(1) squared-error sums of chords of a closed contour, from prefix sums of
/// x, y, x^2, y^2, xy (coordinates centred on the mean for precision).
class ChordCost {
 public:
  explicit ChordCost(const std::vector<cv::Point2d>& points);
  int size() const { return n_; }
  /// Sum of e_i^2 over the points strictly between a and b going forward
  /// (b may be <= a: the arc wraps; a == b means the whole contour but a).
  double e2(int a, int b) const;

 private:
  struct Sums {
    double x = 0, y = 0, xx = 0, yy = 0, xy = 0;
  };
  Sums range(int from, int count) const;  ///< sums over points from, from+1, ... (count of them, cyclic)
  int n_ = 0;
  std::vector<cv::Point2d> p_;  ///< centred points
  std::vector<Sums> prefix_;    ///< over the doubled sequence, size 2n+1
};

/// Axis-aligned bounding box of the points (px); empty rect for no points.
cv::Rect2d boundingBox(const std::vector<cv::Point2d>& points);

/// E2, Einf and Eo of the polygon with `vertices` (increasing indices) on `points`.
/// Throws std::invalid_argument for an empty vertex list or an index out of range.
PolygonErrors polygonErrors(const std::vector<cv::Point2d>& points, const std::vector<int>& vertices);
/// Same, with the E2 sums taken from `cost` (faster inside the GA); Einf is O(N).
PolygonErrors polygonErrors(const std::vector<cv::Point2d>& points, const ChordCost& cost,
                            const std::vector<int>& vertices, bool with_einf = true);

}  // namespace gw
