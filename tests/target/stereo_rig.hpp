#pragma once
// The synthetic stereo rig shared by the target tests: an ideal 640x480 pair
// (f = 800 px, baseline 0.12 m, no vergence), projection of left-frame points
// into either camera, a landmark segment and a rectangle object as both cameras see them.
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "target/target_generator.hpp"

namespace gw::test {

/// The ideal symmetric rig: 640x480, f = 800 px, baseline 0.12 m, vergence 0.
StereoCalibration idealRig();
/// P_l (metres, left camera frame) projected into camera `cam` (0 left, 1 right), in px.
cv::Point2d projectInto(const StereoCalibration& c, int cam, const Eigen::Vector3d& P_l);
/// A landmark whose 3D segment (left frame) runs from A to B at depth A.z(), bottom border.
LandmarkSegment landmarkOf(const StereoCalibration& c, const Eigen::Vector3d& A, const Eigen::Vector3d& B);
/// A w x h metre rectangle centred at C (left frame, plane Z = C.z) as camera `cam` sees it:
/// one external contour of 200 points, 50 per side.
ObjectDescription rectObject(const StereoCalibration& c, int cam, const Eigen::Vector3d& C, double w,
                             double h);

}  // namespace gw::test
