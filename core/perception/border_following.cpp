#include "perception/border_following.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

#include "perception/chain_code.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace gw {

namespace {

// Pixel values in the padded work image: 0 background, 1 foreground not yet on a
// followed border; a followed border pixel holds its border's mark (2..127), with
// the sign bit set when its east neighbour is background seen from that border
// (Suzuki's -NBD). Marks cycle as cv::findContours's do, so that the raster scan
// stops at the same pixels.
constexpr int kFirstMark = 2;
int nextMark(int mark) {
  mark = (mark + 1) & 127;
  return mark == 0 ? 3 : mark;
}

/// The row's foreground span from the non-zero bytes' bit mask `set` of pixels [i, i + 32).
inline void widenSpan(unsigned set, int i, int& first, int& last) {
  if (set == 0) return;
  if (last < 0) first = i + __builtin_ctz(set);
  last = i + 31 - __builtin_clz(set);
}

/// toZeroOne's tail (and its whole row without x86 vectors), pixel by pixel.
void toZeroOneTail(const uchar* src, schar* dst, int i, int n, int& first, int& last) {
  for (; i < n; ++i) {
    dst[i] = static_cast<schar>(src[i] != 0);
    if (src[i] != 0) {
      if (last < 0) first = i;
      last = i;
    }
  }
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define GW_ZERO_ONE_AVX2 1
/// toZeroOne with AVX2: 32 pixels a step.
[[gnu::target("avx2")]] void toZeroOneAvx2(const uchar* src, schar* dst, int n, int& first, int& last) {
  const __m256i zero = _mm256_setzero_si256(), one = _mm256_set1_epi8(1);
  int i = 0;
  for (; i + 32 <= n; i += 32) {
    const __m256i z = _mm256_cmpeq_epi8(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(src + i)), zero);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + i), _mm256_andnot_si256(z, one));
    widenSpan(~static_cast<unsigned>(_mm256_movemask_epi8(z)), i, first, last);
  }
  toZeroOneTail(src, dst, i, n, first, last);
}
#endif

/// dst[i] = src[i] != 0 for i in [0, n); returns the first and last i with src[i] != 0
/// ({n, -1} when none): the row's foreground span, found in the same pass.
std::pair<int, int> toZeroOne(const uchar* src, schar* dst, int n) {
  int first = n, last = -1;
#if GW_ZERO_ONE_AVX2
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) {
    toZeroOneAvx2(src, dst, n, first, last);
    return {first, last};
  }
#endif
  int i = 0;
#if defined(__SSE2__)
  const __m128i zero = _mm_setzero_si128(), one = _mm_set1_epi8(1);
  for (; i + 16 <= n; i += 16) {
    const __m128i z = _mm_cmpeq_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(src + i)), zero);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + i), _mm_andnot_si128(z, one));
    widenSpan(static_cast<unsigned>(_mm_movemask_epi8(z) ^ 0xFFFF) & 0xFFFFu, i, first, last);
  }
#endif
  toZeroOneTail(src, dst, i, n, first, last);
  return {first, last};
}

/// First index in [u, end) whose value differs from `value` (end if none).
int skipEqual(const schar* row, int u, int end, schar value) {
#if defined(__SSE2__)
  const __m128i v = _mm_set1_epi8(value);
  auto equal = [&](int at) {
    return _mm_cmpeq_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(row + at)), v);
  };
  // 64 bytes a test while nothing differs (the long runs of a mask's rows).
  for (; u + 64 <= end; u += 64) {
    const __m128i all =
        _mm_and_si128(_mm_and_si128(equal(u), equal(u + 16)), _mm_and_si128(equal(u + 32), equal(u + 48)));
    if (_mm_movemask_epi8(all) != 0xFFFF) break;
  }
  for (; u + 16 <= end; u += 16) {
    const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + u));
    const int differ = _mm_movemask_epi8(_mm_cmpeq_epi8(a, v)) ^ 0xFFFF;
    if (differ != 0) return u + __builtin_ctz(static_cast<unsigned>(differ));
  }
