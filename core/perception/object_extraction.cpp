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

namespace {

/// extractObjects() of a mask whose pixel (0, 0) is pixel `origin` of an image of `image_size`:
/// raw borders moved to image pixels before anything is computed from them (exact integer shifts),
/// so the contours, moments and boxes are those of the same mask pixels in the whole image.
std::vector<ObjectDescription> extractShifted(const cv::Mat1b& mask, cv::Point origin, cv::Size image_size,
                                              const ExtractionParams& p, bool* reaches_window_edge) {
  std::vector<ObjectDescription> objects;
  if (reaches_window_edge) *reaches_window_edge = false;
  if (mask.empty()) return objects;
  std::vector<std::vector<cv::Point>> raw;
  std::vector<cv::Vec4i> hierarchy;
  followBorders(mask, raw, hierarchy);  // = cv::findContours(RETR_CCOMP, CHAIN_APPROX_NONE)
  const cv::Rect window(origin, mask.size());
  // A window edge strictly inside the image: an object pixel on it may continue outside.
  const bool inner_left = window.x > 0, inner_top = window.y > 0,
             inner_right = window.br().x < image_size.width, inner_bottom = window.br().y < image_size.height;
  auto on_inner_edge = [&](const cv::Point& q) {
    return (inner_left && q.x == window.x) || (inner_top && q.y == window.y) ||
           (inner_right && q.x == window.br().x - 1) || (inner_bottom && q.y == window.br().y - 1);
  };
  if (origin != cv::Point())
    for (auto& border : raw)
      for (cv::Point& q : border) q += origin;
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
    buildContour(ext, ext_area, true, image_size, p, scratch, obj.contours.back());
    std::vector<const std::vector<cv::Point>*> borders{&ext};
    for (int h = hierarchy[i][2]; h >= 0; h = hierarchy[static_cast<std::size_t>(h)][0]) {
      const auto& hole = raw[static_cast<std::size_t>(h)];
      const double hole_area = signedAreaScreen(hole);
      if (p.min_hole_area_px2 > 0 && std::abs(hole_area) < p.min_hole_area_px2) continue;
      obj.contours.emplace_back();
      buildContour(hole, hole_area, false, image_size, p, scratch, obj.contours.back());
      borders.push_back(&hole);
    }
    std::vector<bool> external(borders.size(), false);
    external[0] = true;
    obj.moments = pixelBorderMoments(borders, external, p.moments_boundary_offset_px);
    if (obj.moments.area_px2 < p.min_object_area_px2) continue;
    obj.bounding_box = cv::boundingRect(ext);
    // Only the external border can reach the window's edge (a hole lies inside it).
    if (reaches_window_edge && !*reaches_window_edge)
      *reaches_window_edge = std::any_of(ext.begin(), ext.end(), on_inner_edge);
    objects.push_back(std::move(obj));
  }
  return objects;
}

}  // namespace

std::vector<ObjectDescription> extractObjects(const cv::Mat1b& mask, const ExtractionParams& p) {
  return extractShifted(mask, cv::Point(), mask.size(), p, nullptr);
}

std::vector<ObjectDescription> extractObjectsInWindow(const cv::Mat1b& mask, cv::Point origin_px,
                                                      cv::Size image_size, const ExtractionParams& p,
                                                      bool& reaches_window_edge) {
  return extractShifted(mask, origin_px, image_size, p, &reaches_window_edge);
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
