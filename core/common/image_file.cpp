#include "common/image_file.hpp"

#include <fcntl.h>
#include <gif_lib.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <opencv2/imgcodecs.hpp>  // IMREAD_* flags only (the decoder is the plugin)
#include <opencv2/imgproc.hpp>
#include <vector>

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

/// Largest image decoded, pixels: OPENCV_IO_MAX_IMAGE_PIXELS when set (OpenCV's
/// decoders obey it too), else 2^28.
long maxImagePixels() {
  if (const char* env = std::getenv("OPENCV_IO_MAX_IMAGE_PIXELS")) {
    const long v = std::atol(env);
    if (v > 0) return v;
  }
  return 1L << 28;
}

/// giflib's text for an error code; GifErrorString() gives nullptr for codes it does not
/// know (0 among them: some failures leave the code unset), so those are named by number.
std::string gifErrorText(int code) {
  const char* text = GifErrorString(code);
  return text ? std::string(text) : "giflib error " + std::to_string(code);
}

bool gifFailed(GifFileType* gif, const char* what, std::string& problem) {
  problem = std::string(what) + " (" + gifErrorText(gif->Error) + ")";
  return false;
}

/// The first image of a GIF: its descriptor, its raster (de-interlaced) and the graphics
/// control block before it. Only that frame is read, so memory is bounded by its size.
struct FirstFrame {
  GifImageDesc desc{};
  std::vector<GifByteType> raster;
  GraphicsControlBlock gcb{};
};

bool readFirstFrame(GifFileType* gif, long max_pixels, FirstFrame& f, std::string& problem) {
  f.gcb.TransparentColor = NO_TRANSPARENT_COLOR;
  GifRecordType type = UNDEFINED_RECORD_TYPE;
  do {
    if (DGifGetRecordType(gif, &type) == GIF_ERROR) return gifFailed(gif, "corrupt GIF", problem);
    if (type == EXTENSION_RECORD_TYPE) {
      int code = 0;
      GifByteType* ext = nullptr;
      if (DGifGetExtension(gif, &code, &ext) == GIF_ERROR) return gifFailed(gif, "corrupt GIF", problem);
      if (code == GRAPHICS_EXT_FUNC_CODE && ext && ext[0] == 4) DGifExtensionToGCB(ext[0], ext + 1, &f.gcb);
      while (ext)
        if (DGifGetExtensionNext(gif, &ext) == GIF_ERROR) return gifFailed(gif, "corrupt GIF", problem);
    } else if (type == IMAGE_DESC_RECORD_TYPE) {
      if (DGifGetImageDesc(gif) == GIF_ERROR) return gifFailed(gif, "corrupt GIF", problem);
      f.desc = gif->Image;
      const long w = f.desc.Width, h = f.desc.Height;
      if (w <= 0 || h <= 0 || w * h > max_pixels) {
        problem = "GIF frame of unusable size " + std::to_string(w) + "x" + std::to_string(h);
        return false;
      }
      f.raster.assign(static_cast<std::size_t>(w * h), 0);
      auto line = [&](long y) {
        return DGifGetLine(gif, &f.raster[static_cast<std::size_t>(y * w)], static_cast<int>(w));
      };
      static constexpr int kOffset[4] = {0, 4, 2, 1}, kStep[4] = {8, 8, 4, 2};  // interlace passes
      for (int pass = 0; pass < (f.desc.Interlace ? 4 : 1); ++pass)
        for (long y = f.desc.Interlace ? kOffset[pass] : 0; y < h; y += f.desc.Interlace ? kStep[pass] : 1)
          if (line(y) == GIF_ERROR)
            return gifFailed(gif, "corrupt GIF", problem);  // refused, not half-painted
      return true;
    }
  } while (type != TERMINATE_RECORD_TYPE);
  problem = "GIF holds no image";
  return false;
}