#endif
  while (u < end && row[u] == value) ++u;
  return u;
}

struct Border {
  bool hole = false;
  int parent = -1;  ///< outer border enclosing a hole (index in found order), -1 for outer borders
  std::vector<cv::Point> points;
};

/// The padded 0/1 copy of the mask and, for every followed border pixel, the
/// index of the border that marked it last (Suzuki's "last encountered border").
struct WorkImage {
  int step = 0;
  std::vector<schar> pixels;
  std::vector<int> owner;  ///< read only where `pixels` holds a mark
  /// Per image row v: the padded columns [span_lo[v], span_hi[v]] hold every foreground
  /// pixel of the row (span_lo > span_hi: none). Following a border rewrites foreground
  /// pixels only (with marks, never 0), so the pixels outside stay 0 and the raster scan
  /// needs to look at the span and the pixel after it only.
  std::vector<int> span_lo, span_hi;

  void load(const cv::Mat1b& mask) {
    step = mask.cols + 2;
    const std::size_t n = static_cast<std::size_t>(step) * static_cast<std::size_t>(mask.rows + 2);
    pixels.resize(n);
    owner.resize(n);
    std::memset(pixels.data(), 0, static_cast<std::size_t>(step));
    std::memset(pixels.data() + n - static_cast<std::size_t>(step), 0, static_cast<std::size_t>(step));
    span_lo.resize(static_cast<std::size_t>(mask.rows));
    span_hi.resize(static_cast<std::size_t>(mask.rows));
    for (int v = 0; v < mask.rows; ++v) {
      schar* row = pixels.data() + static_cast<std::ptrdiff_t>(v + 1) * step;
      row[0] = 0;
      row[step - 1] = 0;
      const auto [first, last] = toZeroOne(mask.ptr<uchar>(v), row + 1, mask.cols);
      span_lo[static_cast<std::size_t>(v)] = first + 1;  // padded columns
      span_hi[static_cast<std::size_t>(v)] = last + 1;
    }
  }
};

/// Follows the border that starts at padded offset `start` (image point `pt`),
/// marking its pixels with `mark` and recording `id` as their owner (Suzuki's
/// steps 3.1-3.5). Outer borders search the first neighbour clockwise from the
/// west, holes from the east.
void follow(WorkImage& w, std::ptrdiff_t start, cv::Point pt, bool hole, int mark, int id,
            std::vector<cv::Point>& out) {
  schar* img = w.pixels.data();
  int* owner = w.owner.data();
  std::ptrdiff_t delta[8];
  for (int k = 0; k < 8; ++k) delta[k] = kChainDu[k] + static_cast<std::ptrdiff_t>(kChainDv[k]) * w.step;
  const auto right = static_cast<schar>(mark | 0x80), left = static_cast<schar>(mark);

  const int from = hole ? 0 : 4;
  int s = from;
  std::ptrdiff_t first = start;
  do {
    s = (s - 1) & 7;
    first = start + delta[s];
  } while (img[first] == 0 && s != from);
  if (s == from) {  // a lone pixel
    img[start] = right;
    owner[start] = id;
    out.push_back(pt);
    return;
  }
  std::ptrdiff_t here = start;
  for (;;) {
    // Counter-clockwise from the neighbour we came from: the first non-zero one.
    std::ptrdiff_t next = here;
    for (int k = 0; k < 8; ++k) {
      ++s;
      next = here + delta[s & 7];
      if (img[next] != 0) break;
    }
    // Past direction 8 (east again): the east neighbour was examined and is background.
    const bool east_is_background = s > 8;
    s &= 7;
    if (east_is_background) {
      img[here] = right;
      owner[here] = id;
    } else if (img[here] == 1) {
      img[here] = left;
      owner[here] = id;
    }
    out.push_back(pt);
    pt.x += kChainDu[s];
    pt.y += kChainDv[s];
    if (next == start && here == first) break;
    here = next;
    s = (s + 4) & 7;
  }
}

