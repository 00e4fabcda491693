#include "evaluation/grasp_metric.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace gw {

double angleDifferenceDeg(double a_deg, double b_deg) {
  double d = std::fmod(std::abs(a_deg - b_deg), 180.0);
  return d > 90.0 ? 180.0 - d : d;
}

double rectangleIoU(const cv::RotatedRect& a, const cv::RotatedRect& b) {
  const double area_a = static_cast<double>(a.size.area()), area_b = static_cast<double>(b.size.area());
  if (!(area_a > 0) || !(area_b > 0)) return 0.0;
  std::vector<cv::Point2f> poly;
  double inter = 0;
  try {
    if (cv::rotatedRectangleIntersection(a, b, poly) != cv::INTERSECT_NONE && poly.size() >= 3) {
      std::vector<cv::Point2f> hull;
      cv::convexHull(poly, hull);
      inter = cv::contourArea(hull);
    }
  } catch (const cv::Exception&) {
    inter = 0;  // degenerate configuration
  }
  const double uni = area_a + area_b - inter;
  return uni > 0 ? std::clamp(inter / uni, 0.0, 1.0) : 0.0;
}

GraspMatch matchGrasp(const GraspRectangle& pred, const std::vector<GraspRectangle>& truths,
                      const GraspMetricParams& p) {
  GraspMatch best;
  const cv::RotatedRect pr = pred.rotated(pred.opening_px * p.predicted_width_ratio);
  double best_any = -1;
  GraspMatch any;
  for (std::size_t i = 0; i < truths.size(); ++i) {
    const double iou = rectangleIoU(pr, truths[i].rotated());
    const double da = angleDifferenceDeg(pred.angle_deg, truths[i].angle_deg);
    if (da < p.max_angle_deg && iou > p.min_iou && (!best.success || iou > best.iou))
      best = {true, static_cast<int>(i), iou, da};
    if (iou > best_any) best_any = iou, any = {false, static_cast<int>(i), iou, da};
  }
  return best.success ? best : any;
}

}  // namespace gw
