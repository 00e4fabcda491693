#include "grasp/quality_map_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace gw {
namespace {

void markCell(cv::Mat& img, int r, int c, int cell, const cv::Scalar& color, int shape) {
  const cv::Point ctr(c * cell + cell / 2, r * cell + cell / 2);
  const int s = std::max(4, 3 * cell);
  if (shape == 0) cv::circle(img, ctr, s, color, 1, cv::LINE_AA);
  if (shape == 1) {
    cv::line(img, ctr - cv::Point(s, s), ctr + cv::Point(s, s), color, 2, cv::LINE_AA);
    cv::line(img, ctr - cv::Point(s, -s), ctr + cv::Point(s, -s), color, 2, cv::LINE_AA);
  }
  if (shape == 2) cv::rectangle(img, ctr - cv::Point(s, s), ctr + cv::Point(s, s), color, 2);
}

void markPair(cv::Mat& img, const QualityMap& map, LocationCoord a, LocationCoord b, int cell,
              const cv::Scalar& color, int shape) {
  const int r = map.sampleIndex(a), c = map.sampleIndex(b);
  if (r < 0 || c < 0) return;
  markCell(img, r, c, cell, color, shape);
  markCell(img, c, r, cell, color, shape);
}

}  // namespace

cv::Mat renderQualityMap(const QualityMap& map, int cell_px) {
  const int n = map.quality.rows, cell = std::max(1, cell_px);
  if (n == 0) return cv::Mat(cv::Size(cell, cell), CV_8UC3, cv::Scalar::all(0));
  double lo = 1e300, hi = -1e300;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c)
      if (map.label(r, c) == static_cast<std::uint8_t>(PairLabel::Stable))
        lo = std::min(lo, double(map.quality(r, c))), hi = std::max(hi, double(map.quality(r, c)));
  cv::Mat1b stable_level(n, n, uchar(0));
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c)
      if (map.label(r, c) == static_cast<std::uint8_t>(PairLabel::Stable))
        stable_level(r, c) =
            cv::saturate_cast<uchar>(255.0 * (hi - map.quality(r, c)) / std::max(1e-12, hi - lo));
  cv::Mat colored;
  cv::applyColorMap(stable_level, colored, cv::COLORMAP_VIRIDIS);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const int l = map.label(r, c);
      if (l != static_cast<int>(PairLabel::Stable))
        colored.at<cv::Vec3b>(r, c) =
            cv::Vec3b::all(static_cast<uchar>(kFailShadeGray[static_cast<std::size_t>(l)]));
    }
  cv::Mat img;
  cv::resize(colored, img, cv::Size(n * cell, n * cell), 0, 0, cv::INTER_NEAREST);
  for (const QualityMapBlock& b : map.blocks)
    if (b.first_sample > 0) {
      const int x = b.first_sample * cell;
      cv::line(img, {x, 0}, {x, n * cell}, cv::Scalar::all(255), 1);
      cv::line(img, {0, x}, {n * cell, x}, cv::Scalar::all(255), 1);
    }
  for (const Grasp& g : map.search.grasps)
    markPair(img, map, g.p1_loc, g.p2_loc, cell, cv::Scalar::all(255), 0);
  if (const Grasp* g = map.search.selectedGrasp())
    markPair(img, map, g->p1_loc, g->p2_loc, cell, {0, 0, 255}, 1);
  if (map.optimum.found) markPair(img, map, map.optimum.p1, map.optimum.p2, cell, {0, 255, 0}, 2);
  return img;
}

}  // namespace gw
