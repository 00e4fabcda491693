#include "perception/many_coloured.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "perception/background_model.hpp"
#include "perception/object_mask.hpp"
#include "perception/second_colour.hpp"

namespace gw {

namespace {

constexpr int kNeckRadiusPx = 4;
constexpr int kGapPx = 5;

/// The border-model region that holds the threshold's object `t`, or lies beside it (within
/// kGapPx): the distances of its pixels outside `t`, and `grow` = (region + t) / t in area (0
/// when t does not lie mostly, >= 90 %, in one such region). The mask is opened first: the blur
/// can join the object to a neighbour or to floor blotches by a thin neck, which must not pass
/// for the rest of the object. "Beside" counts too: when `t` is a part that the border model
/// does not take (the shaded side of a light object whose top face is near the floor's gray),
/// the region next to it is still the object's rest.
std::vector<float> restBeside(const cv::Mat1b& mask, const cv::Mat1b& t, const cv::Mat1f& dist,
                              double& grow) {
  grow = 0;
  const auto disc = [](int r) {
    return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1));
  };
  cv::Mat1b solid, near_t;
  cv::morphologyEx(mask, solid, cv::MORPH_OPEN, disc(kNeckRadiusPx));
  cv::dilate(t, near_t, disc(kGapPx));
  cv::Mat1i labels;
  const int n = cv::connectedComponents(solid | near_t, labels, 4, CV_32S);
  std::vector<long> overlap(static_cast<std::size_t>(std::max(n, 1)), 0);
  long t_area = 0;
  for (int v = 0; v < t.rows; ++v)
    for (int u = 0; u < t.cols; ++u)
      if (t(v, u)) ++t_area, ++overlap[static_cast<std::size_t>(labels(v, u))];
  if (n < 2 || t_area == 0) return {};
  const int best = static_cast<int>(std::max_element(overlap.begin() + 1, overlap.end()) - overlap.begin());
  if (static_cast<double>(overlap[static_cast<std::size_t>(best)]) < 0.9 * static_cast<double>(t_area))
    return {};
  std::vector<float> rest;
  for (int v = 0; v < t.rows; ++v)
    for (int u = 0; u < t.cols; ++u)
      if (labels(v, u) == best && solid(v, u) && !t(v, u)) rest.push_back(dist(v, u));
  grow = static_cast<double>(t_area + static_cast<long>(rest.size())) / static_cast<double>(t_area);
  return rest;
}

/// The check on one border model's result `bm`; `darker_rest`: the rest lies on the shadows'
/// side, where a flat shadow would pass.
std::string restReport(const BorderModelResult& bm, const cv::Mat1b& t, bool darker_rest) {
  if (bm.mask.empty() || bm.distance.size() != t.size()) return "";
  double grow = 0;
  std::vector<float> rest = restBeside(bm.mask, t, bm.distance, grow);
  if (grow < 1.25) return "";
  const double t_sigma = bm.threshold_sigma;
  const DistanceSpread d = distanceSpread(rest);
  // On the shadows' side: far off the floor, or flat and at least kDarkPartMinDropLstar below it
  // (for a gray part the distance is the L* drop in sigma_L units).
  const double drop_lstar = d.median * bm.sigma[0];
  const bool colour = darker_rest ? isFarFromTheFloor(d, t_sigma) ||
                                        (isSecondColour(d, t_sigma) && drop_lstar >= kDarkPartMinDropLstar)
                                  : isSecondColour(d, t_sigma);
  if (!colour) return "";
  char buf[220];
  std::snprintf(buf, sizeof buf,
                "the threshold's object is %d%% of a border-model object (a many-coloured object: the "
                "rest's distance median %.1f t, spread %.2f%s)",
                static_cast<int>(std::lround(100 / grow)), d.median / t_sigma, d.spread,
                darker_rest ? ", darker than the floor" : "");
  return buf;
}

}  // namespace

std::string partOfALargerObject(const cv::Mat& image, const SegmentationParams& seg,
                                const PerceptionParams& params, const PerceptionResult& r, int selected) {
  if (image.channels() != 3 || selected < 0 || selected >= static_cast<int>(r.objects.size())) return "";
  const cv::Mat1b t = objectMask(r.objects[static_cast<std::size_t>(selected)], image.size());
  const BinarizationParams& bp = params.binarization;
  BorderModelParams bmp = seg.border_model;
  bmp.grabcut = false;
  if (bp.polarity == ObjectPolarity::Auto && r.binarization.polarity == ObjectPolarity::DarkObject) {
    // The rest of a dark object is what the gray threshold put on the floor's side: brighter, or
    // another hue. The bright-object distance holds both and no shadow (darker than the floor);
    // a second dark tone is read from the dark-object distance, with the shadow-side rule.
    const std::array<BorderModelResult, 2> both = segmentByBorderModelBothPolarities(image, bmp);
    std::string why = restReport(both[0], t, false);
    return why.empty() ? restReport(both[1], t, true) : why;
  }
  return restReport(segmentByBorderModel(image, bmp, bp.polarity), t, false);
}

}  // namespace gw
