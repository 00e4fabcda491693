#include "perception/binarization.hpp"

#include <algorithm>
#include <array>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"

namespace gw {

std::string toString(ThresholdMethod m) {
  switch (m) {
    case ThresholdMethod::Valley: return "valley";
    case ThresholdMethod::Otsu: return "otsu";
    case ThresholdMethod::Manual: return "manual";
  }
  return "valley";
}

std::string toString(ObjectPolarity p) {
  switch (p) {
    case ObjectPolarity::Auto: return "auto";
    case ObjectPolarity::DarkObject: return "dark_object";
    case ObjectPolarity::BrightObject: return "bright_object";
  }
  return "auto";
}

ThresholdMethod thresholdMethodFromString(const std::string& s) {
  if (s == "valley") return ThresholdMethod::Valley;
  if (s == "otsu") return ThresholdMethod::Otsu;
  if (s == "manual") return ThresholdMethod::Manual;
  throw ParameterError("threshold_method = '" + s + "' is not one of {valley, otsu, manual}");
}

ObjectPolarity objectPolarityFromString(const std::string& s) {
  if (s == "auto") return ObjectPolarity::Auto;
  if (s == "dark_object") return ObjectPolarity::DarkObject;
  if (s == "bright_object") return ObjectPolarity::BrightObject;
  throw ParameterError("object_polarity = '" + s + "' is not one of {auto, dark_object, bright_object}");
}

cv::Mat1b toGray8(const cv::Mat& image) {
  if (image.empty()) return {};
  cv::Mat src = image;
  if (src.depth() != CV_8U) {
    // Rescale per channel-agnostic min-max to 0-255.
    cv::Mat f;
    src.convertTo(f, CV_32F);
    double lo = 0, hi = 0;
    cv::minMaxLoc(f.reshape(1), &lo, &hi);
    cv::Mat u8;
    const double scale = hi > lo ? 255.0 / (hi - lo) : 0.0;
    f.convertTo(u8, CV_8U, scale, -lo * scale);
    src = u8;
  }
  if (src.channels() == 1) return cv::Mat1b(src);
  cv::Mat1b gray;
  if (src.channels() == 3)
    cv::cvtColor(src, gray, cv::COLOR_BGR2GRAY);
  else if (src.channels() == 4)
    cv::cvtColor(src, gray, cv::COLOR_BGRA2GRAY);
  else if (src.channels() == 2) {
    cv::Mat ch[2];
    cv::split(src, ch);
    gray = ch[0];
  } else {
    cv::extractChannel(src, gray, 0);
  }
  return gray;
}

std::vector<int> grayHistogram(const cv::Mat1b& gray) {
  // Four interleaved sub-histograms avoid store-to-load stalls on runs of equal pixels.
  std::array<std::array<int, 256>, 4> h{};
  for (int r = 0; r < gray.rows; ++r) {
    const uchar* p = gray.ptr<uchar>(r);
    int c = 0;
    for (; c + 4 <= gray.cols; c += 4) {
      ++h[0][p[c]];
      ++h[1][p[c + 1]];
      ++h[2][p[c + 2]];
      ++h[3][p[c + 3]];
    }
    for (; c < gray.cols; ++c) ++h[0][p[c]];
  }
  std::vector<int> out(256);
  for (int i = 0; i < 256; ++i) out[static_cast<std::size_t>(i)] = h[0][i] + h[1][i] + h[2][i] + h[3][i];
  return out;
}

namespace {

struct Mode {
  int lo, hi;  // maximal run of equal bins
  int centre() const { return (lo + hi) / 2; }
};

/// Modes: maximal runs of equal values strictly higher than both neighbouring
/// bins (a run touching an end of the histogram only needs the inner neighbour).
/// Stops counting at `limit` + 1.
int findModes(const std::vector<double>& h, std::array<Mode, 3>& modes) {
  const int n = static_cast<int>(h.size());
  int count = 0;
  int i = 0;
  while (i < n) {
    int j = i;
    while (j + 1 < n && h[static_cast<std::size_t>(j + 1)] == h[static_cast<std::size_t>(i)]) ++j;
    const double v = h[static_cast<std::size_t>(i)];
    const bool left_ok = i == 0 || h[static_cast<std::size_t>(i - 1)] < v;
    const bool right_ok = j == n - 1 || h[static_cast<std::size_t>(j + 1)] < v;
    if (left_ok && right_ok && v > 0 && !(i == 0 && j == n - 1)) {
      if (count < 3) modes[static_cast<std::size_t>(count)] = {i, j};
      if (++count > 2) return count;
    }
    i = j + 1;
  }
  return count;
}

}  // namespace

ValleyAnalysis analyzeValley(const std::vector<int>& histogram, const BinarizationParams& params) {
  ValleyAnalysis a;
  const std::size_t n = histogram.size();
  a.smoothed.assign(histogram.begin(), histogram.end());
  if (n < 3) {
    a.message = "histogram too short";
    return a;
  }
  std::vector<double> tmp(n);
  std::array<Mode, 3> modes{};
  int count = findModes(a.smoothed, modes);
  while (count > 2 && a.iterations < params.max_smoothing_iterations) {
    const auto& h = a.smoothed;
    tmp[0] = (2 * h[0] + h[1]) / 3.0;  // edge bin replicated
    for (std::size_t i = 1; i + 1 < n; ++i) tmp[i] = (h[i - 1] + h[i] + h[i + 1]) / 3.0;
    tmp[n - 1] = (h[n - 2] + 2 * h[n - 1]) / 3.0;
    a.smoothed.swap(tmp);
    ++a.iterations;
    count = findModes(a.smoothed, modes);
  }
  if (count != 2) {
    a.message = count > 2 ? "histogram still has more than two modes after " + std::to_string(a.iterations) +
                                " smoothing passes"
                          : "histogram has " + std::to_string(count) + " mode(s), not two";
    if (count == 1) a.mode_low = modes[0].centre();
    return a;
  }
  a.mode_low = modes[0].centre();
  a.mode_high = modes[1].centre();
  // Minimum strictly between the two modes (middle of a flat minimum).
  const auto& h = a.smoothed;
  int best_lo = modes[0].hi + 1, best_hi = best_lo;
  for (int i = modes[0].hi + 1; i < modes[1].lo; ++i) {
    const double v = h[static_cast<std::size_t>(i)];
    if (v < h[static_cast<std::size_t>(best_lo)]) best_lo = best_hi = i;
    else if (v == h[static_cast<std::size_t>(best_lo)] && best_hi == i - 1) best_hi = i;
  }
  a.threshold = (best_lo + best_hi) / 2;
  const double valley = h[static_cast<std::size_t>(a.threshold)];
  const double lower_peak =
      std::min(h[static_cast<std::size_t>(a.mode_low)], h[static_cast<std::size_t>(a.mode_high)]);
  const double ratio = lower_peak > 0 ? valley / lower_peak : 1.0;
  a.bimodal = ratio <= params.bimodal_max_valley_ratio;
  if (!a.bimodal)
    a.message = "valley/peak ratio " + std::to_string(ratio).substr(0, 5) + " > " +
                std::to_string(params.bimodal_max_valley_ratio).substr(0, 5) + ": modes not separated";
  return a;
}

int otsuThreshold(const std::vector<int>& histogram) {
  double total = 0, sum = 0;
  for (std::size_t i = 0; i < histogram.size(); ++i) {
    total += histogram[i];
    sum += static_cast<double>(i) * histogram[i];
  }
  if (total <= 0) return 0;
  double w0 = 0, sum0 = 0, best = -1;
  int best_t = 0;
  for (std::size_t t = 0; t + 1 < histogram.size(); ++t) {
    w0 += histogram[t];
    sum0 += static_cast<double>(t) * histogram[t];
    const double w1 = total - w0;
    if (w0 <= 0 || w1 <= 0) continue;
    const double d = sum0 / w0 - (sum - sum0) / w1;
    const double between = w0 * w1 * d * d;
    if (between > best) {
      best = between;
      best_t = static_cast<int>(t);
    }
  }
  if (best < 0) {
    // A single gray level: put everything on the dark side.
    for (std::size_t i = histogram.size(); i-- > 0;)
      if (histogram[i] > 0) return static_cast<int>(i);
  }
  return best_t;
}

namespace {

/// Polarity from the image border: the class (bright g > t or dark g <= t)
/// holding most border pixels is the background. Ties: the class with fewer
/// pixels in the whole image is the object.
ObjectPolarity borderPolarity(const cv::Mat1b& gray, int t, const std::vector<int>& hist) {
  long bright = 0, total = 0;
  auto count = [&](const uchar* p, int len, int stride) {
    for (int i = 0; i < len; ++i) bright += p[static_cast<std::ptrdiff_t>(i) * stride] > t;
    total += len;
  };
  const int stride = static_cast<int>(gray.step1());
  count(gray.ptr<uchar>(0), gray.cols, 1);
  if (gray.rows > 1) count(gray.ptr<uchar>(gray.rows - 1), gray.cols, 1);
  if (gray.rows > 2) {
    count(gray.ptr<uchar>(1), gray.rows - 2, stride);
    if (gray.cols > 1) count(gray.ptr<uchar>(1) + gray.cols - 1, gray.rows - 2, stride);
  }
  const long dark = total - bright;
  if (bright != dark) return bright > dark ? ObjectPolarity::DarkObject : ObjectPolarity::BrightObject;
  long img_bright = 0, img_total = 0;
  for (int i = 0; i < 256; ++i) {
    img_total += hist[static_cast<std::size_t>(i)];
    if (i > t) img_bright += hist[static_cast<std::size_t>(i)];
  }
  return img_bright <= img_total - img_bright ? ObjectPolarity::BrightObject : ObjectPolarity::DarkObject;
}

}  // namespace

BinarizationResult binarize(const cv::Mat& image, const BinarizationParams& params) {
  BinarizationResult r;
  r.method = toString(params.threshold_method);
  const cv::Mat1b gray = toGray8(image);
  if (gray.empty()) {
    r.histogram.assign(256, 0);
    r.smoothed_histogram.assign(256, 0.0);
    r.message = "empty image";
    return r;
  }
  r.histogram = grayHistogram(gray);
  ValleyAnalysis va = analyzeValley(r.histogram, params);
  r.bimodal = va.bimodal;
  r.mode_low = va.mode_low;
  r.mode_high = va.mode_high;
  r.smoothing_iterations = va.iterations;
  r.smoothed_histogram = std::move(va.smoothed);
  switch (params.threshold_method) {
    case ThresholdMethod::Valley:
      if (va.bimodal) {
        r.threshold = va.threshold;
      } else {
        r.threshold = otsuThreshold(r.histogram);
        r.fallback = true;
        r.method = "otsu (valley fallback: not bimodal)";
      }
      break;
    case ThresholdMethod::Otsu: r.threshold = otsuThreshold(r.histogram); break;
    case ThresholdMethod::Manual: r.threshold = std::clamp(params.manual_threshold, 0, 255); break;
  }
  r.message = va.bimodal ? "bimodal histogram" : "histogram not bimodal: " + va.message;
  r.polarity = params.polarity == ObjectPolarity::Auto ? borderPolarity(gray, r.threshold, r.histogram)
                                                       : params.polarity;
  cv::threshold(gray, r.mask, r.threshold, 255,
                r.polarity == ObjectPolarity::BrightObject ? cv::THRESH_BINARY : cv::THRESH_BINARY_INV);
  return r;
}

}  // namespace gw
