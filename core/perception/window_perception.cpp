#include "perception/window_perception.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace gw {

const ParamTable<WindowParams>& WindowParams::table() {
  using F = ParamFields<WindowParams>;
  using P = WindowParams;
  static const ParamTable<WindowParams> t(
      "perception",
      {
          F::boolean("window_perception", &P::enabled,
                     "once a grasp is tracked, perceive each image in the tracking window (object box + "
                     "margin) with the threshold of the last full frame"),
          F::choice(
              "window_threshold", &P::threshold, kWindowThresholdTable,
              "tracking window: threshold of the whole image's histogram every frame (image: results "
              "equal to whole frames) or of the last full frame (carried: histogram of the window only)"),
          F::real("window_margin_px", &P::margin_px, 0.0, 1000.0, "px",
                  "tracking window: margin around the object's box on the last frame"),
          F::real("window_motion_factor", &P::motion_factor, 0.0, 100.0, "",
                  "tracking window: the margin grows by this times the box's shift on the last frame"),
          F::real("window_contrast_tolerance_gray", &P::contrast_tolerance_gray, 0.0, 255.0, "gray",
                  "whole image (threshold re-estimated) when a class mean in the window moves by more"),
          F::integer("window_full_frame_every", &P::full_frame_every, 0, 100000, "frames",
                     "a whole-image frame at least every this many frames (0 = only when needed)"),
      });
  return t;
}
std::vector<ParamSpec> WindowParams::specs() { return table().specs(); }
WindowParams WindowParams::fromParameters(const ParameterSet& p) { return table().fromParameters(p); }
void WindowParams::toParameters(ParameterSet& p) const { table().toParameters(*this, p); }

cv::Rect trackingWindow(const WindowReference& ref, cv::Size image_size, const WindowParams& p) {
  if (ref.box_px.area() <= 0) return {};
  const int m = static_cast<int>(std::ceil(p.margin_px + p.motion_factor * ref.motion_px));
  const cv::Rect grown(ref.box_px.x - m, ref.box_px.y - m, ref.box_px.width + 2 * m,
                       ref.box_px.height + 2 * m);
  return grown & cv::Rect(cv::Point(), image_size);
}

std::pair<double, double> classMeans(const std::vector<int>& h, int threshold, ObjectPolarity polarity) {
  double sum[2] = {0, 0}, n[2] = {0, 0};  // [0] g <= threshold, [1] g > threshold
  for (int g = 0; g < static_cast<int>(h.size()); ++g) {
    const int side = g > threshold ? 1 : 0;
    sum[side] += static_cast<double>(g) * h[static_cast<std::size_t>(g)];
    n[side] += h[static_cast<std::size_t>(g)];
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double dark = n[0] > 0 ? sum[0] / n[0] : nan, bright = n[1] > 0 ? sum[1] / n[1] : nan;
  return polarity == ObjectPolarity::DarkObject ? std::pair{dark, bright} : std::pair{bright, dark};
}

namespace {

/// |a - b| > tol, a NaN on one side only counting as a change.
bool moved(double a, double b, double tol) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) != std::isnan(b);
  return std::abs(a - b) > tol;
}

/// The fields of a window result other than the objects (the binarization is in place).
void describeWindowResult(const cv::Rect& w, const WindowReference& ref, const PerceptionParams& params,
                          bool carried, PerceptionResult& r) {
  BinarizationResult& b = r.binarization;
  if (!carried) {
    b.message += " (contours in the tracking window)";
  } else {
    b.threshold = ref.threshold;
    b.polarity = ref.polarity;
    b.method = "carried";
    b.bimodal = b.fallback = false;
    b.smoothed_histogram.clear();
    b.smoothing_iterations = 0;
    b.mode_low = b.mode_high = -1;
    b.message = "threshold of the last full frame, in the tracking window";
  }
  r.segmentation = SegmentationOutcome{};
  r.segmentation.used = SegmentationMethod::Threshold;
  r.segmentation.reason = "tracking window";
  r.segmentation.ignore_border_objects = params.segmentation.border_objects == BorderObjects::Ignore;
  r.not_bimodal = false;
  r.walls = ObjectWallsResult{};
  const cv::Point2d centre((r.image_size.width - 1) * 0.5, (r.image_size.height - 1) * 0.5);
  r.reference_px = {params.reference_px.x < 0 ? centre.x : params.reference_px.x,
                    params.reference_px.y < 0 ? centre.y : params.reference_px.y};
  std::vector<char> eligible(r.objects.size(), 1);
  bool some_inside = false;
  for (const ObjectDescription& o : r.objects) some_inside = some_inside || !o.external().touches_border;
  if (r.segmentation.ignore_border_objects && some_inside)
    for (std::size_t i = 0; i < r.objects.size(); ++i) eligible[i] = !r.objects[i].external().touches_border;
  r.selected = selectObject(r.objects, params.selection, r.reference_px, &eligible);
  r.competing_objects = 0;
  if (r.selected >= 0) {
    const double a = r.objects[static_cast<std::size_t>(r.selected)].moments.area_px2;
    for (std::size_t i = 0; i < r.objects.size(); ++i)
      if (eligible[i] && static_cast<int>(i) != r.selected && r.objects[i].moments.area_px2 >= 0.5 * a)
        ++r.competing_objects;
  }
  r.status = r.selected >= 0 ? PerceptionStatus::Ok : PerceptionStatus::NoObject;
  r.message = std::to_string(r.objects.size()) + " object(s) in the tracking window u " +
              std::to_string(w.x) + ".." + std::to_string(w.br().x - 1) + ", v " + std::to_string(w.y) +
              ".." + std::to_string(w.br().y - 1) + ", selected #" + std::to_string(r.selected) +
              " (threshold " + std::to_string(b.threshold) + (carried ? " of the last full frame)" : ")");
  r.region = {PerceptionRegion::Window, FullFrameReason::None, w};
}

}  // namespace

