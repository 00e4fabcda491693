#include "target/stereo_pairing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "tracking/contour_geometry.hpp"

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

namespace {
/// The contour at `loc` runs at >= 45 deg to the image rows (over +-kHalf points), so a
/// row fixes the position along it at least as well as the row itself is known.
bool steepAt(const ObjectDescription& obj, const LocationCoord& loc) {
  constexpr int kHalf = 3;
  const auto& pts = obj.contours[static_cast<std::size_t>(loc.contour)].points;
  const int n = static_cast<int>(pts.size());
  if (n < 2 * kHalf + 1) return false;
  const cv::Point2d t = pts[static_cast<std::size_t>((loc.point + kHalf) % n)] -
                        pts[static_cast<std::size_t>((loc.point - kHalf + n) % n)];
  return std::abs(t.y) >= std::abs(t.x) && std::abs(t.y) > 0;
}
}  // namespace

int snapToEpipolarRows(const StereoCalibration& calib, const std::array<cv::Point2d, 2>& left_px,
                       const ObjectDescription& right_obj, std::array<cv::Point2d, 2>& right_px) {
  if (right_obj.empty()) return 0;
  const double max_shift_px = std::max(1.5, 0.1 * cv::norm(right_px[1] - right_px[0]));
  int moved = 0;
  for (int i = 0; i < 2; ++i) {
    const cv::Point2d& r = right_px[i];
    const double v = calib.right.pixel({0.0, calib.left.normalized(left_px[i]).y}).y;
    if (!std::isfinite(v) || !std::isfinite(r.x) || !std::isfinite(r.y)) continue;
    double best = max_shift_px;
    std::optional<cv::Point2d> snapped;
    for (const ContourHit& h : lineContourIntersections(right_obj, {r.x - 1, v}, {r.x + 1, v})) {
      const double d = cv::norm(h.point_px - r);
      if (d <= best && steepAt(right_obj, h.loc)) best = d, snapped = h.point_px;
    }
    if (snapped && *snapped != r) {
      right_px[i] = *snapped;
      ++moved;
    }
  }
  return moved;
}

}  // namespace gw
