#include "perception/object_mask.hpp"

#include <opencv2/imgproc.hpp>

namespace gw {

cv::Mat1b objectMask(const ObjectDescription& object, cv::Size size) {
  cv::Mat1b m = cv::Mat1b::zeros(size);
  if (object.empty()) return m;
  std::vector<std::vector<cv::Point>> polys;
  for (const Contour& c : object.contours) {
    polys.emplace_back();
    for (const cv::Point2d& p : c.points) polys.back().emplace_back(cvRound(p.x), cvRound(p.y));
  }
  cv::fillPoly(m, polys, cv::Scalar(255));  // even-odd: holes stay empty
  return m;
}

}  // namespace gw