/// Paints the first frame on the GIF's logical screen (BGR).
cv::Mat paintFirstFrame(const GifFileType& gif, const FirstFrame& f, long max_pixels, std::string& problem) {
  const ColorMapObject* map = f.desc.ColorMap ? f.desc.ColorMap : gif.SColorMap;
  if (!map || !map->Colors || map->ColorCount <= 0) {
    problem = "GIF without a colour table";
    return {};
  }
  const int w = gif.SWidth > 0 ? gif.SWidth : f.desc.Width;
  const int h = gif.SHeight > 0 ? gif.SHeight : f.desc.Height;
  if (w <= 0 || h <= 0 || static_cast<long>(w) * h > max_pixels) {
    problem = "GIF of unusable size " + std::to_string(w) + "x" + std::to_string(h);
    return {};
  }
  auto colour = [&](int idx) {
    const GifColorType& c = map->Colors[std::clamp(idx, 0, map->ColorCount - 1)];
    return cv::Vec3b(c.Blue, c.Green, c.Red);
  };
  cv::Mat3b out(h, w, colour(gif.SColorMap ? gif.SBackGroundColor : 0));
  const GifImageDesc& d = f.desc;
  for (int y = 0; y < d.Height; ++y) {
    const int v = d.Top + y;
    if (v < 0 || v >= h) continue;
    for (int x = 0; x < d.Width; ++x) {
      const int u = d.Left + x, idx = f.raster[static_cast<std::size_t>(y) * d.Width + x];
      if (u < 0 || u >= w || idx == f.gcb.TransparentColor) continue;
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
    problem = "not a readable GIF (" + gifErrorText(err) + ")";
    return {};
  }
  const long max_pixels = maxImagePixels();
  FirstFrame frame;
  if (!readFirstFrame(gif.get(), max_pixels, frame, problem)) return {};
  cv::Mat3b bgr = paintFirstFrame(*gif, frame, max_pixels, problem);
  if (bgr.empty()) return {};
  if (!isGrayImage(bgr)) return bgr;
  cv::Mat1b gray;
  cv::extractChannel(bgr, gray, 0);
  return gray;
}

const char* imageFormatOf(const std::string& bytes) {
  auto starts = [&](std::size_t at, const char* sig, std::size_t n) {
    return bytes.size() >= at + n && bytes.compare(at, n, sig, n) == 0;
  };
  if (looksLikeGif(bytes)) return "GIF";
  if (starts(0, "\x89PNG\r\n\x1a\n", 8)) return "PNG";
  if (starts(0, "\xff\xd8\xff", 3)) return "JPEG";
  if (starts(0, "BM", 2)) return "BMP";
  if (starts(0, "II*\0", 4) || starts(0, "MM\0*", 4)) return "TIFF";
  if (bytes.size() >= 2 && bytes[0] == 'P' && bytes[1] >= '1' && bytes[1] <= '7') return "PNM";
  if (starts(0, "RIFF", 4) && starts(8, "WEBP", 4)) return "WebP";
  return nullptr;
}

namespace {

/// The chunk structure of a PNG (length, type, data, CRC from byte 8 on): every chunk's
/// declared length must fit in what is left of the file. libpng allocates a chunk's
/// declared length before reading it: a 1 KB file whose chunk after IDAT claimed ~300 MB
/// made it allocate that much (found by gw_fuzz_image).
bool pngChunksFit(const std::string& bytes, std::string& problem) {
  std::size_t pos = 8;
  while (pos + 12 <= bytes.size()) {
    const auto b = [&](std::size_t i) {
      return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i]));
    };
    const std::uint32_t len = b(pos) << 24 | b(pos + 1) << 16 | b(pos + 2) << 8 | b(pos + 3);
    if (len > bytes.size() - pos - 12) {
      problem = "not a readable image (truncated or corrupt PNG: a chunk at byte " + std::to_string(pos) +
                " claims " + std::to_string(len) + " bytes, the file has " +
                std::to_string(bytes.size() - pos - 12) + " left)";
      return false;
    }
    if (bytes.compare(pos + 4, 4, "IEND") == 0) return true;
    pos += 12 + len;
  }
  return true;  // truncated before IEND: libpng reports it
}

}  // namespace

cv::Mat decodeImageFileBytes(const std::string& bytes, ImageReadMode mode, std::string& problem) {
  problem.clear();
  if (bytes.empty()) {
    problem = "empty file";
    return {};
  }
  const char* format = imageFormatOf(bytes);
  if (!format) {
    problem = "not a readable image (not PNG, JPEG, BMP, TIFF, PNM, WebP or GIF)";
    return {};
  }
  if (std::strcmp(format, "PNG") == 0 && !pngChunksFit(bytes, problem)) return {};
  cv::Mat img;
  if (std::strcmp(format, "GIF") == 0) {
    img = decodeGif(bytes, problem);
    if (img.empty()) return {};
  } else {
    try {
      const StderrSilencer quiet;
      img = decodeImageBytes(bytes, mode == ImageReadMode::Gray8 ? cv::IMREAD_GRAYSCALE
                                                                 : cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
    } catch (const cv::Exception&) {
      img.release();
    }
    if (img.empty()) {
      problem = std::string("not a readable image (corrupt ") + format + ")";
      return {};
    }
  }
  if (mode == ImageReadMode::Gray8 && img.channels() == 3) cv::cvtColor(img, img, cv::COLOR_BGR2GRAY);
  return img;
}

cv::Mat readImageFile(const std::string& path, ImageReadMode mode) {
  const std::string bytes = readTextFile(path);  // missing / folder / unreadable
  std::string problem;
  cv::Mat img = decodeImageFileBytes(bytes, mode, problem);
  if (img.empty()) throw InputError(path, problem);
  return img;
}

}  // namespace gw
