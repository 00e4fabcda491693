#include "perception/second_colour.hpp"

#include <algorithm>
#include <cstddef>
#include <opencv2/imgproc.hpp>

namespace gw {

DistanceSpread distanceSpread(std::vector<float>& d) {
  DistanceSpread s;
  if (d.empty()) return s;
  std::sort(d.begin(), d.end());
  const auto q = [&](double f) {
    return static_cast<double>(d[static_cast<std::size_t>(f * static_cast<double>(d.size() - 1) + 0.5)]);
  };
  double sum = 0;
  for (const float x : d) sum += x;
  s.mean = sum / static_cast<double>(d.size());
  s.median = q(0.5);
  s.spread = s.median > 0 ? (q(0.75) - q(0.25)) / s.median : 1e9;
  return s;
}

bool isFarFromTheFloor(const DistanceSpread& s, double threshold_sigma) {
  return threshold_sigma > 0 && s.median >= 6 * threshold_sigma;
}

bool isSecondColour(const DistanceSpread& s, double threshold_sigma) {
  if (!(threshold_sigma > 0) || !(s.median > 0)) return false;
  return (s.median >= 1.5 * threshold_sigma && s.spread <= 0.4) || isFarFromTheFloor(s, threshold_sigma) ||
         (s.mean >= 3 * threshold_sigma && s.spread <= 0.7);
}

namespace {

/// The largest 8-connected region of `mask` (empty mask for none).
cv::Mat1b largestRegion(const cv::Mat1b& mask) {
  cv::Mat1i labels, stats;
  cv::Mat centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int best = 0;
  for (int i = 1; i < n; ++i)
    if (best == 0 || stats(i, cv::CC_STAT_AREA) > stats(best, cv::CC_STAT_AREA)) best = i;
  cv::Mat1b out = cv::Mat1b::zeros(mask.size());
  if (best > 0) out.setTo(255, labels == best);
  return out;
}

}  // namespace

OtherPolarityMerge mergeOtherPolarity(cv::Mat1b& mask, const cv::Mat1b& other_mask,
                                      const cv::Mat1f& other_distance, double other_threshold_sigma,
                                      const cv::Mat1f& drop_lstar, int gap_px, double min_area_px) {
  OtherPolarityMerge out;
  if (mask.empty() || other_mask.size() != mask.size() || other_distance.size() != mask.size()) return out;
  const bool darker = !drop_lstar.empty();
  if (darker && drop_lstar.size() != mask.size()) return out;
  const cv::Mat1b object = largestRegion(mask);
  if (cv::countNonZero(object) == 0) return out;
  cv::Mat1b near;
  const int r = std::max(1, gap_px);
  cv::dilate(object, near, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
  cv::Mat1i labels;
  const int n = cv::connectedComponents(other_mask, labels, 8, CV_32S);
  if (n < 2) return out;
  std::vector<char> beside(static_cast<std::size_t>(n), 0);
  std::vector<std::vector<float>> rest(static_cast<std::size_t>(n)), drop(static_cast<std::size_t>(n));
  for (int v = 0; v < mask.rows; ++v)
    for (int u = 0; u < mask.cols; ++u) {
      const auto l = static_cast<std::size_t>(labels(v, u));
      if (l == 0) continue;
      if (near(v, u)) beside[l] = 1;
      if (mask(v, u)) continue;
      rest[l].push_back(other_distance(v, u));
      if (darker) drop[l].push_back(drop_lstar(v, u));
    }
  long largest = 0;
  for (int l = 1; l < n; ++l) {
    auto& d = rest[static_cast<std::size_t>(l)];
    if (!beside[static_cast<std::size_t>(l)] || static_cast<double>(d.size()) < min_area_px) continue;
    const auto area = static_cast<long>(d.size());
    const DistanceSpread s = distanceSpread(d);
    if (!isSecondColour(s, other_threshold_sigma)) continue;
    if (darker && !isFarFromTheFloor(s, other_threshold_sigma) &&
        distanceSpread(drop[static_cast<std::size_t>(l)]).median < kDarkPartMinDropLstar)
      continue;
    if (out.merged.empty()) out.merged = cv::Mat1b::zeros(mask.size());
    out.merged.setTo(255, labels == l);
    ++out.regions;
    out.area_px += area;
    if (area > largest) largest = area, out.distances = s;
  }
  if (out.regions > 0) mask |= out.merged;
  return out;
}

}  // namespace gw
