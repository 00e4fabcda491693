#pragma once
// Geometric operations on closed contours, shared by perception and grasp code.
//
// Image coordinates: u right, v DOWN, px (see object_description.hpp). A
// contour is a closed polygon p[0..n-1] (p[n] == p[0] implied). Orientation
// convention: the object lies on the RIGHT of the direction of travel on
// screen, so external contours run clockwise on screen and holes
// counter-clockwise; then signedAreaScreen() > 0 for external contours and
// < 0 for holes, and the outward normal is n = (t.v, -t.u)/|t|.
#include <opencv2/core.hpp>
#include <vector>

#include "perception/object_description.hpp"

namespace gw {

/// Shoelace area in screen coordinates: A = 1/2 sum_i (u_i v_{i+1} - u_{i+1} v_i), px^2.
/// Positive for a contour running clockwise on screen (v down), i.e. for an
/// external contour under the convention; negative for a hole.
double signedAreaScreen(const std::vector<cv::Point2d>& contour);
double signedAreaScreen(const std::vector<cv::Point>& contour);

/// Unit outward normal of the edge from p[i] to p[i+1 mod n] under the
/// convention: n = (t.v, -t.u)/|t| with t = p[i+1] - p[i]. Points out of the
/// object into free space (for holes: into the hole). (0,0) for a zero-length edge.
cv::Point2d outwardNormal(const std::vector<cv::Point2d>& contour, std::size_t i);
/// Unit outward normal at vertex i: normalized sum of the normals of the edges
/// (i-1, i) and (i, i+1) (the central-difference tangent rotated); (0,0) if degenerate.
cv::Point2d vertexOutwardNormal(const std::vector<cv::Point2d>& contour, std::size_t i);

/// Gaussian smoothing of a closed contour by circular convolution of u and v
/// with a normalized Gaussian of standard deviation sigma_px (in contour
/// points, i.e. ~px for 8-connected contours), kernel radius ceil(3 sigma).
/// sigma_px <= 0 copies. O(n * kernel).
void smoothClosedContour(const std::vector<cv::Point2d>& in, double sigma_px, std::vector<cv::Point2d>& out);

/// m-sampling (thesis 4.2.2): indices 0, m, 2m, ... < n. m >= 1.
std::vector<int> mSampleIndices(std::size_t n, int m);

/// Moments up to order 2 of the region bounded by `contours` (external
/// contour(s) positive, holes negative under the orientation convention, so
/// holes are subtracted), by Green's theorem on each polygon (exact for
/// polygons):
///   m00 = 1/2 sum c_i,  m10 = 1/6 sum (u_i+u_{i+1}) c_i,  m01 = 1/6 sum (v_i+v_{i+1}) c_i,
///   m20 = 1/12 sum (u_i^2+u_i u_{i+1}+u_{i+1}^2) c_i,  m02 likewise in v,
///   m11 = 1/24 sum (u_i v_{i+1} + 2 u_i v_i + 2 u_{i+1} v_{i+1} + u_{i+1} v_i) c_i,
/// with c_i = u_i v_{i+1} - u_{i+1} v_i; central moments mu_pq about the centroid;
/// theta_min = 1/2 atan2(2 mu11, mu20 - mu02) (from +u towards +v, the
/// minimum-inertia axis; thesis 5.2.5), inertia_min/max = eigenvalues
/// of [[mu20, mu11], [mu11, mu02]].
///
/// boundary_offset_px: each polygon is first offset outward (away from the
/// object) by this distance, with mitred corners and square caps at reversals.
/// Contour points lie on the centres of the boundary pixels, so an offset of
/// 0.5 px gives the pixel-edge boundary, whose moments match those of the
/// filled pixel mask (cv::moments of the mask) instead of underestimating the
/// area by about half the perimeter. Contours of 1 or 2 points are handled.
ShapeMoments polygonMoments(const std::vector<Contour>& contours, double boundary_offset_px = 0.5);
ShapeMoments polygonMoments(const std::vector<std::vector<cv::Point2d>>& polygons,
                            double boundary_offset_px = 0.5);

/// Same moments for raw 8-connected pixel borders (cv::findContours with
/// CHAIN_APPROX_NONE), in any orientation: each border is traversed so that it
/// follows the convention (external[i]: external contour, else a hole).
/// Exact for the pixel-edge outline with offset 0.5 (= cv::moments of the
/// filled mask up to the 1/12 px^2 per pixel of mu20/mu02), and sqrt-free.
ShapeMoments pixelBorderMoments(const std::vector<const std::vector<cv::Point>*>& borders,
                                const std::vector<bool>& external, double boundary_offset_px = 0.5);

/// Offsets a closed polygon outward (see polygonMoments) into `out`.
void offsetOutward(const std::vector<cv::Point2d>& in, double offset_px, std::vector<cv::Point2d>& out);

}  // namespace gw
