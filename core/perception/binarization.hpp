#pragma once
// Image binarization of the primary visual perception filter (thesis 4.2.1):
// the objects are segmented from the background by a threshold
// at the border between the two modes of a bimodal gray-level histogram.
//
// Threshold semantics: a pixel with gray level g is "bright" when g > threshold
// and "dark" when g <= threshold (as cv::THRESH_BINARY). The object is the
// bright class (ObjectPolarity::BrightObject) or the dark class (DarkObject).
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "perception/histogram_analysis.hpp"

#include "common/enum_table.hpp"

namespace gw {

enum class ThresholdMethod {
  Valley,  ///< histogram-valley (minimum) method, the default (see binarize())
  Otsu,    ///< Otsu's maximum between-class variance
  Manual,  ///< BinarizationParams::manual_threshold
};

enum class ObjectPolarity {
  Auto,          ///< background = the class holding most of the image-border pixels
  DarkObject,    ///< object pixels are g <= threshold (dark object on a bright background)
  BrightObject,  ///< object pixels are g > threshold (bright object on a dark background)
};

/// "valley" / "otsu" / "manual"; "auto" / "dark_object" / "bright_object".
inline constexpr auto kThresholdMethodTable =
    makeEnumTable<ThresholdMethod>("threshold_method", {{ThresholdMethod::Valley, "valley"},
                                                        {ThresholdMethod::Otsu, "otsu"},
                                                        {ThresholdMethod::Manual, "manual"}});
constexpr const auto& enumTable(ThresholdMethod) { return kThresholdMethodTable; }
inline constexpr auto kObjectPolarityTable =
    makeEnumTable<ObjectPolarity>("object_polarity", {{ObjectPolarity::Auto, "auto"},
                                                      {ObjectPolarity::DarkObject, "dark_object"},
                                                      {ObjectPolarity::BrightObject, "bright_object"}});
constexpr const auto& enumTable(ObjectPolarity) { return kObjectPolarityTable; }
inline std::string toString(ThresholdMethod m) { return enumName(m); }
inline std::string toString(ObjectPolarity p) { return enumName(p); }
/// Inverse of toString(); throws ParameterError for an unknown name.
inline ThresholdMethod thresholdMethodFromString(const std::string& s) {
  return parseEnum<ThresholdMethod>(s);
}
inline ObjectPolarity objectPolarityFromString(const std::string& s) { return parseEnum<ObjectPolarity>(s); }

struct BinarizationParams {
  ThresholdMethod threshold_method = ThresholdMethod::Valley;
  int manual_threshold = 128;  ///< gray level 0-255, used by ThresholdMethod::Manual
  ObjectPolarity polarity = ObjectPolarity::Auto;
  /// The smoothed histogram counts as bimodal when it has exactly two modes and
  /// the valley between them is at most this fraction of the lower mode's height.
  double bimodal_max_valley_ratio = 0.8;
  /// Cap on the number of 3-tap smoothing passes of the valley method.
  int max_smoothing_iterations = 10000;
  /// The histogram counts the pixels of a grid with this step in u and in v
  /// (1 = every pixel; 2 = one pixel in 4, four times faster, same modes).
  int histogram_step_px = 2;
};

struct BinarizationResult {
  cv::Mat1b mask;         ///< 255 = object, 0 = background; same size as the image
  cv::Mat1b gray;         ///< the 8-bit gray image binarized (shares the input's data if it was 8-bit gray)
  int threshold = -1;     ///< gray level actually used (0-255), -1 if no image
  std::string method;     ///< method actually used: "valley", "otsu", "manual", or
                          ///< "otsu (valley fallback: not bimodal)"
  bool bimodal = false;   ///< the histogram analysis found two clear modes
  bool fallback = false;  ///< valley was asked for but Otsu was used (not bimodal)
  std::vector<int> histogram;  ///< 256 bins of the gray image (pixels sampled every histogram_step_px)
  std::vector<double> smoothed_histogram;                  ///< 256 bins after the valley-method smoothing
  int smoothing_iterations = 0;                            ///< 3-tap mean passes applied
  int mode_low = -1, mode_high = -1;                       ///< gray levels of the two modes, -1 if none
  ObjectPolarity polarity = ObjectPolarity::BrightObject;  ///< resolved (never Auto)
  std::string message;                                     ///< human-readable note (e.g. why not bimodal)
};

/// Converts any image to 8-bit gray without copying when it already is one
/// (named so as not to clash with sources/image_sources.hpp toGray8):
/// 3/4 channels -> cv::COLOR_BGR(A)2GRAY; other depths are rescaled to 0-255
/// (min-max). An empty image gives an empty Mat.
cv::Mat1b convertToGray8(const cv::Mat& image);
/// Same, writing into `out` (its buffer is reused when it is not shared).
void convertToGray8(const cv::Mat& image, cv::Mat1b& out);

/// 256-bin histogram of an 8-bit gray image, counting the pixels (u, v) with
/// u and v multiples of `step` (step 1 = every pixel).
std::vector<int> grayHistogram(const cv::Mat1b& gray, int step = 1);

/// Binarizes `image` (any type; colour is converted to gray). Never throws on
/// image content; an empty image gives an empty mask and threshold -1.
/// A non-bimodal histogram is reported by bimodal = false (the valley method
/// then falls back to Otsu, fallback = true, and says so in `method`/`message`).
BinarizationResult binarize(const cv::Mat& image, const BinarizationParams& params = {});
/// Same, writing into `out` and reusing its buffers (mask, gray) when nothing
/// else references them: repeated calls then allocate no image memory. (Both
/// functions also take idle buffers from a small per-thread pool, so even
/// binarize() in a loop rarely allocates; a buffer is never handed out while
/// any result still references it.)
void binarizeInto(const cv::Mat& image, const BinarizationParams& params, BinarizationResult& out);
/// The threshold analysis of binarizeInto() alone on an 8-bit gray image: histogram,
/// valley analysis, threshold, polarity, method and message of `out` (not mask nor gray).
void chooseThreshold(const cv::Mat1b& gray, const BinarizationParams& params, BinarizationResult& out);
/// The thresholding step alone: mask = 255 on the object's side of `threshold` (g > threshold
/// for BrightObject, g <= threshold for DarkObject; Auto counts as BrightObject), 0 elsewhere.
/// `mask` is reused when unshared and of gray's size.
void thresholdGray(const cv::Mat1b& gray, int threshold, ObjectPolarity polarity, cv::Mat1b& mask);

}  // namespace gw
