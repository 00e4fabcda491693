#include "gif_reader.hpp"

#include <cstdint>
#include <fstream>
#include <iterator>
#include <vector>

namespace gw::test {

cv::Mat1b readGifGray(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t p = 0;
  auto need = [&](std::size_t n) { return p + n <= b.size(); };
  auto u16 = [&](std::size_t at) { return static_cast<int>(b[at] | (b[at + 1] << 8)); };
  if (!need(13) || b[0] != 'G' || b[1] != 'I' || b[2] != 'F') return {};
  const int sw = u16(6), sh = u16(8), flags = b[10];
  p = 13;
  std::vector<std::uint8_t> palette;  // gray per index
  auto readTable = [&](int fl) {
    const int n = 1 << ((fl & 7) + 1);
    if (!need(static_cast<std::size_t>(3 * n))) return false;
    palette.assign(static_cast<std::size_t>(n), 0);
    for (int i = 0; i < n; ++i)
      palette[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(
          (299 * b[p + 3 * i] + 587 * b[p + 3 * i + 1] + 114 * b[p + 3 * i + 2]) / 1000);
    p += static_cast<std::size_t>(3 * n);
    return true;
  };
  if ((flags & 0x80) && !readTable(flags)) return {};
  while (need(1)) {
    const std::uint8_t tag = b[p++];
    if (tag == 0x21) {  // extension: label + sub-blocks
      if (!need(1)) return {};
      ++p;
      while (need(1) && b[p]) p += 1 + b[p];
      ++p;
      continue;
    }
    if (tag != 0x2C || !need(9)) return {};
    const int x0 = u16(p), y0 = u16(p + 2), w = u16(p + 4), h = u16(p + 6), lf = b[p + 8];
    p += 9;
    if ((lf & 0x80) && !readTable(lf)) return {};
    const bool interlaced = lf & 0x40;
    if (!need(1)) return {};
    const int min_code = b[p++];
    std::vector<std::uint8_t> data;
    while (need(1) && b[p]) {
      const std::size_t n = b[p];
      if (!need(n + 1)) return {};
      data.insert(data.end(), b.begin() + static_cast<long>(p + 1), b.begin() + static_cast<long>(p + 1 + n));
      p += 1 + n;
    }
    // LZW decode.
    std::vector<std::uint8_t> idx;
    idx.reserve(static_cast<std::size_t>(w * h));
    const int clear = 1 << min_code, eoi = clear + 1;
    std::vector<std::vector<std::uint8_t>> dict;
    auto resetDict = [&] {
      dict.assign(static_cast<std::size_t>(clear + 2), {});
      for (int i = 0; i < clear; ++i) dict[static_cast<std::size_t>(i)] = {static_cast<std::uint8_t>(i)};
    };
    resetDict();
    int size = min_code + 1, prev = -1;
    std::size_t bit = 0;
    while (bit + static_cast<std::size_t>(size) <= data.size() * 8) {
      int code = 0;
      for (int i = 0; i < size; ++i, ++bit) code |= ((data[bit >> 3] >> (bit & 7)) & 1) << i;
      if (code == clear) {
        resetDict();
        size = min_code + 1;
        prev = -1;
        continue;
      }
      if (code == eoi) break;
      std::vector<std::uint8_t> entry;
      if (code < static_cast<int>(dict.size())) {
        entry = dict[static_cast<std::size_t>(code)];
        if (prev >= 0) {
          auto e = dict[static_cast<std::size_t>(prev)];
          e.push_back(entry[0]);
          dict.push_back(e);
        }
      } else if (prev >= 0) {
        entry = dict[static_cast<std::size_t>(prev)];
        entry.push_back(entry[0]);
        dict.push_back(entry);
      } else {
        return {};
      }
      idx.insert(idx.end(), entry.begin(), entry.end());
      prev = code;
      if (static_cast<int>(dict.size()) == (1 << size) && size < 12) ++size;
    }
    cv::Mat1b img(std::max(sh, y0 + h), std::max(sw, x0 + w), palette.empty() ? 0 : palette[0]);
    std::vector<int> rows;
    if (interlaced) {
      for (int start : {0, 4, 2, 1})
        for (int y = start; y < h; y += (start == 0 ? 8 : start == 4 ? 8 : start == 2 ? 4 : 2)) rows.push_back(y);
    } else {
      for (int y = 0; y < h; ++y) rows.push_back(y);
    }
    for (std::size_t r = 0; r < rows.size(); ++r)
      for (int x = 0; x < w; ++x) {
        const std::size_t k = r * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
        const std::uint8_t v = k < idx.size() && idx[k] < palette.size() ? palette[idx[k]] : 0;
        img(y0 + rows[r], x0 + x) = v;
      }
    return img;
  }
  return {};
}

}  // namespace gw::test
