#include "target/stereo_pairing.hpp"

#include <cmath>
#include <limits>

namespace gw {

double stereoPairingCost(const StereoCalibration& calib, const std::array<cv::Point2d, 2>& left_px,
                         const std::array<cv::Point2d, 2>& right_px) {
  double cost = 0;
  std::array<double, 2> disparity_px{};
  for (int i = 0; i < 2; ++i) {
    const cv::Point2d& l = left_px[i];
    const cv::Point2d& r = right_px[i];
    if (!std::isfinite(l.x) || !std::isfinite(l.y) || !std::isfinite(r.x) || !std::isfinite(r.y))
      return std::numeric_limits<double>::infinity();
    const double yl = calib.left.normalized(l).y, yr = calib.right.normalized(r).y;
    cost += std::abs(yl - yr) * calib.right.fy_px();
    disparity_px[i] = (l.x - calib.left.u0_px) - (r.x - calib.right.u0_px);
  }
  return cost + std::abs(disparity_px[0] - disparity_px[1]);
}

bool rightGraspSwapped(const StereoCalibration& calib, const std::array<cv::Point2d, 2>& left_px,
                       const std::array<cv::Point2d, 2>& right_px) {
  return stereoPairingCost(calib, left_px, {right_px[1], right_px[0]}) <
         stereoPairingCost(calib, left_px, right_px);
}

}  // namespace gw