FullFrameReason perceiveWindow(const cv::Mat& image, const WindowReference& ref,
                               const PerceptionParams& params, const WindowParams& window,
                               PerceptionResult& r) {
  const cv::Rect w = trackingWindow(ref, image.size(), window);
  r.region = {PerceptionRegion::Full, FullFrameReason::None, w};
  if (w.area() <= 0) return FullFrameReason::NoObjectInWindow;
  r.image_size = image.size();
  BinarizationResult& b = r.binarization;
  const bool carried = window.threshold == WindowThreshold::Carried;
  if (carried) {
    convertToGray8(image(w), b.gray);  // 8-bit gray: a view of the image, no copy
    b.histogram = grayHistogram(b.gray, params.binarization.histogram_step_px);
    const auto [object_gray, background_gray] = classMeans(b.histogram, ref.threshold, ref.polarity);
    const double tol = window.contrast_tolerance_gray;
    if (moved(object_gray, ref.object_gray, tol) || moved(background_gray, ref.background_gray, tol))
      return FullFrameReason::ContrastChanged;
    b.threshold = ref.threshold;
    b.polarity = ref.polarity;
  } else {
    convertToGray8(image, b.gray);  // the whole image's histogram analysis, as a whole frame
    chooseThreshold(b.gray, params.binarization, b);
    b.gray = b.gray(w);
  }
  thresholdGray(b.gray, b.threshold, b.polarity, b.mask);
  bool reaches_edge = false;
  r.objects = extractObjectsInWindow(b.mask, w.tl(), image.size(), params.extraction, reaches_edge);
  if (reaches_edge) return FullFrameReason::LeftWindow;
  if (r.objects.empty()) return FullFrameReason::NoObjectInWindow;
  describeWindowResult(w, ref, params, carried, r);
  return FullFrameReason::None;
}

namespace {

/// Why this frame cannot be a window frame, before looking at the image.
FullFrameReason fullBeforeLooking(const cv::Mat& image, bool tracked, const WindowParams& window,
                                  const WindowReference& ref) {
  if (!window.enabled) return FullFrameReason::Off;
  if (!tracked) return FullFrameReason::NotTracked;
  if (!ref.valid || image.depth() != CV_8U) return FullFrameReason::NoReference;
  if (window.full_frame_every > 0 && ref.frames_since_full + 1 >= window.full_frame_every)
    return FullFrameReason::Requested;
  return FullFrameReason::None;
}

/// The box and its motion from this frame's result; after a full frame also the threshold
/// and the class means in the next window.
void updateReference(const cv::Mat& image, const PerceptionResult& r, const WindowParams& window,
                     WindowReference& ref) {
  const ObjectDescription* o = r.selectedObject();
  if (!o) {
    ref = WindowReference{};
    return;
  }
  const cv::Rect box = o->bounding_box, last = ref.box_px;
  ref.motion_px = last.area() > 0
                      ? std::max({std::abs(box.x - last.x), std::abs(box.y - last.y),
                                  std::abs(box.br().x - last.br().x), std::abs(box.br().y - last.br().y)})
                      : 0.0;
  ref.box_px = box;
  if (r.region.region == PerceptionRegion::Window) {
    ++ref.frames_since_full;
    return;
  }
  ref.frames_since_full = 0;
  ref.valid = r.segmentation.used == SegmentationMethod::Threshold && !r.walls.searched &&
              image.depth() == CV_8U && r.binarization.gray.size() == image.size();
  if (!ref.valid) return;
  ref.threshold = r.binarization.threshold;
  ref.polarity = r.binarization.polarity;
  const cv::Rect w = trackingWindow(ref, image.size(), window);
  const std::vector<int> h = grayHistogram(r.binarization.gray(w), 1);
  std::tie(ref.object_gray, ref.background_gray) = classMeans(h, ref.threshold, ref.polarity);
}

}  // namespace

void perceiveTracked(const cv::Mat& image, bool tracked, const PerceptionParams& params,
                     const WindowParams& window, WindowReference& ref, PerceptionResult& out) {
  FullFrameReason why = fullBeforeLooking(image, tracked, window, ref);
  cv::Rect tried;
  if (why == FullFrameReason::None) {
    why = perceiveWindow(image, ref, params, window, out);
    tried = out.region.window_px;
  }
  if (why != FullFrameReason::None) {
    perceiveInto(image, params, out);
    out.region = {PerceptionRegion::Full, why, tried};
  }
  updateReference(image, out, window, ref);
}

}  // namespace gw