/// cv::findContours's order: outer borders last-found first, each followed by its
/// holes, last-found first (both lists are built by inserting at their head).
void emitInOpenCvOrder(std::vector<Border>& found, std::vector<std::vector<cv::Point>>& contours,
                       std::vector<cv::Vec4i>& hierarchy) {
  std::vector<std::vector<int>> holes(found.size());
  std::vector<int> outers;
  for (int i = static_cast<int>(found.size()) - 1; i >= 0; --i) {
    if (found[static_cast<std::size_t>(i)].hole)
      holes[static_cast<std::size_t>(found[static_cast<std::size_t>(i)].parent)].push_back(i);
    else
      outers.push_back(i);
  }
  contours.clear();
  hierarchy.clear();
  contours.reserve(found.size());
  hierarchy.reserve(found.size());
  int previous_outer = -1;
  for (const int o : outers) {
    const int at = static_cast<int>(contours.size());
    if (previous_outer >= 0) hierarchy[static_cast<std::size_t>(previous_outer)][0] = at;
    contours.push_back(std::move(found[static_cast<std::size_t>(o)].points));
    const auto& hs = holes[static_cast<std::size_t>(o)];
    hierarchy.emplace_back(-1, previous_outer, hs.empty() ? -1 : at + 1, -1);
    for (std::size_t k = 0; k < hs.size(); ++k) {
      const int h = static_cast<int>(contours.size());
      contours.push_back(std::move(found[static_cast<std::size_t>(hs[k])].points));
      hierarchy.emplace_back(k + 1 < hs.size() ? h + 1 : -1, k > 0 ? h - 1 : -1, -1, at);
    }
    previous_outer = at;
  }
}

}  // namespace

void followBorders(const cv::Mat1b& mask, std::vector<std::vector<cv::Point>>& contours,
                   std::vector<cv::Vec4i>& hierarchy) {
  contours.clear();
  hierarchy.clear();
  if (mask.empty()) return;
  thread_local WorkImage w;
  w.load(mask);
  std::vector<Border> found;
  int mark = kFirstMark;
  const int end = mask.cols + 1;  // the padding column on the right is never a start
  for (int v = 1; v <= mask.rows; ++v) {
    schar* row = w.pixels.data() + static_cast<std::ptrdiff_t>(v) * w.step;
    schar prev = 0;
    int last_border_u = 0;  // last marked pixel met on this row (0: the frame)
    // Outside the row's foreground span every pixel is 0 (WorkImage::span_lo): the scan
    // from column 1 would skip them with prev = 0 and stop after the span's next pixel.
    const int span_lo = w.span_lo[static_cast<std::size_t>(v - 1)];
    const int span_end = std::min(end, w.span_hi[static_cast<std::size_t>(v - 1)] + 2);
    for (int u = span_lo; u < span_end; ++u) {
      u = skipEqual(row, u, span_end, prev);
      if (u >= span_end) break;
      const schar p = row[u];
      const bool outer_start = prev == 0 && p == 1;
      const bool hole_start = !outer_start && p == 0 && prev >= 1;
      if (!outer_start && !hole_start) {
        prev = p;
        if (p != 0 && p != 1) last_border_u = u;
        continue;
      }
      if (hole_start && prev != 1) last_border_u = u - 1;
      const int start_u = hole_start ? u - 1 : u;
      Border b;
      b.hole = hole_start;
      if (hole_start) {
        const int beside = w.owner[static_cast<std::size_t>(row - w.pixels.data() + last_border_u)];
        const Border& o = found[static_cast<std::size_t>(beside)];
        b.parent = o.hole ? o.parent : beside;
      }
      follow(w, row - w.pixels.data() + start_u, {start_u - 1, v - 1}, hole_start, mark,
             static_cast<int>(found.size()), b.points);
      found.push_back(std::move(b));
      mark = nextMark(mark);
      last_border_u = start_u;
      prev = row[u];
    }
  }
  emitInOpenCvOrder(found, contours, hierarchy);
  // Kept for the next frame of the same size, unless large (5 bytes a pixel).
  constexpr std::size_t kKeepPixels = std::size_t{2048} * 2048;
  if (w.pixels.size() > kKeepPixels) w = WorkImage();
}

}  // namespace gw
