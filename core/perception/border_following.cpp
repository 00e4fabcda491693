#include "perception/border_following.hpp"

#include <cstring>
#include <utility>

#include "common/vector_loop.hpp"
#include "perception/chain_code.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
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

GW_VECTOR_LOOP void toZeroOne(const uchar* src, schar* dst, int n) {
  for (int i = 0; i < n; ++i) dst[i] = static_cast<schar>(src[i] != 0);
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

  void load(const cv::Mat1b& mask) {
    step = mask.cols + 2;
    const std::size_t n = static_cast<std::size_t>(step) * static_cast<std::size_t>(mask.rows + 2);
    pixels.resize(n);
    owner.resize(n);
    std::memset(pixels.data(), 0, static_cast<std::size_t>(step));
    std::memset(pixels.data() + n - static_cast<std::size_t>(step), 0, static_cast<std::size_t>(step));
    for (int v = 0; v < mask.rows; ++v) {
      schar* row = pixels.data() + static_cast<std::ptrdiff_t>(v + 1) * step;
      row[0] = 0;
      row[step - 1] = 0;
      toZeroOne(mask.ptr<uchar>(v), row + 1, mask.cols);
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
    for (int u = 1; u < end; ++u) {
      u = skipEqual(row, u, end, prev);
      if (u >= end) break;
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
