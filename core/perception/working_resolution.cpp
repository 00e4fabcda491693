#include "perception/working_resolution.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "perception/perception.hpp"

namespace gw {

double workingScale(cv::Size image, double working_mp) {
  const double area = static_cast<double>(image.width) * image.height;
  if (!(working_mp > 0) || area <= 0) return 1.0;
  const double n = std::round(std::sqrt(area / (working_mp * 1e6)));
  return n >= 2 ? 1.0 / n : 1.0;
}

PerceptionParams workingParams(const PerceptionParams& full, double s) {
  PerceptionParams p = full;
  if (s >= 1) return p;
  const double s2 = s * s;
  p.extraction.min_object_area_px2 *= s2;
  p.extraction.min_hole_area_px2 *= s2;
  FloorSegmentationParams& floor = p.segmentation.floor;  // the floor model's lengths, px
  floor.model.smoothing_sigma_px *= s;
  floor.model.texture_radius_px =
      std::max(1, static_cast<int>(std::lround(floor.model.texture_radius_px * s)));
  floor.model.chroma_radius_px = static_cast<int>(std::lround(floor.model.chroma_radius_px * s));
  floor.cut.margin_px = std::max(1, static_cast<int>(std::lround(floor.cut.margin_px * s)));
  floor.pieces.join_gap_px = static_cast<int>(std::lround(floor.pieces.join_gap_px * s));
  floor.pieces.min_piece_area_px2 *= s2;
  p.walls.max_offset_px = std::max(6.0, p.walls.max_offset_px * s);
  if (p.reference_px.x >= 0) p.reference_px.x = workingFromFull({p.reference_px.x, 0}, s).x;
  if (p.reference_px.y >= 0) p.reference_px.y = workingFromFull({0, p.reference_px.y}, s).y;
  return p;
}

void reduceByBlocks(const cv::Mat& image, int n, cv::Mat& out) {
  if (n < 3 || image.depth() != CV_8U || image.cols % n != 0 || image.rows % n != 0 || n > 16) {
    cv::resize(image, out, cv::Size(), 1.0 / n, 1.0 / n, cv::INTER_AREA);
    return;
  }
  const int ch = image.channels(), w = image.cols / n, h = image.rows / n, row_len = image.cols * ch;
  out.create(h, w, image.type());
  std::vector<std::uint16_t> sums(static_cast<std::size_t>(row_len));  // <= 255 * 16 * 16
  const float scale = 1.0f / static_cast<float>(n * n);
  for (int v = 0; v < h; ++v) {
    std::fill(sums.begin(), sums.end(), std::uint16_t{0});
    for (int k = 0; k < n; ++k) {  // the block rows, summed column by column
      const std::uint8_t* in = image.ptr<std::uint8_t>(v * n + k);
      for (int i = 0; i < row_len; ++i) sums[static_cast<std::size_t>(i)] += in[i];
    }
    std::uint8_t* o = out.ptr<std::uint8_t>(v);
    for (int u = 0; u < w; ++u)
      for (int c = 0; c < ch; ++c) {
        unsigned sum = 0;
        const std::uint16_t* s = sums.data() + static_cast<std::ptrdiff_t>(u) * n * ch + c;
        for (int k = 0; k < n; ++k) sum += s[k * ch];
        o[u * ch + c] = cv::saturate_cast<std::uint8_t>(static_cast<float>(sum) * scale);
      }
  }
}

void mapToFullResolution(ObjectDescription& obj, double s, cv::Size full_image) {
  if (s >= 1) return;
  for (Contour& c : obj.contours)
    for (cv::Point2d& p : c.points) p = fullFromWorking(p, s);
  ShapeMoments& m = obj.moments;
  const double f2 = 1.0 / (s * s), f4 = f2 * f2;
  m.area_px2 *= f2;
  m.centroid_px = fullFromWorking(m.centroid_px, s);
  m.mu20 *= f4, m.mu11 *= f4, m.mu02 *= f4;
  m.inertia_min *= f4, m.inertia_max *= f4;
  const cv::Rect& b = obj.bounding_box;
  const int x0 = std::max(0, static_cast<int>(std::floor(b.x / s))),
            y0 = std::max(0, static_cast<int>(std::floor(b.y / s)));
  const int x1 = std::min(full_image.width, static_cast<int>(std::ceil((b.x + b.width) / s))),
            y1 = std::min(full_image.height, static_cast<int>(std::ceil((b.y + b.height) / s)));
  obj.bounding_box = cv::Rect(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0));
}

}  // namespace gw
