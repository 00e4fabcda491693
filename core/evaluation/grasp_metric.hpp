#pragma once
// The rectangle metric of grasp detection (Jiang et al., 2011, used by the
// Jacquard paper and GG-CNN's evaluation): a predicted grasp rectangle is a
// success when, for at least one ground-truth rectangle,
//   angleDifferenceDeg(pred, truth) < max_angle_deg (30)   and
//   rectangleIoU(pred, truth)       > min_iou (0.25).
// Jacquard convention: a prediction is scored as a rectangle of length
// opening_px and width opening_px / 2 (predicted_width_ratio), a ground truth
// as opening_px x jaw_px. Frames: image px, angles deg from +u towards +v.
#include <vector>

#include "grasp/grasp_rectangle.hpp"

namespace gw {

/// |a - b| modulo 180 deg, in [0, 90] (a grasp and its 180-deg turn are the same grasp).
double angleDifferenceDeg(double a_deg, double b_deg);

/// Intersection over union of two rotated rectangles (cv::rotatedRectangleIntersection;
/// 0 when either is empty).
double rectangleIoU(const cv::RotatedRect& a, const cv::RotatedRect& b);

struct GraspMetricParams {
  double max_angle_deg = 30;
  double min_iou = 0.25;
  double predicted_width_ratio = 0.5;  ///< predicted rectangle width = ratio * opening_px
};

/// Outcome of one predicted rectangle against all ground truths.
struct GraspMatch {
  bool success = false;
  int truth = -1;               ///< index of the matching ground truth (or of the best IoU when no match)
  double iou = 0;               ///< IoU with that ground truth
  double angle_error_deg = 90;  ///< angle difference with that ground truth
};

/// Scores `pred` against `truths` (best matching truth: highest IoU among the
/// angle-compatible ones; when none matches, the highest IoU overall).
GraspMatch matchGrasp(const GraspRectangle& pred, const std::vector<GraspRectangle>& truths,
                      const GraspMetricParams& params = {});

}  // namespace gw
