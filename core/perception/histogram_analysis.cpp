#include "perception/histogram_analysis.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "common/vector_loop.hpp"
#include "perception/binarization.hpp"

namespace gw {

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

// kBlock passes at once: the 3-tap mean with replicated edge bins applied
// kBlock times equals one convolution with [1 1 1]^(*kBlock) / 3^kBlock (the
// trinomial coefficients) of the histogram extended by mirror symmetry
// (h[-1-i] = h[i]).
constexpr int kBlock = 16, kTaps = 2 * kBlock + 1;

/// Coefficients of `passes` (<= kBlock) 3-tap means in one kernel, centred in
/// kTaps entries (zero beyond +-passes).
std::array<float, kTaps> passKernel(int passes) {
  std::array<double, kTaps> c{};
  c[0] = 1;
  for (int p = 0; p < passes; ++p)
    for (int i = 2 * p + 2; i >= 0; --i)
      c[static_cast<std::size_t>(i)] =
          (c[static_cast<std::size_t>(i)] + (i >= 1 ? c[static_cast<std::size_t>(i - 1)] : 0) +
           (i >= 2 ? c[static_cast<std::size_t>(i - 2)] : 0)) /
          3.0;
  std::array<float, kTaps> kern{};
  for (int i = 0; i <= 2 * passes; ++i)
    kern[static_cast<std::size_t>(kBlock - passes + i)] = static_cast<float>(c[static_cast<std::size_t>(i)]);
  return kern;
}

/// The histogram being smoothed by the valley method, with its mode count.
struct Smoother {
  int n = 0;
  std::vector<float> cur, tmp;
  std::array<Mode, 3> modes{};
  int count = 0;       ///< modes of `cur` (3 = more than two)
  int iterations = 0;  ///< passes applied

  explicit Smoother(const std::vector<int>& histogram)
      : n(static_cast<int>(histogram.size())),
        cur(histogram.begin(), histogram.end()),
        tmp(histogram.size()) {
    count = findModes(cur.data(), n, modes);
  }

  /// One 3-tap running mean [1 1 1]/3, edge bins replicated.
  void singlePass() {
    constexpr float third = 1.0f / 3.0f;
    const float* h = cur.data();
    float* t = tmp.data();
    t[0] = (2 * h[0] + h[1]) * third;
    if (n == 256) {  // fixed trip count: vectorized
      for (std::size_t i = 1; i < 255; ++i) t[i] = (h[i - 1] + h[i] + h[i + 1]) * third;
    } else {
      for (int i = 1; i + 1 < n; ++i) t[i] = (h[i - 1] + h[i] + h[i + 1]) * third;
    }
    t[n - 1] = (h[n - 2] + 2 * h[n - 1]) * third;
    cur.swap(tmp);
    ++iterations;
    count = modeCount(cur, modes);
  }

  /// `passes` (<= kBlock) passes of `src` as one convolution (256 bins) into `dst`. Most of
  /// the valley analysis's time (GW_VECTOR_LOOP: BM_ValleyAnalysis 9.6 us instead of 14.8).
  GW_VECTOR_LOOP static void convolve(const std::vector<float>& src, const std::array<float, kTaps>& kern,
                                      int passes, std::vector<float>& dst) {
    // Fixed sizes (256 bins) so that the compiler vectorizes the convolution.
    alignas(32) std::array<float, 256 + 2 * kBlock> pd{};
    alignas(32) std::array<float, 256> acc{};
    std::copy(src.begin(), src.end(), pd.begin() + kBlock);
    for (int i = 0; i < kBlock; ++i) {
      pd[static_cast<std::size_t>(kBlock - 1 - i)] = src[static_cast<std::size_t>(i)];
      pd[static_cast<std::size_t>(kBlock + 256 + i)] = src[static_cast<std::size_t>(255 - i)];
    }
    const float wc = kern[kBlock];
    for (std::size_t i = 0; i < 256; ++i) acc[i] = wc * pd[i + kBlock];
    for (auto j = static_cast<std::size_t>(kBlock - passes); j < static_cast<std::size_t>(kBlock); ++j) {
      const float w = kern[j];
      for (std::size_t i = 0; i < 256; ++i) acc[i] += w * (pd[i + j] + pd[i + kTaps - 1 - j]);
    }
    dst.assign(acc.begin(), acc.end());
  }

  /// Mode count of h (3 = more than two), modes into m.
  int modeCount(const std::vector<float>& h, std::array<Mode, 3>& m) const {
    return strictModeLowerBound(h.data(), n) > 2 ? 3 : findModes(h.data(), n, m);
  }

  /// Smooths until at most two modes remain or max_iterations passes are done. Modes are
  /// counted after each block of kBlock passes; in the block that reaches <= 2 modes the
  /// first such pass is found by bisection (8, 4, 2, 1 passes from the last state known to
  /// have more than two; the count only falls as the smoothing goes on).
  void run(int max_iterations) {
    static const std::array<std::array<float, kTaps>, 5> kernels = {
        passKernel(1), passKernel(2), passKernel(4), passKernel(8), passKernel(kBlock)};
    static_assert(kBlock == 16, "the bisection steps are 8, 4, 2, 1");
    while (count > 2 && iterations + kBlock <= max_iterations && n == 256) {
      convolve(cur, kernels[4], kBlock, tmp);
      std::array<Mode, 3> hi_modes{};
      const int c2 = modeCount(tmp, hi_modes);
      if (c2 > 2) {
        cur.swap(tmp);
        iterations += kBlock;
        count = c2;
        continue;
      }
      std::vector<float> hi = tmp, mid;
      int hi_count = c2, lo_pass = 0, hi_pass = kBlock;
      for (int k = 3; k >= 0; --k) {  // steps of 8, 4, 2, 1 passes from cur (lo_pass passes in)
        const int step = 1 << k;
        convolve(cur, kernels[static_cast<std::size_t>(k)], step, mid);
        std::array<Mode, 3> m{};
        const int c = modeCount(mid, m);
        if (c > 2) {
          cur.swap(mid);
          lo_pass += step;
        } else {
          hi.swap(mid);
          hi_count = c;
          hi_modes = m;
          hi_pass = lo_pass + step;
        }
      }
      cur.swap(hi);
      iterations += hi_pass;
      count = hi_count;
      modes = hi_modes;
      return;
    }
    while (count > 2 && iterations < max_iterations) singlePass();
  }
};

/// Threshold at the minimum strictly between the two modes (middle of a flat minimum) and the
/// bimodality test of the valley/peak ratio.
void valleyBetween(const std::array<Mode, 3>& modes, const BinarizationParams& params, ValleyAnalysis& a) {
  a.mode_low = modes[0].centre();
  a.mode_high = modes[1].centre();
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
}

}  // namespace

ValleyAnalysis analyzeValley(const std::vector<int>& histogram, const BinarizationParams& params) {
  ValleyAnalysis a;
  if (histogram.size() < 3) {
    a.smoothed.assign(histogram.begin(), histogram.end());
    a.message = "histogram too short";
    return a;
  }
  Smoother sm(histogram);
  sm.run(params.max_smoothing_iterations);
  a.iterations = sm.iterations;
  a.smoothed.assign(sm.cur.begin(), sm.cur.end());
  if (sm.count != 2) {
    a.message = sm.count > 2 ? "histogram still has more than two modes after " +
                                   std::to_string(a.iterations) + " smoothing passes"
                             : "histogram has " + std::to_string(sm.count) + " mode(s), not two";
    if (sm.count == 1) a.mode_low = sm.modes[0].centre();
    return a;
  }
  valleyBetween(sm.modes, params, a);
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

}  // namespace gw
