#include "perception/object_extraction.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "perception/border_following.hpp"
#include "perception/contour_ops.hpp"

namespace gw {

namespace {

/// Builds an oriented, smoothed, m-sampled Contour from a raw border.
/// raw_area: signedAreaScreen(raw); external contours are made positive, holes negative.
void buildContour(const std::vector<cv::Point>& raw, double raw_area, bool external, cv::Size size,
                  const ExtractionParams& p, std::vector<cv::Point2d>& scratch, Contour& out) {
  out.external = external;
  out.touches_border = false;
  const int w1 = size.width - 1, h1 = size.height - 1;
  scratch.resize(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const cv::Point& q = raw[i];
    if (q.x <= 0 || q.y <= 0 || q.x >= w1 || q.y >= h1) out.touches_border = true;
    scratch[i] = {static_cast<double>(q.x), static_cast<double>(q.y)};
  }
  if ((external && raw_area < 0) || (!external && raw_area > 0))
    std::reverse(scratch.begin() + 1, scratch.end());
  out.on_image_border.clear();
  if (out.touches_border) {
    out.on_image_border.resize(scratch.size());
    for (std::size_t i = 0; i < scratch.size(); ++i) {
      const cv::Point2d& q = scratch[i];
      out.on_image_border[i] = q.x <= 0 || q.y <= 0 || q.x >= w1 || q.y >= h1;
    }
  }
  smoothClosedContour(scratch, p.smoothing_sigma_px, out.points);
  out.reference = mSampleIndices(out.points.size(), p.sampling_m);
}

}  // namespace

std::vector<ObjectDescription> extractObjects(const cv::Mat1b& mask, const ExtractionParams& p) {
  std::vector<ObjectDescription> objects;
  if (mask.empty()) return objects;
  std::vector<std::vector<cv::Point>> raw;
  std::vector<cv::Vec4i> hierarchy;
  followBorders(mask, raw, hierarchy);  // = cv::findContours(RETR_CCOMP, CHAIN_APPROX_NONE)
  std::vector<cv::Point2d> scratch;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (hierarchy[i][3] >= 0) continue;  // a hole: handled with its parent
    const auto& ext = raw[i];
    // Cheap upper bound of the pixel area (Pick's theorem: pixels = A + B/2 + 1).
    const double ext_area = signedAreaScreen(ext);
    const double bound = std::abs(ext_area) + 0.5 * static_cast<double>(ext.size()) + 1.0;
    if (bound < p.min_object_area_px2) continue;
    ObjectDescription obj;
    obj.contours.emplace_back();
    buildContour(ext, ext_area, true, mask.size(), p, scratch, obj.contours.back());
    std::vector<const std::vector<cv::Point>*> borders{&ext};
    for (int h = hierarchy[i][2]; h >= 0; h = hierarchy[static_cast<std::size_t>(h)][0]) {
      const auto& hole = raw[static_cast<std::size_t>(h)];
      const double hole_area = signedAreaScreen(hole);
      if (p.min_hole_area_px2 > 0 && std::abs(hole_area) < p.min_hole_area_px2) continue;
      obj.contours.emplace_back();
      buildContour(hole, hole_area, false, mask.size(), p, scratch, obj.contours.back());
      borders.push_back(&hole);
    }
    std::vector<bool> external(borders.size(), false);
    external[0] = true;
    obj.moments = pixelBorderMoments(borders, external, p.moments_boundary_offset_px);
    if (obj.moments.area_px2 < p.min_object_area_px2) continue;
    obj.bounding_box = cv::boundingRect(ext);
    objects.push_back(std::move(obj));
  }
  return objects;
}

int selectObject(const std::vector<ObjectDescription>& objects, ObjectSelection criterion, cv::Point2d ref,
                 const std::vector<char>* eligible) {
  int best = -1;
  double best_key = 0;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (eligible && (i >= eligible->size() || !(*eligible)[i])) continue;
    const ShapeMoments& m = objects[i].moments;
    double key = 0;
    switch (criterion) {
      case ObjectSelection::Largest:
        key = -m.area_px2;
        break;
      case ObjectSelection::Smallest:
        key = m.area_px2;
        break;
      case ObjectSelection::Closest:
        key = cv::norm(m.centroid_px - ref);
        break;
      case ObjectSelection::Farthest:
        key = -cv::norm(m.centroid_px - ref);
        break;
    }
    if (best < 0 || key < best_key) {
      best = static_cast<int>(i);
      best_key = key;
    }
  }
  return best;
}

}  // namespace gw
