#include "perception/floor_cut_graph.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/imgproc/detail/gcgraph.hpp>

namespace gw {

namespace {

inline float sq(const cv::Vec3f& a, const cv::Vec3f& b) {
  const cv::Vec3f d = a - b;
  return d.dot(d);
}

constexpr int kDu[4] = {1, -1, 0, 1}, kDv[4] = {0, 1, 1, 1};  ///< right, down-left, down, down-right

/// The data terms of pixel (u, v): {U(floor), U(object)}.
struct DataTerms {
  const CutCosts& c;
  float u_obj, cap;
  explicit DataTerms(const CutCosts& costs)
      : c(costs),
        u_obj(static_cast<float>(0.5 * costs.threshold_sigma * costs.threshold_sigma)),
        cap(static_cast<float>(3.0 * costs.threshold_sigma)) {}
  std::pair<float, float> at(int v, int u) const {
    if (c.distance) {
      const float d = std::min((*c.distance)(v, u), cap);
      return {0.5f * d * d, u_obj};
    }
    return {(*c.floor_cost)(v, u), (*c.object_cost)(v, u)};
  }
};

}  // namespace

std::vector<cv::Rect> graphRegions(const cv::Mat1b& candidate, int margin) {
  cv::Mat1i labels, stats;
  cv::Mat1d centroids;
  const int n = cv::connectedComponentsWithStats(candidate, labels, stats, centroids, 8, CV_32S);
  const cv::Rect all(0, 0, candidate.cols, candidate.rows);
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

double contrastBeta(const cv::Mat3f& lab, int row_step) {
  double sum = 0;
  long n = 0;
  for (int v = 0; v < lab.rows; v += std::max(1, row_step))
    for (int u = 0; u < lab.cols; ++u)
      for (int k = 0; k < 4; ++k) {
        const int uu = u + kDu[k], vv = v + kDv[k];
        if (uu < 0 || uu >= lab.cols || vv >= lab.rows) continue;
        sum += sq(lab(v, u), lab(vv, uu));
        ++n;
      }
  return n > 0 && sum > 0 ? 0.5 * static_cast<double>(n) / sum : 0.0;
}

void solveFreeLabels(const CutCosts& costs, const cv::Mat3f& lab, double beta, double gamma_scaled,
                     cv::Mat1b labels) {
  const int w = labels.cols, h = labels.rows;
  cv::Mat1i index(labels.size(), -1);
  std::vector<cv::Point> free_px;  // row-major: the vertex order
  for (int v = 0; v < h; ++v) {
    const unsigned char* l = labels[v];
    int* idx = index[v];
    for (int u = 0; u < w; ++u)
      if (l[u] == kLabelFree) {
        idx[u] = static_cast<int>(free_px.size());
        free_px.emplace_back(u, v);
      }
  }
  if (free_px.empty()) return;
  const DataTerms data(costs);
  const auto n = static_cast<int>(free_px.size());
  std::vector<std::pair<float, float>> term(free_px.size());
  cv::detail::GCGraph<float> g(static_cast<unsigned>(n), static_cast<unsigned>(8 * n));
  const double diag = 1.0 / std::sqrt(2.0);
  for (int i = 0; i < n; ++i) {
    g.addVtx();
    term[static_cast<std::size_t>(i)] =
        data.at(free_px[static_cast<std::size_t>(i)].y, free_px[static_cast<std::size_t>(i)].x);
  }
  auto weight = [&](int u, int v, int uu, int vv, int k) {
    const double len = kDu[k] != 0 && kDv[k] != 0 ? diag : 1.0;
    return static_cast<float>(gamma_scaled * len * std::exp(-beta * sq(lab(v, u), lab(vv, uu))));
  };
  for (int i = 0; i < n; ++i) {
    const cv::Point p = free_px[static_cast<std::size_t>(i)];
    auto& t = term[static_cast<std::size_t>(i)];
    for (int k = 0; k < 4; ++k)
      for (int dir = 1; dir >= -1; dir -= 2) {  // the forward neighbour, then the backward one
        const int uu = p.x + dir * kDu[k], vv = p.y + dir * kDv[k];
        if (uu < 0 || uu >= w || vv < 0 || vv >= h) continue;
        const int j = index(vv, uu);
        if (j >= 0) {  // free-free: added once, from the pixel first in row-major order
          if (dir == 1) {
            const float wt = weight(p.x, p.y, uu, vv, k);
            g.addEdges(i, j, wt, wt);
          }
          continue;
        }
        // One side fixed: the free one pays the edge for the other label.
        (labels(vv, uu) == kLabelObject ? t.first : t.second) += weight(p.x, p.y, uu, vv, k);
      }
  }
  for (int i = 0; i < n; ++i)
    g.addTermWeights(i, term[static_cast<std::size_t>(i)].first, term[static_cast<std::size_t>(i)].second);
  g.maxFlow();
  for (int i = 0; i < n; ++i) {
    const cv::Point p = free_px[static_cast<std::size_t>(i)];
    labels(p.y, p.x) = g.inSourceSegment(i) ? kLabelObject : kLabelFloor;
  }
}

}  // namespace gw
