#include "perception/binarization.hpp"

#include <algorithm>
#include <array>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "common/vector_loop.hpp"

namespace gw {

namespace {
/// Releases `m` if its buffer is shared, so that writing into it cannot
/// change data somebody else holds.
void unshare(cv::Mat& m) {
  if (m.u && m.u->refcount > 1) m.release();
}

/// An 8-bit buffer of `size` from a small per-thread pool: a pooled buffer is
/// handed out again only when nobody but the pool references it any more.
/// Fresh image-sized allocations are very slow in some environments (mmap and
/// page faults on every call: ~1 ms per 300 KB buffer measured in the project's
/// sandbox), so perceive() in a loop would otherwise pay them every frame.
cv::Mat recycledBuffer(cv::Size size) {
  constexpr std::size_t kPoolSize = 6;
  thread_local std::vector<cv::Mat> pool;
  for (const cv::Mat& m : pool)
    if (m.u && m.u->refcount == 1 && m.size() == size) return m;
  cv::Mat fresh(size, CV_8UC1);
  if (pool.size() < kPoolSize) {
    pool.push_back(fresh);
  } else {
    for (cv::Mat& m : pool)
      if (m.u && m.u->refcount == 1) {  // idle, of another size: replace it
        m = fresh;
        break;
      }
  }
  return fresh;
}

/// Makes `m` an unshared 8-bit buffer of `size` (reused, pooled or new).
void prepare(cv::Mat1b& m, cv::Size size) {
  unshare(m);
  if (m.empty() || m.size() != size) m = recycledBuffer(size);
}

// The same as cv::threshold(THRESH_BINARY / _INV, maxval 255) on 8 bits, without
// OpenCV's thread pool: for a lab image (0.3 MB) waking its worker costs more than the
// comparison itself. Compiled for AVX2 as well (chosen at run time).
GW_VECTOR_LOOP void thresholdRow(const uchar* src, uchar* dst, int n, uchar t, uchar above, uchar below) {
  for (int i = 0; i < n; ++i) dst[i] = src[i] > t ? above : below;
}

void thresholdInto(const cv::Mat1b& gray, int threshold, bool bright, cv::Mat1b& mask) {
  const uchar above = bright ? 255 : 0, below = bright ? 0 : 255;
  if (threshold < 0 || threshold > 254) {  // every pixel on one side
    mask.setTo(threshold < 0 ? above : below);
    return;
  }
  const auto t = static_cast<uchar>(threshold);
  if (gray.isContinuous() && mask.isContinuous()) {
    thresholdRow(gray.ptr<uchar>(0), mask.ptr<uchar>(0), static_cast<int>(gray.total()), t, above, below);
    return;
  }
  for (int r = 0; r < gray.rows; ++r)
    thresholdRow(gray.ptr<uchar>(r), mask.ptr<uchar>(r), gray.cols, t, above, below);
}
}  // namespace

void convertToGray8(const cv::Mat& image, cv::Mat1b& out) {
  if (image.empty()) {
    out.release();
    return;
  }
  if (image.type() == CV_8UC1) {
    out = image;  // no copy
    return;
  }
  if (out.data == image.data) out.release();
  prepare(out, image.size());
  cv::Mat src = image;
  if (src.depth() != CV_8U) {
    // Min-max rescale (over all channels) to 0-255.
    double lo = 0, hi = 0;
    cv::minMaxLoc(src.reshape(1), &lo, &hi);
    const double scale = hi > lo ? 255.0 / (hi - lo) : 0.0;
    cv::Mat u8;
    src.convertTo(u8, CV_8U, scale, -lo * scale);
    src = u8;
  }
  if (src.channels() == 1)
    out = src;
  else if (src.channels() == 3)
    cv::cvtColor(src, out, cv::COLOR_BGR2GRAY);
  else if (src.channels() == 4)
    cv::cvtColor(src, out, cv::COLOR_BGRA2GRAY);
  else
    cv::extractChannel(src, out, 0);
}

cv::Mat1b convertToGray8(const cv::Mat& image) {
  cv::Mat1b out;
  convertToGray8(image, out);
  return out;
}

std::vector<int> grayHistogram(const cv::Mat1b& gray, int step) {
  step = std::max(1, step);
  // Four interleaved sub-histograms avoid store-to-load stalls on runs of equal pixels.
  std::array<std::array<int, 256>, 4> h{};
  for (int r = 0; r < gray.rows; r += step) {
    const uchar* p = gray.ptr<uchar>(r);
    int c = 0;
    if (step == 1) {
      for (; c + 4 <= gray.cols; c += 4) {
        ++h[0][p[c]];
        ++h[1][p[c + 1]];
        ++h[2][p[c + 2]];
        ++h[3][p[c + 3]];
      }
    } else {
      const int s4 = 4 * step;
      for (; c + 3 * step < gray.cols; c += s4) {
        ++h[0][p[c]];
        ++h[1][p[c + step]];
        ++h[2][p[c + 2 * step]];
        ++h[3][p[c + 3 * step]];
      }
    }
    for (; c < gray.cols; c += step) ++h[0][p[c]];
  }
  std::vector<int> out(256);
  for (int i = 0; i < 256; ++i) out[static_cast<std::size_t>(i)] = h[0][i] + h[1][i] + h[2][i] + h[3][i];
  return out;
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

void binarizeInto(const cv::Mat& image, const BinarizationParams& params, BinarizationResult& r) {
  r.method = toString(params.threshold_method);
  r.threshold = -1;
  r.bimodal = r.fallback = false;
  r.smoothing_iterations = 0;
  r.mode_low = r.mode_high = -1;
  r.polarity = ObjectPolarity::BrightObject;
  convertToGray8(image, r.gray);
  if (r.gray.empty()) {
    r.mask.release();
    r.histogram.assign(256, 0);
    r.smoothed_histogram.assign(256, 0.0);
    r.message = "empty image";
    return;
  }
  chooseThreshold(r.gray, params, r);
  if (r.mask.data == image.data) r.mask.release();
  prepare(r.mask, r.gray.size());
  thresholdInto(r.gray, r.threshold, r.polarity == ObjectPolarity::BrightObject, r.mask);
}

void chooseThreshold(const cv::Mat1b& gray, const BinarizationParams& params, BinarizationResult& r) {
  r.method = toString(params.threshold_method);
  r.fallback = false;
  r.histogram = grayHistogram(gray, params.histogram_step_px);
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
    case ThresholdMethod::Otsu:
      r.threshold = otsuThreshold(r.histogram);
      break;
    case ThresholdMethod::Manual:
      r.threshold = std::clamp(params.manual_threshold, 0, 255);
      break;
  }
  r.message = va.bimodal ? "bimodal histogram" : "histogram not bimodal: " + va.message;
  r.polarity = params.polarity == ObjectPolarity::Auto ? borderPolarity(gray, r.threshold, r.histogram)
                                                       : params.polarity;
}

void thresholdGray(const cv::Mat1b& gray, int threshold, ObjectPolarity polarity, cv::Mat1b& mask) {
  if (mask.data == gray.data) mask.release();
  prepare(mask, gray.size());
  thresholdInto(gray, threshold, polarity == ObjectPolarity::BrightObject, mask);
}

BinarizationResult binarize(const cv::Mat& image, const BinarizationParams& params) {
  BinarizationResult r;
  binarizeInto(image, params, r);
  return r;
}

}  // namespace gw
