#pragma once
// The jaws' strip (execution.hpp): the frame of a grasp and the material of the
// object inside the box a pair of jaws sweeps.
//
// Local frame of a grasp: t = (p - c).d along the closing direction, s = (p - c).e
// across it (e = d rotated +90 deg, from +u towards +v). The strip is |s| <=
// half_width; the box is the strip between t_lo and t_hi.
#include <opencv2/core.hpp>
#include <vector>

namespace gw {

struct JawFrame {
  cv::Point2d center_px, d{1, 0}, e{0, 1};
  double half_width_px = 0;
  cv::Point2d toLocal(cv::Point2d p) const { return {(p - center_px).dot(d), (p - center_px).dot(e)}; }
  cv::Point2d toWorld(cv::Point2d l) const { return center_px + l.x * d + l.y * e; }
  cv::Point2d dirToWorld(cv::Point2d v) const { return v.x * d + v.y * e; }
};
JawFrame jawFrame(cv::Point2d center_px, double angle_deg, double jaw_width_px);

/// A point of the material's boundary in the box, local frame.
struct StripPoint {
  cv::Point2d local;
  cv::Point2d normal;  ///< outward unit normal of the edge it lies on (local frame)
  bool vertex = true;  ///< a contour vertex inside the strip; false: on its side (a pad end touches it)
};

struct StripExtent {
  bool any = false;                             ///< some material boundary lies in the box
  double t_min = 0, t_max = 0;                  ///< its extent along d
  bool crosses_lo = false, crosses_hi = false;  ///< an edge in the strip crosses t_lo / t_hi
  std::vector<StripPoint> at_min, at_max;       ///< points within `tol` of t_min / t_max (when collected)
};

/// +1 for a contour whose outward normal is (t.y, -t.x) (t = p[i+1] - p[i]), -1
/// otherwise, from its signed area and its nesting depth (even-odd material).
std::vector<double> outwardSigns(const std::vector<std::vector<cv::Point2d>>& contours);

/// The extent of the contours' edges clipped to the box (Liang-Barsky), local frame.
StripExtent stripExtentLocal(const std::vector<std::vector<cv::Point2d>>& local,
                             const std::vector<double>& signs, double half_width, double t_lo, double t_hi,
                             double tol, bool collect);
/// Same for world contours in `frame`.
StripExtent stripExtent(const std::vector<std::vector<cv::Point2d>>& contours, const JawFrame& frame,
                        double t_lo, double t_hi, double tol = 0, bool collect = false);
/// Whether the jaw segment {t = t0, |s| <= half_width} meets the material (local frame).
bool jawOnMaterial(const std::vector<std::vector<cv::Point2d>>& local, double t0, double half_width);

}  // namespace gw
