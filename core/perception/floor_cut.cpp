#include "perception/floor_cut.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/imgproc/detail/gcgraph.hpp>
#include <vector>

namespace gw {

namespace {

/// The graph's regions: bounding boxes (plus margin, clipped) of the candidate regions, merged
/// while two overlap.
std::vector<cv::Rect> graphRegions(const cv::Mat1f& distance, double t, int margin) {
  const cv::Mat1b candidate = distance > 0.5 * t;
  cv::Mat1i labels, stats;
  cv::Mat1d centroids;
  const int n = cv::connectedComponentsWithStats(candidate, labels, stats, centroids, 8, CV_32S);
  const cv::Rect all(0, 0, distance.cols, distance.rows);
  std::vector<cv::Rect> boxes;
  for (int i = 1; i < n; ++i) {
    cv::Rect r(stats(i, cv::CC_STAT_LEFT), stats(i, cv::CC_STAT_TOP), stats(i, cv::CC_STAT_WIDTH),
               stats(i, cv::CC_STAT_HEIGHT));
    boxes.push_back((r + cv::Size(2 * margin, 2 * margin) - cv::Point(margin, margin)) & all);
  }
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < boxes.size() && !merged; ++i)
      for (std::size_t j = i + 1; j < boxes.size() && !merged; ++j)
        if ((boxes[i] & boxes[j]).area() > 0) {
          boxes[i] |= boxes[j];
          boxes.erase(boxes.begin() + static_cast<long>(j));
          merged = true;
        }
  }
  std::sort(boxes.begin(), boxes.end(),
            [](const cv::Rect& a, const cv::Rect& b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
  return boxes;
}

inline float sq(const cv::Vec3f& a, const cv::Vec3f& b) {
  const cv::Vec3f d = a - b;
  return d.dot(d);
}

constexpr int kDu[4] = {1, -1, 0, 1}, kDv[4] = {0, 1, 1, 1};  ///< right, down-left, down, down-right

/// beta = 1 / (2 <|I_p - I_q|^2>) over the region's neighbour pairs.
double contrastBeta(const cv::Mat3f& lab) {
  double sum = 0;
  long n = 0;
  for (int v = 0; v < lab.rows; ++v)
    for (int u = 0; u < lab.cols; ++u)
      for (int k = 0; k < 4; ++k) {
        const int uu = u + kDu[k], vv = v + kDv[k];
        if (uu < 0 || uu >= lab.cols || vv >= lab.rows) continue;
        sum += sq(lab(v, u), lab(vv, uu));
        ++n;
      }
  return n > 0 && sum > 0 ? 0.5 * static_cast<double>(n) / sum : 0.0;
}

void cutRegion(const cv::Mat1f& distance, const cv::Mat3f& lab, const FloorCutParams& p, cv::Mat1b out) {
  const int w = distance.cols, h = distance.rows;
  const double t = p.object_threshold_sigma;
  const float u_obj = static_cast<float>(0.5 * t * t), cap = static_cast<float>(3.0 * t);
  cv::detail::GCGraph<float> g(static_cast<unsigned>(w * h), static_cast<unsigned>(8 * w * h));
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const float d = std::min(distance(v, u), cap);
      g.addVtx();
      g.addTermWeights(v * w + u, 0.5f * d * d, u_obj);
    }
  const double beta = contrastBeta(lab);
  const double diag = 1.0 / std::sqrt(2.0);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      for (int k = 0; k < 4; ++k) {
        const int uu = u + kDu[k], vv = v + kDv[k];
        if (uu < 0 || uu >= w || vv >= h) continue;
        const double len = kDu[k] != 0 && kDv[k] != 0 ? diag : 1.0;
        const auto wt = static_cast<float>(p.smoothness * len * std::exp(-beta * sq(lab(v, u), lab(vv, uu))));
        g.addEdges(v * w + u, vv * w + uu, wt, wt);
      }
  g.maxFlow();
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) out(v, u) = g.inSourceSegment(v * w + u) ? 255 : 0;
}

}  // namespace

cv::Mat1b cutObjects(const cv::Mat1f& distance, const cv::Mat3f& lab, const FloorCutParams& p) {
  cv::Mat1b mask = cv::Mat1b::zeros(distance.size());
  if (distance.empty() || lab.size() != distance.size()) return mask;
  for (const cv::Rect& r : graphRegions(distance, p.object_threshold_sigma, std::max(1, p.margin_px)))
    cutRegion(distance(r), lab(r), p, mask(r));
  return mask;
}

}  // namespace gw
