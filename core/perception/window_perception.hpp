#pragma once
// Perception in the tracking window (region of interest) once a grasp is tracked.
//
// A tracked object moves little between two frames, so each image is perceived only in
// the window W = the object's bounding box on the last frame, grown on every side by
//     margin = window_margin_px + window_motion_factor * motion_px,
// motion_px = the largest shift of a side of the box between the last two frames, and
// clipped to the image. In W: the gray histogram (sampled every histogram_step_px), the
// binarization with the threshold and polarity of the last full frame (thesis 4.2.1's
// valley threshold is a property of the scene's two gray levels, not of the frame), and
// the contours (border following on W's mask, shifted to image pixels before smoothing,
// m-sampling and moments, so the objects are those of the same pixels of a whole-image
// mask). The whole image is perceived instead (perceiveInto()) and the reason kept when
//  - no grasp was tracked in this image on the last frame (NotTracked),
//  - the last full frame gave no threshold to carry (NoReference: not an 8-bit image, the
//    floor model or the walls step ran, or no object),
//  - window_full_frame_every frames have passed (Requested), or window_perception is off,
//  - the mean gray of the object or of the background class in W differs from its value
//    in W at the last full frame by more than window_contrast_tolerance_gray
//    (ContrastChanged: the threshold is re-estimated),
//  - an object reaches an edge of W inside the image (LeftWindow), or W holds no object.
// A window frame lists only the objects inside W.
#include <opencv2/core.hpp>
#include <vector>

#include "common/param_table.hpp"
#include "perception/perception.hpp"

namespace gw {

/// Where a window frame's threshold comes from (window_threshold).
enum class WindowThreshold {
  Image,    ///< the histogram analysis of the whole image, every frame: results equal to whole frames
  Carried,  ///< the last full frame's threshold, histogram of the window only (re-estimated on contrast
            ///< change)
};
inline constexpr auto kWindowThresholdTable = makeEnumTable<WindowThreshold>(
    "window_threshold", {{WindowThreshold::Image, "image"}, {WindowThreshold::Carried, "carried"}});
constexpr const auto& enumTable(WindowThreshold) { return kWindowThresholdTable; }

/// Parameters of the tracking-window perception (group "perception").
struct WindowParams {
  bool enabled = true;                                 ///< window_perception
  WindowThreshold threshold = WindowThreshold::Image;  ///< window_threshold
  double margin_px = 12.0;                             ///< window_margin_px
  double motion_factor = 2.0;                          ///< window_motion_factor
  double contrast_tolerance_gray = 12;                 ///< window_contrast_tolerance_gray
  int full_frame_every = 0;                            ///< window_full_frame_every (0 = only when needed)

  static const ParamTable<WindowParams>& table();
  static std::vector<ParamSpec> specs();
  static WindowParams fromParameters(const ParameterSet& p);  ///< absent names keep their default
  void toParameters(ParameterSet& p) const;
};

/// What the last frames hand to the next one (one per image).
struct WindowReference {
  bool valid = false;  ///< the last full frame segmented the object by threshold
  int threshold = -1;  ///< of the last full frame, gray level
  ObjectPolarity polarity = ObjectPolarity::BrightObject;
  double object_gray = 0, background_gray = 0;  ///< class means in the window at the last full frame
  cv::Rect box_px;                              ///< selected object's bounding box, last frame
  double motion_px = 0;                         ///< largest shift of a side of the box, last frame
  int frames_since_full = 0;
};

/// The window W for the next frame (empty when `ref` has no box).
cv::Rect trackingWindow(const WindowReference& ref, cv::Size image_size, const WindowParams& p);

/// Mean gray of the object class and of the background class of a histogram split at
/// `threshold` (NaN for an empty class).
std::pair<double, double> classMeans(const std::vector<int>& histogram, int threshold,
                                     ObjectPolarity polarity);

/// Perceives `image` in W = trackingWindow(ref): FullFrameReason::None when `out` is the
/// window result, else why the whole image must be perceived (`out` is then partly written).
FullFrameReason perceiveWindow(const cv::Mat& image, const WindowReference& ref,
                               const PerceptionParams& params, const WindowParams& window,
                               PerceptionResult& out);

/// One loop frame of one image: the window when `tracked` and nothing above asks for the
/// whole image, else perceiveInto(); out.region says which and why; `ref` is updated.
void perceiveTracked(const cv::Mat& image, bool tracked, const PerceptionParams& params,
                     const WindowParams& window, WindowReference& ref, PerceptionResult& out);

}  // namespace gw
