#include "evaluation/evaluation_drawing.hpp"

#include <opencv2/imgproc.hpp>

#include "grasp/grasp_drawing.hpp"

namespace gw {

void drawGraspRectangle(cv::Mat& canvas, const GraspRectangle& r, double across_px, const cv::Scalar& colour,
                        int thickness) {
  cv::Point2f c[4];
  r.rotated(across_px).points(c);
  std::vector<cv::Point> poly;
  for (const cv::Point2f& p : c) poly.emplace_back(cvRound(p.x), cvRound(p.y));
  cv::polylines(canvas, poly, true, colour, thickness, cv::LINE_AA);
  // The jaws: the two sides across the closing direction (corners 0-1 and 2-3 of RotatedRect::points).
  cv::line(canvas, poly[0], poly[1], colour, thickness + 1, cv::LINE_AA);
  cv::line(canvas, poly[2], poly[3], colour, thickness + 1, cv::LINE_AA);
}

cv::Mat evaluationOverlay(const cv::Mat& image, const ViewEvaluation& row, const cv::Mat1b& mask,
                          const GraspMetricParams& metric) {
  cv::Mat canvas = toBgrCanvas(image);
  if (!mask.empty()) {
    std::vector<std::vector<cv::Point>> outline;
    cv::findContours(mask.clone(), outline, cv::RETR_LIST, cv::CHAIN_APPROX_SIMPLE);
    cv::drawContours(canvas, outline, -1, cv::Scalar(255, 128, 0), 1, cv::LINE_AA);
  }
  for (const GraspRectangle& t : row.truths)
    drawGraspRectangle(canvas, t, t.jaw_px, cv::Scalar(0, 200, 0), 1);
  for (std::size_t i = 1; i < row.top.size(); ++i)
    drawGraspRectangle(canvas, row.top[i], row.top[i].opening_px * metric.predicted_width_ratio,
                       cv::Scalar(0, 165, 255), 1);
  if (!row.top.empty())
    drawGraspRectangle(canvas, row.top[0], row.top[0].opening_px * metric.predicted_width_ratio,
                       cv::Scalar(0, 0, 255), 2);
  return canvas;
}

}  // namespace gw
