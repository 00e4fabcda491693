#include "support/gif_reader.hpp"

#include <cstdint>
#include <fstream>
#include <iterator>
#include <vector>

namespace gw::test {
namespace {

struct Reader {
  const std::vector<std::uint8_t>& b;
  std::size_t pos = 0;
  bool ok = true;
  std::uint8_t u8() {
    if (pos >= b.size()) {
      ok = false;
      return 0;
    }
    return b[pos++];
  }
  int u16() {
    const int lo = u8();
    return lo | (u8() << 8);
  }
  void skip(std::size_t n) {
    if (pos + n > b.size())
      ok = false, pos = b.size();
    else
      pos += n;
  }
};

}  // namespace

cv::Mat1b readGifGray(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  Reader r{bytes};
  if (bytes.size() < 13 || bytes[0] != 'G' || bytes[1] != 'I' || bytes[2] != 'F') return {};
  r.skip(6);
  const int W = r.u16(), H = r.u16();
  const int packed = r.u8();
  r.skip(2);
  std::vector<std::uint8_t> global, palette;
  auto readTable = [&](int flags, std::vector<std::uint8_t>& t) {
    const int n = 3 * (1 << ((flags & 7) + 1));
    t.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) t[static_cast<std::size_t>(i)] = r.u8();
  };
  if (packed & 0x80) readTable(packed, global);
  if (W <= 0 || H <= 0 || W > 20000 || H > 20000) return {};
  while (r.ok) {
    const int tag = r.u8();
    if (tag == 0x21) {  // extension: label + sub-blocks
      r.u8();
      for (int len = r.u8(); r.ok && len > 0; len = r.u8()) r.skip(static_cast<std::size_t>(len));
    } else if (tag == 0x2C) {
      const int left = r.u16(), top = r.u16(), w = r.u16(), h = r.u16();
      const int ip = r.u8();
      palette = global;
      if (ip & 0x80) readTable(ip, palette);
      const bool interlaced = (ip & 0x40) != 0;
      const int min_code = r.u8();
      if (!r.ok || min_code < 1 || min_code > 11 || palette.empty()) return {};
      std::vector<std::uint8_t> data;
      for (int len = r.u8(); r.ok && len > 0; len = r.u8())
        for (int i = 0; i < len; ++i) data.push_back(r.u8());
      // LZW decoding, codes LSB first.
      const int clear = 1 << min_code, eoi = clear + 1;
      std::vector<int> prefix(4096, -1), suffix(4096, 0), length(4096, 0);
      for (int i = 0; i < clear; ++i)
        suffix[static_cast<std::size_t>(i)] = i, length[static_cast<std::size_t>(i)] = 1;
      int size = min_code + 1, next = eoi + 1, prev = -1;
      std::vector<std::uint8_t> idx;
      idx.reserve(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
      std::vector<std::uint8_t> stack;
      std::size_t bit = 0;
      const std::size_t total_bits = data.size() * 8;
      auto firstOf = [&](int code) {
        while (prefix[static_cast<std::size_t>(code)] >= 0) code = prefix[static_cast<std::size_t>(code)];
        return suffix[static_cast<std::size_t>(code)];
      };
      while (bit + static_cast<std::size_t>(size) <= total_bits) {
        int code = 0;
        for (int i = 0; i < size; ++i, ++bit) code |= ((data[bit >> 3] >> (bit & 7)) & 1) << i;
        if (code == clear) {
          size = min_code + 1;
          next = eoi + 1;
          prev = -1;
          continue;
        }
        if (code == eoi) break;
        int emit = code;
        if (prev >= 0 && next < 4096) {
          if (code < next) {
            prefix[static_cast<std::size_t>(next)] = prev;
            suffix[static_cast<std::size_t>(next)] = firstOf(code);
          } else if (code == next) {
            prefix[static_cast<std::size_t>(next)] = prev;
            suffix[static_cast<std::size_t>(next)] = firstOf(prev);
          } else {
            return {};
          }
          ++next;
          if (next == (1 << size) && size < 12) ++size;
        } else if (code >= next) {
          return {};
        }
        stack.clear();
        for (int c = emit; c >= 0; c = prefix[static_cast<std::size_t>(c)])
          stack.push_back(static_cast<std::uint8_t>(suffix[static_cast<std::size_t>(c)]));
        idx.insert(idx.end(), stack.rbegin(), stack.rend());
        prev = code;
      }
      cv::Mat1b out(H, W, static_cast<uchar>(0));
      std::vector<int> rows;
      if (interlaced) {
        for (int start : {0, 4, 2, 1})
          for (int y = start; y < h; y += (start == 0 ? 8 : start == 4 ? 8 : start == 2 ? 4 : 2))
            rows.push_back(y);
      } else {
        for (int y = 0; y < h; ++y) rows.push_back(y);
      }
      const std::size_t ncol = palette.size() / 3;
      for (std::size_t i = 0; i < idx.size() && i < static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
           ++i) {
        const int x = left + static_cast<int>(i % static_cast<std::size_t>(w));
        const int y = top + rows[i / static_cast<std::size_t>(w)];
        if (x < 0 || y < 0 || x >= W || y >= H) continue;
        const std::size_t c = idx[i] < ncol ? idx[i] : 0;
        out(y, x) = cv::saturate_cast<uchar>(0.299 * palette[3 * c] + 0.587 * palette[3 * c + 1] +
                                             0.114 * palette[3 * c + 2]);
      }
      return out;
    } else {
      break;  // trailer or garbage
    }
  }
  return {};
}

}  // namespace gw::test
