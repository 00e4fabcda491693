#include "perception/binarization.hpp"

#include <algorithm>
#include <array>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"

namespace gw {

std::string toString(ThresholdMethod m) {
  switch (m) {
    case ThresholdMethod::Valley:
      return "valley";
    case ThresholdMethod::Otsu:
      return "otsu";
    case ThresholdMethod::Manual:
      return "manual";
  }
  return "valley";
}

std::string toString(ObjectPolarity p) {
  switch (p) {
    case ObjectPolarity::Auto:
      return "auto";
    case ObjectPolarity::DarkObject:
      return "dark_object";
    case ObjectPolarity::BrightObject:
      return "bright_object";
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

struct Mode {
  int lo, hi;  // maximal run of equal bins
  int centre() const { return (lo + hi) / 2; }
};

/// Modes: maximal runs of equal bins strictly higher than both neighbouring
/// bins (a run touching an end of the histogram only needs its inner
/// neighbour); a completely flat histogram has none. Computed from the signs
/// of the differences: a mode is a '+' followed (zeros skipped) by a '-', a
/// leading '-' or a trailing '+'. Stops counting after 3.
int findModes(const float* h, int n, std::array<Mode, 3>& modes) {
  int count = 0;
  int last_sign = 0, last_pos = -1;  // last non-zero difference sign and its index
  for (int i = 0; i + 1 < n; ++i) {
    const float d = h[i + 1] - h[i];
    if (d == 0) continue;
    const int sgn = d > 0 ? 1 : -1;
    if (sgn < 0 && last_sign >= 0) {
      // Leading '-' (last_sign == 0): mode [0, i]; '+' then '-': mode [last_pos + 1, i].
      if (count < 3) modes[static_cast<std::size_t>(count)] = {last_sign == 0 ? 0 : last_pos + 1, i};
      if (++count > 2) return count;
    }
    last_sign = sgn;
    last_pos = i;
  }
  if (last_sign > 0) {
    if (count < 3) modes[static_cast<std::size_t>(count)] = {last_pos + 1, n - 1};
    ++count;
  }
  return count;
}

/// A lower bound of findModes() without branches: the number of strict
/// '+' '-' adjacencies of the differences (each is a distinct mode).
int strictModeLowerBound(const float* h, int n) {
  int c = 0;
  if (n == 256) {  // fixed trip count: vectorized
    for (std::size_t i = 1; i < 255; ++i) c += (h[i] > h[i - 1]) & (h[i] > h[i + 1]);
    return c;
  }
  for (int i = 1; i + 1 < n; ++i) c += (h[i] > h[i - 1]) & (h[i] > h[i + 1]);
  return c;
}

}  // namespace

ValleyAnalysis analyzeValley(const std::vector<int>& histogram, const BinarizationParams& params) {
  ValleyAnalysis a;
  const int n = static_cast<int>(histogram.size());
  if (n < 3) {
    a.smoothed.assign(histogram.begin(), histogram.end());
    a.message = "histogram too short";
    return a;
  }
  std::vector<float> cur(histogram.begin(), histogram.end()), tmp(static_cast<std::size_t>(n));
  std::array<Mode, 3> modes{};
  int count = findModes(cur.data(), n, modes);
  constexpr float third = 1.0f / 3.0f;
  auto singlePass = [&] {
    const float* h = cur.data();
    float* t = tmp.data();
    t[0] = (2 * h[0] + h[1]) * third;  // edge bin replicated
    if (n == 256) {                    // fixed trip count: vectorized
      for (std::size_t i = 1; i < 255; ++i) t[i] = (h[i - 1] + h[i] + h[i + 1]) * third;
    } else {
      for (int i = 1; i + 1 < n; ++i) t[i] = (h[i - 1] + h[i] + h[i + 1]) * third;
    }
    t[n - 1] = (h[n - 2] + 2 * h[n - 1]) * third;
    cur.swap(tmp);
    ++a.iterations;
  };
  auto countModes = [&] {
    return strictModeLowerBound(cur.data(), n) > 2 ? 3 : findModes(cur.data(), n, modes);
  };
  // kBlock passes at once: the 3-tap mean with replicated edge bins applied
  // kBlock times equals one convolution with [1 1 1]^(*kBlock) / 3^kBlock (the
  // trinomial coefficients) of the histogram extended by mirror symmetry
  // (h[-1-i] = h[i]). Modes are counted after each block; when a block reaches
  // <= 2 modes it is redone pass by pass so that the first pass with <= 2 modes
  // is found.
  constexpr int kBlock = 16, kTaps = 2 * kBlock + 1;
  std::array<float, kTaps> kern{};
  {
    std::array<double, kTaps> c{};
    c[0] = 1;
    for (int p = 0; p < kBlock; ++p)
      for (int i = 2 * p + 2; i >= 0; --i)
        c[static_cast<std::size_t>(i)] =
            (c[static_cast<std::size_t>(i)] + (i >= 1 ? c[static_cast<std::size_t>(i - 1)] : 0) +
             (i >= 2 ? c[static_cast<std::size_t>(i - 2)] : 0)) /
            3.0;
    for (int i = 0; i < kTaps; ++i)
      kern[static_cast<std::size_t>(i)] = static_cast<float>(c[static_cast<std::size_t>(i)]);
  }
  // Fixed sizes (256 bins) so that the compiler vectorizes the convolution.
  alignas(32) std::array<float, 256 + 2 * kBlock> pd{};
  alignas(32) std::array<float, 256> acc{};
  while (count > 2 && a.iterations + kBlock <= params.max_smoothing_iterations && n == 256) {
    std::copy(cur.begin(), cur.end(), pd.begin() + kBlock);
    for (int i = 0; i < kBlock; ++i) {
      pd[static_cast<std::size_t>(kBlock - 1 - i)] = cur[static_cast<std::size_t>(i)];
      pd[static_cast<std::size_t>(kBlock + 256 + i)] = cur[static_cast<std::size_t>(255 - i)];
    }
    const float wc = kern[kBlock];
    for (std::size_t i = 0; i < 256; ++i) acc[i] = wc * pd[i + kBlock];
    for (std::size_t j = 0; j < static_cast<std::size_t>(kBlock); ++j) {
      const float w = kern[j];
      for (std::size_t i = 0; i < 256; ++i) acc[i] += w * (pd[i + j] + pd[i + kTaps - 1 - j]);
    }
    float* t = tmp.data();
    std::copy(acc.begin(), acc.end(), t);
    if (strictModeLowerBound(t, n) > 2) {  // certainly still > 2 modes
      cur.swap(tmp);
      a.iterations += kBlock;
      continue;
    }
    std::array<Mode, 3> m2{};
    const int c2 = findModes(t, n, m2);
    if (c2 > 2) {
      cur.swap(tmp);
      a.iterations += kBlock;
      count = c2;
      modes = m2;
      continue;
    }
    // Redo this block pass by pass from `cur`.
    for (int k = 0; k < kBlock && count > 2; ++k) {
      singlePass();
      count = countModes();
    }
    break;
  }
  while (count > 2 && a.iterations < params.max_smoothing_iterations) {
    singlePass();
    count = countModes();
  }
  a.smoothed.assign(cur.begin(), cur.end());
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
    if (v < h[static_cast<std::size_t>(best_lo)])
      best_lo = best_hi = i;
    else if (v == h[static_cast<std::size_t>(best_lo)] && best_hi == i - 1)
      best_hi = i;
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
  const cv::Mat1b& gray = r.gray;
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
  if (r.mask.data == image.data) r.mask.release();
  prepare(r.mask, gray.size());
  cv::threshold(gray, r.mask, r.threshold, 255,
                r.polarity == ObjectPolarity::BrightObject ? cv::THRESH_BINARY : cv::THRESH_BINARY_INV);
}

BinarizationResult binarize(const cv::Mat& image, const BinarizationParams& params) {
  BinarizationResult r;
  binarizeInto(image, params, r);
  return r;
}

}  // namespace gw
