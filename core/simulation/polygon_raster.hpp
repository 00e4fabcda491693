#pragma once
// Anti-aliased polygon rasterization with exact area coverage, for the
// simulated cameras. cv::fillPoly paints every pixel an edge touches (the
// silhouette grows by about half a pixel); this rasterizer instead computes,
// for each pixel, the exact fraction of its area inside the polygon (signed-area
// accumulation, O(perimeter + bounding-box area)). Pixel (u, v) covers
// [u-0.5, u+0.5) x [v-0.5, v+0.5).
#include <vector>

#include <opencv2/core.hpp>

namespace gw {

struct Coverage {
  cv::Rect roi;     ///< pixels of the image the polygon may touch (clipped to the image)
  cv::Mat1f alpha;  ///< roi.size(), fraction of each pixel inside the polygon, [0, 1]
  bool empty() const { return roi.area() == 0; }
};

/// Coverage of a polygon with holes over an image of `size`: rings[0] is the
/// outline, the other rings are holes inside it (any orientation; pixel
/// coordinates). Rings must not cross each other. Any input is safe: each ring
/// is clipped to the image (Sutherland-Hodgman, exact for the coverage) before
/// accumulation, so rings far outside, huge (up to DBL_MAX) or degenerate
/// (fewer than 3 points, zero area) cost nothing and never write outside the
/// buffer; a ring with a NaN or infinite coordinate gives an empty coverage.
Coverage rasterizeCoverage(const std::vector<std::vector<cv::Point2d>>& rings, cv::Size size);

/// img = img (1 - alpha) + value(u, v) alpha over the coverage, where value =
/// gray * gain(u, v) (gain: CV_32F image of img's size, or empty for 1). img is CV_8UC1.
void compositeCoverage(cv::Mat& img, const Coverage& cov, double gray, const cv::Mat& gain);
/// Same with a per-pixel value: `values` is CV_8UC1 of cov.roi's size (a textured object).
void compositeCoverage(cv::Mat& img, const Coverage& cov, const cv::Mat& values, const cv::Mat& gain);

}  // namespace gw
