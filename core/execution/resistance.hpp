#pragma once
// Resistance of a grasp: the 2D Ferrari-Canny epsilon (Ferrari & Canny 1992)
// with linearised friction cones.
//
// Each contact i (point p_i, outward normal n_i, tangent t_i = (-n_i.y, n_i.x))
// gives two primitive forces, the edges of its friction cone with unit normal
// component: f_i+- = -n_i +- mu t_i. Each force gives the planar wrench
//   w = (f_x, f_y, ((p_i - c) x f) / L)
// with c the object's centroid and L the characteristic length (the largest
// distance from c to the contour), so that w is dimensionless and epsilon does
// not depend on the image scale. epsilon is the radius of the largest ball
// centred at the origin inside the convex hull of the wrenches (the weakest
// external wrench the contacts resist with a unit sum of normal forces);
// 0 when the origin is not strictly inside (no force closure).
// Known answer: two antipodal contacts on a disc, epsilon = mu / sqrt(mu^2 + 2).
#include <opencv2/core.hpp>
#include <vector>

#include "execution/execution.hpp"

namespace gw {

/// Epsilon of `contacts` (formula above); 0 for fewer than 2 contacts, mu <= 0
/// with fewer than 3 non-collinear wrenches, or any non-finite input.
double resistanceEpsilon(const std::vector<ExecutionContact>& contacts, double mu, cv::Point2d centroid_px,
                         double characteristic_length_px);

/// L of the formula: max distance (px) from `centroid_px` to the contour points; >= 1e-9.
double characteristicLength(const ExecutionObject& obj, cv::Point2d centroid_px);
/// Area centroid (px) of the material (even-odd over the contours); the mean
/// of the points when the area is ~0.
cv::Point2d materialCentroid(const ExecutionObject& obj);

}  // namespace gw
