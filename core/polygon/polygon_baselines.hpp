#pragma once
// Baselines for the GA's polygonal approximations (thesis 4.3.3 compares with
// "well-known curve segmentation methods"), with the same vertex encoding and
// errors (polygon_error.hpp):
//  - the optimal polygon: minimum E2 over all closed polygons with exactly M
//    vertices taken from the contour, by dynamic programming
//      D_m(t) = min_{t' < t} D_{m-1}(t') + E2(chord t' -> t)
//    for every start vertex s (O(M N^3) with O(1) chord costs). For N above
//    `exact_limit` only the start vertices of a first pass (s = 0) and their
//    neighbours are tried, and the result says exact = false.
//  - Douglas-Peucker (Ramer [158]): cv::approxPolyDP on the closed contour with
//    tolerance epsilon px; the chosen points mapped back to contour indices.
#include <opencv2/core.hpp>
#include <vector>

#include "polygon/polygon_ga.hpp"

namespace gw {

struct OptimalPolygonOptions {
  int exact_limit = 400;  ///< contours up to this many points: every start vertex
  int max_starts = 0;  ///< > 0: above exact_limit, at most this many of the candidate starts (evenly spread)
};

/// Minimum-E2 polygon with `n_vertices` vertices (3 <= n_vertices <= N, else
/// std::invalid_argument). `exact` (optional) tells whether every start was tried.
PolygonApprox optimalPolygon(const std::vector<cv::Point2d>& points, int n_vertices,
                             const OptimalPolygonOptions& options = {}, bool* exact = nullptr);
/// The optimal polygon with the fewest vertices whose E2 <= max_e2_px2
/// (binary search over M; E2 of the optimum does not increase with M).
PolygonApprox optimalPolygonForError(const std::vector<cv::Point2d>& points, double max_e2_px2,
                                     const OptimalPolygonOptions& options = {});

/// Douglas-Peucker with tolerance epsilon_px (> 0).
PolygonApprox douglasPeucker(const std::vector<cv::Point2d>& points, double epsilon_px);
/// Douglas-Peucker with the tolerance found by bisection whose vertex count is
/// the largest <= n_vertices (the count is not always reachable exactly).
PolygonApprox douglasPeuckerVertices(const std::vector<cv::Point2d>& points, int n_vertices);

}  // namespace gw
