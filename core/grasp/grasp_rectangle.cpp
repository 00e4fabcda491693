#include "grasp/grasp_rectangle.hpp"

#include <algorithm>
#include <cmath>

namespace gw {

cv::RotatedRect GraspRectangle::rotated(double across_px) const {
  const double h = across_px < 0 ? jaw_px : across_px;
  return cv::RotatedRect(cv::Point2f(static_cast<float>(center_px.x), static_cast<float>(center_px.y)),
                         cv::Size2f(static_cast<float>(opening_px), static_cast<float>(h)),
                         static_cast<float>(angle_deg));
}

GraspRectangle graspRectangle(cv::Point2d p1, cv::Point2d p2, double clearance_px, double finger_width_px,
                              double min_opening_px, double max_opening_px) {
  GraspRectangle r;
  r.center_px = (p1 + p2) * 0.5;
  const cv::Point2d d = p2 - p1;
  r.angle_deg = std::atan2(d.y, d.x) * 180.0 / CV_PI;
  const double open = std::hypot(d.x, d.y) + 2.0 * clearance_px;
  r.opening_px = std::clamp(open, min_opening_px, std::max(min_opening_px, max_opening_px));
  r.jaw_px = finger_width_px;
  return r;
}

}  // namespace gw
