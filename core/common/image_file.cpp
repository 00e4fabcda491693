#include "common/image_file.hpp"

#include <fcntl.h>
#include <gif_lib.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <mutex>
#include <opencv2/imgcodecs.hpp>  // IMREAD_* flags only (the decoder is the plugin)
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "common/file_io.hpp"
#include "common/opencv_io.hpp"

namespace gw {
namespace {

/// Sends stderr to /dev/null while alive: some decoders (libpng) print their
/// own complaints, and the callers promise a single line for a corrupt file.
/// File descriptor 2 belongs to the process, so the silencers of all threads share one
/// redirection: the first one in saves and redirects, the last one out restores (without
/// the count, two overlapping decodes could restore /dev/null for good).
class StderrSilencer {
 public:
  StderrSilencer() {
    const std::lock_guard<std::mutex> lock(mutex());
    if (depth()++ > 0) return;
    std::fflush(stderr);
    saved() = ::dup(2);
    const int nul = ::open("/dev/null", O_WRONLY);
    if (nul >= 0) {
      ::dup2(nul, 2);
      ::close(nul);
    }
  }
  ~StderrSilencer() {
    const std::lock_guard<std::mutex> lock(mutex());
    if (--depth() > 0) return;
    std::fflush(stderr);
    if (saved() >= 0) {
      ::dup2(saved(), 2);
      ::close(saved());
      saved() = -1;
    }
  }
  StderrSilencer(const StderrSilencer&) = delete;
  StderrSilencer& operator=(const StderrSilencer&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static int& depth() {
    static int d = 0;
    return d;
  }
  static int& saved() {
    static int fd = -1;
    return fd;
  }
};

struct MemoryReader {
  const std::string* bytes;
  std::size_t pos = 0;
};

int readFromMemory(GifFileType* gif, GifByteType* dst, int n) {
  auto* r = static_cast<MemoryReader*>(gif->UserData);
  const std::size_t left = r->bytes->size() - r->pos;
  const std::size_t k = std::min(left, static_cast<std::size_t>(std::max(0, n)));
  std::memcpy(dst, r->bytes->data() + r->pos, k);
  r->pos += k;
  return static_cast<int>(k);
}

struct GifCloser {
  void operator()(GifFileType* g) const {
    int err = 0;
    if (g) DGifCloseFile(g, &err);
  }
};

/// Paints frame 0 of a slurped GIF on its logical screen (BGR).
cv::Mat paintFirstFrame(const GifFileType& gif, std::string& problem) {
  const SavedImage& im = gif.SavedImages[0];
  const ColorMapObject* map = im.ImageDesc.ColorMap ? im.ImageDesc.ColorMap : gif.SColorMap;
  if (!map || !map->Colors || map->ColorCount <= 0) {
    problem = "GIF without a colour table";
    return {};
  }
  GraphicsControlBlock gcb{};
  gcb.TransparentColor = NO_TRANSPARENT_COLOR;
  DGifSavedExtensionToGCB(const_cast<GifFileType*>(&gif), 0, &gcb);
  const int w = gif.SWidth > 0 ? gif.SWidth : im.ImageDesc.Width;
  const int h = gif.SHeight > 0 ? gif.SHeight : im.ImageDesc.Height;
  if (w <= 0 || h <= 0 || static_cast<long>(w) * h > (1L << 28)) {
    problem = "GIF of unusable size " + std::to_string(w) + "x" + std::to_string(h);
    return {};
  }
  auto colour = [&](int idx) {
    const GifColorType& c = map->Colors[std::clamp(idx, 0, map->ColorCount - 1)];
    return cv::Vec3b(c.Blue, c.Green, c.Red);
  };
  cv::Mat3b out(h, w, colour(gif.SColorMap ? gif.SBackGroundColor : 0));
  const GifImageDesc& d = im.ImageDesc;
  for (int y = 0; y < d.Height; ++y) {
    const int v = d.Top + y;
    if (v < 0 || v >= h) continue;
    for (int x = 0; x < d.Width; ++x) {
      const int u = d.Left + x, idx = im.RasterBits[static_cast<std::size_t>(y) * d.Width + x];
      if (u < 0 || u >= w || idx == gcb.TransparentColor) continue;
      out(v, u) = colour(idx);
    }
  }
  return out;
}

bool isGrayImage(const cv::Mat3b& bgr) {
  for (int v = 0; v < bgr.rows; ++v)
    for (const cv::Vec3b* p = bgr[v]; p != bgr[v] + bgr.cols; ++p)
      if ((*p)[0] != (*p)[1] || (*p)[1] != (*p)[2]) return false;
  return true;
}

}  // namespace

bool looksLikeGif(const std::string& bytes) {
  return bytes.size() >= 6 && (bytes.compare(0, 6, "GIF87a") == 0 || bytes.compare(0, 6, "GIF89a") == 0);
}

cv::Mat decodeGif(const std::string& bytes, std::string& problem) {
  MemoryReader reader{&bytes};
  int err = 0;
  std::unique_ptr<GifFileType, GifCloser> gif(DGifOpen(&reader, &readFromMemory, &err));
  if (!gif) {
    problem = std::string("not a readable GIF (") + GifErrorString(err) + ")";
    return {};
  }
  if (DGifSlurp(gif.get()) != GIF_OK) {  // a defective raster is refused, not half-painted
    problem = std::string("corrupt GIF (") + GifErrorString(gif->Error) + ")";
    return {};
  }
  if (gif->ImageCount < 1 || !gif->SavedImages || !gif->SavedImages[0].RasterBits) {
    problem = "GIF holds no image";
    return {};
  }
  cv::Mat3b bgr = paintFirstFrame(*gif, problem);
  if (bgr.empty()) return {};
  if (!isGrayImage(bgr)) return bgr;
  cv::Mat1b gray;
  cv::extractChannel(bgr, gray, 0);
  return gray;
}

cv::Mat readImageFile(const std::string& path, ImageReadMode mode) {
  const std::string bytes = readTextFile(path);  // missing / folder / unreadable
  if (bytes.empty()) throw InputError(path, "empty file");
  cv::Mat img;
  if (looksLikeGif(bytes)) {
    std::string problem;
    img = decodeGif(bytes, problem);
    if (img.empty()) throw InputError(path, problem);
  } else {
    try {
      const StderrSilencer quiet;
      img = decodeImageBytes(bytes, mode == ImageReadMode::Gray8 ? cv::IMREAD_GRAYSCALE
                                                                 : cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
    } catch (const cv::Exception&) {
      img.release();
    }
    if (img.empty()) throw InputError(path, "not a readable image (corrupt or unsupported format)");
  }
  if (mode == ImageReadMode::Gray8 && img.channels() == 3) cv::cvtColor(img, img, cv::COLOR_BGR2GRAY);
  return img;
}

}  // namespace gw
