#pragma once
// Which part of an image a perception result covers: the whole image, or the tracking
// window of the object followed on the last frame (window_perception.hpp), and why a
// tracked frame was perceived on the whole image.
#include <opencv2/core.hpp>
#include <string>

#include "common/enum_table.hpp"

namespace gw {

enum class PerceptionRegion {
  Full,    ///< the whole image: histogram analysis, threshold, contours
  Window,  ///< the tracking window only, with the threshold of the last full frame
};
inline constexpr auto kPerceptionRegionTable = makeEnumTable<PerceptionRegion>(
    "perception region", {{PerceptionRegion::Full, "full"}, {PerceptionRegion::Window, "window"}});
constexpr const auto& enumTable(PerceptionRegion) { return kPerceptionRegionTable; }
inline std::string toString(PerceptionRegion r) { return enumName(r); }  ///< "full", "window"

/// Why a frame was perceived on the whole image (None: it was not, or nothing was tried).
enum class FullFrameReason {
  None,              ///< a window frame, or a frame perceived outside the loop
  Off,               ///< window_perception is off
  NotTracked,        ///< no grasp was tracked in this image on the last frame
  NoReference,       ///< the last full frame gave no thresholded object to carry (or not 8-bit)
  Requested,         ///< window_full_frame_every frames have passed
  ContrastChanged,   ///< a class mean in the window moved beyond window_contrast_tolerance_gray
  LeftWindow,        ///< an object reaches the window's edge inside the image
  NoObjectInWindow,  ///< no object of the minimum area in the window
};
inline constexpr auto kFullFrameReasonTable = makeEnumTable<FullFrameReason>(
    "full frame reason", {{FullFrameReason::None, "none"},
                          {FullFrameReason::Off, "off"},
                          {FullFrameReason::NotTracked, "not tracked"},
                          {FullFrameReason::NoReference, "no reference"},
                          {FullFrameReason::Requested, "requested"},
                          {FullFrameReason::ContrastChanged, "contrast changed"},
                          {FullFrameReason::LeftWindow, "object left the window"},
                          {FullFrameReason::NoObjectInWindow, "no object in the window"}});
constexpr const auto& enumTable(FullFrameReason) { return kFullFrameReasonTable; }
inline std::string toString(FullFrameReason r) { return enumName(r); }

/// The region a PerceptionResult was computed on.
struct PerceptionRegionUse {
  PerceptionRegion region = PerceptionRegion::Full;
  FullFrameReason full_reason = FullFrameReason::None;  ///< why Full on a loop frame
  /// Window: the window perceived (image px; the mask and gray image cover it). Full after a
  /// window attempt (LeftWindow, NoObjectInWindow, ContrastChanged): the window tried. Else empty.
  cv::Rect window_px;
};

}  // namespace gw
