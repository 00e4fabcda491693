#pragma once
// Which right-image grasp point is the stereo correspondent of which left one.
//
// The external tracking (thesis 5.4) translates the left grasp onto the right object;
// on a shape with a 180 deg symmetry (a rectangle: second-order moments without skew)
// it can return the two points swapped, p1 of the left image paired with p2 of the
// right one. Triangulation (eq. 4.6-4.8) and the control law (eq. 6.26-6.29) then pair
// points of different 3D locations. The head of thesis 4.1.1 has parallel optical axes,
// so a correct pair lies on one image row and the two grasp points of a planar object
// parallel to the images have the same disparity. Pairing cost, pixels:
//   E = |y^l_1 - y^r_1| fy^r + |y^l_2 - y^r_2| fy^r + |d_1 - d_2|,   d_i = disparity_px of pair i
// (normalized y, eq. 6.3-6.4). The swapped pairing is chosen when its cost is lower.
#include <array>

#include <opencv2/core.hpp>

#include "camera/camera_model.hpp"
#include "perception/object_description.hpp"

namespace gw {

/// E above for pairing left[i] with right[i] (i = 0, 1), pixels. Infinite when a point is not finite.
double stereoPairingCost(const StereoCalibration& calib, const std::array<cv::Point2d, 2>& left_px,
                         const std::array<cv::Point2d, 2>& right_px);

/// True when right[1], right[0] pairs the left points better than right[0], right[1].
bool rightGraspSwapped(const StereoCalibration& calib, const std::array<cv::Point2d, 2>& left_px,
                       const std::array<cv::Point2d, 2>& right_px);

/// The stereo correspondents of the left grasp points on the right object's contour.
/// A contour point seen at left row y^l (normalized) appears in the right image on the
/// epipolar line of the parallel head, the row v^r = v0^r + fy^r y^l. The external
/// tracking places the right points by translating the left grasp (moments, homography)
/// and is only accurate to a few pixels ALONG the contour; along a steep edge that error
/// is a vertical disparity no robot motion can remove (the loop then stalls short of the
/// target). Each right point moves to the intersection of that row with the right
/// contours nearest to it, when that one is at most max(1.5 px, 0.1 |p1 - p2|) away
/// and the contour there runs at 45 deg or more to the rows (a row almost along the
/// contour, or no intersection, leaves the point as it was).
/// Returns how many points moved (0..2); `right_px` is updated in place.
int snapToEpipolarRows(const StereoCalibration& calib, const std::array<cv::Point2d, 2>& left_px,
                       const ObjectDescription& right_obj, std::array<cv::Point2d, 2>& right_px);

}  // namespace gw
