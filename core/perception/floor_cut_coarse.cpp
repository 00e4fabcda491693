#include "perception/floor_cut_coarse.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "perception/floor_cut_graph.hpp"

namespace gw {

namespace {

/// The coarse level: per block the sums of the data terms, the largest D and the mean features.
struct CoarseLevel {
  cv::Mat1f floor_cost, object_cost, max_distance;
  cv::Mat3f lab;
};

CoarseLevel coarseLevel(const cv::Mat1f& distance, const cv::Mat3f& lab, double t, int n) {
  const int w = distance.cols, h = distance.rows;
  const cv::Size cs((w + n - 1) / n, (h + n - 1) / n);
  CoarseLevel c;
  c.floor_cost = cv::Mat1f::zeros(cs);
  c.object_cost = cv::Mat1f::zeros(cs);
  c.max_distance = cv::Mat1f::zeros(cs);
  c.lab = cv::Mat3f::zeros(cs);
  const float cap = static_cast<float>(3.0 * t), u_obj = static_cast<float>(0.5 * t * t);
  for (int v = 0; v < h; ++v) {
    const float* d = distance[v];
    const cv::Vec3f* f = lab[v];
    float* fc = c.floor_cost[v / n];
    float* md = c.max_distance[v / n];
    cv::Vec3f* cl = c.lab[v / n];
    for (int u = 0; u < w; ++u) {
      const int b = u / n;
      const float dd = std::min(d[u], cap);
      fc[b] += 0.5f * dd * dd;
      md[b] = std::max(md[b], d[u]);
      cl[b] += f[u];
    }
  }
  for (int cv_ = 0; cv_ < cs.height; ++cv_)
    for (int cu = 0; cu < cs.width; ++cu) {
      const int count = (std::min(h, (cv_ + 1) * n) - cv_ * n) * (std::min(w, (cu + 1) * n) - cu * n);
      c.object_cost(cv_, cu) = u_obj * static_cast<float>(count);
      c.lab(cv_, cu) *= 1.0f / static_cast<float>(count);
    }
  return c;
}

/// The blocks next to a label change (their 3 x 3 neighbourhood holds both labels; outside the
/// region is floor), grown by one block.
cv::Mat1b bandBlocks(const cv::Mat1b& labels) {
  const cv::Mat1b object = labels == kLabelObject;
  cv::Mat1b grown, shrunk;
  const cv::Mat k = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  cv::dilate(object, grown, k, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::erode(object, shrunk, k, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat1b band = grown != shrunk;
  cv::dilate(band, band, k);
  return band;
}

/// Step 2 in the full-resolution rectangle `rf` of the coarse region `rc`.
void refineBand(const cv::Mat1f& distance, const cv::Mat3f& lab, const FloorCutParams& p, int n,
                const cv::Mat1b& coarse_labels, cv::Rect rc, cv::Rect rf, cv::Mat1b out) {
  const cv::Mat1b band = bandBlocks(coarse_labels);
  for (int v = 0; v < rf.height; ++v) {
    const int bv = (rf.y + v) / n - rc.y;
    unsigned char* o = out[v];
    for (int u = 0; u < rf.width; ++u) {
      const int bu = (rf.x + u) / n - rc.x;
      o[u] = band(bv, bu) ? kLabelFree : coarse_labels(bv, bu);
    }
  }
  const cv::Mat1f d = distance(rf);
  const cv::Mat3f f = lab(rf);
  const CutCosts costs{&d, p.object_threshold_sigma, nullptr, nullptr};
  solveFreeLabels(costs, f, contrastBeta(f, n), p.smoothness, out);
}

}  // namespace

int cutCoarseFactor(cv::Size image, double coarse_mp) {
  const double area = static_cast<double>(image.width) * image.height;
  if (!(coarse_mp > 0) || area <= 0) return 1;
  const int n = static_cast<int>(std::lround(std::sqrt(area / (coarse_mp * 1e6))));
  return n >= 2 ? n : 1;
}

cv::Mat1b cutObjectsCoarseToFine(const cv::Mat1f& distance, const cv::Mat3f& lab, const FloorCutParams& p,
                                 int n) {
  cv::Mat1b mask = cv::Mat1b::zeros(distance.size());
  const double t = p.object_threshold_sigma;
  const CoarseLevel c = coarseLevel(distance, lab, t, n);
  const int margin = std::max(1, (std::max(1, p.margin_px) + n - 1) / n);
  const cv::Rect image(0, 0, distance.cols, distance.rows);
  for (const cv::Rect& rc : graphRegions(c.max_distance > 0.5 * t, margin)) {
    cv::Mat1b coarse(rc.size(), kLabelFree);
    const cv::Mat1f fc = c.floor_cost(rc), oc = c.object_cost(rc);
    const cv::Mat3f cl = c.lab(rc);
    const CutCosts costs{nullptr, t, &fc, &oc};
    solveFreeLabels(costs, cl, contrastBeta(cl), p.smoothness * n, coarse);
    if (cv::countNonZero(coarse) == 0) continue;
    const cv::Rect rf = cv::Rect(rc.x * n, rc.y * n, rc.width * n, rc.height * n) & image;
    refineBand(distance, lab, p, n, coarse, rc, rf, mask(rf));
  }
  return mask;
}

}  // namespace gw
