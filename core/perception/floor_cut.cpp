#include "perception/floor_cut.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "perception/floor_cut_coarse.hpp"
#include "perception/floor_cut_graph.hpp"

namespace gw {

cv::Mat1b cutObjectsOneLevel(const cv::Mat1f& distance, const cv::Mat3f& lab, const FloorCutParams& p) {
  cv::Mat1b mask = cv::Mat1b::zeros(distance.size());
  const double t = p.object_threshold_sigma;
  for (const cv::Rect& r : graphRegions(distance > 0.5 * t, std::max(1, p.margin_px))) {
    cv::Mat1b labels = mask(r);
    labels.setTo(kLabelFree);
    const cv::Mat1f d = distance(r);
    const CutCosts region{&d, t, nullptr, nullptr};
    solveFreeLabels(region, lab(r), contrastBeta(lab(r)), p.smoothness, labels);
  }
  return mask;
}

cv::Mat1b cutObjects(const cv::Mat1f& distance, const cv::Mat3f& lab, const FloorCutParams& p) {
  if (distance.empty() || lab.size() != distance.size()) return cv::Mat1b::zeros(distance.size());
  const int n = cutCoarseFactor(distance.size(), p.coarse_resolution_mp);
  return n >= 2 ? cutObjectsCoarseToFine(distance, lab, p, n) : cutObjectsOneLevel(distance, lab, p);
}

}  // namespace gw
