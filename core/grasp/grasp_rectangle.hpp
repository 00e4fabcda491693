#pragma once
// The gripper rectangle of a grasp: what a real parallel-jaw gripper puts
// around the two contact points, and what Jacquard/Cornell-style metrics score.
//
// Frame: image pixels, u right, v down. For contacts p1, p2:
//   center     = (p1 + p2) / 2                                   (px)
//   angle_deg  = atan2(p2.v - p1.v, p2.u - p1.u)  in (-180, 180]  (deg, from +u towards +v,
//                i.e. clockwise on screen; the closing direction of the jaws)
//   opening_px = clamp(|p1 p2| + 2 clearance_px, min_opening_px, max_opening_px)
//                (pre-grasp opening: the jaws open wider than the contacts by a clearance
//                each side, within the gripper's range)
//   jaw_px     = finger_width_px (the jaw size across the closing direction)
#include <opencv2/core.hpp>

namespace gw {

struct GraspRectangle {
  cv::Point2d center_px;
  double angle_deg = 0;
  double opening_px = 0;
  double jaw_px = 0;

  /// The rectangle as an OpenCV RotatedRect: width = opening_px along angle_deg,
  /// height = `across_px` (default jaw_px when negative).
  cv::RotatedRect rotated(double across_px = -1) const;
};

/// The rectangle of contacts p1, p2 (formulas above).
GraspRectangle graspRectangle(cv::Point2d p1, cv::Point2d p2, double clearance_px, double finger_width_px,
                              double min_opening_px, double max_opening_px);

}  // namespace gw
