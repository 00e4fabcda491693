#include "common/opencv_io.hpp"

#include <dlfcn.h>

#include <atomic>
#include <filesystem>
#include <mutex>

#include "common/error.hpp"
#include "common/install_layout.hpp"
#include "common/plugins/opencv_io_plugin.hpp"

namespace gw {
namespace {

/// dlopen()s `file` from pluginDir() (common/install_layout.hpp); nullptr and the reason
/// when it cannot.
void* openPlugin(const std::string& file, std::string& problem) {
  const std::string dir = pluginDir();
  if (dir.empty()) {
    problem = "cannot load the OpenCV I/O plugin " + file + ": no share/grasp-workbench beside the program " +
              binaryDir() + " or up to four folders above it, and GW_PLUGIN_DIR is not set";
    return nullptr;
  }
  const std::string path = (std::filesystem::path(dir) / file).string();
  if (void* h = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) return h;
  problem = "cannot load the OpenCV I/O plugin " + path + ": " + ::dlerror();
  return nullptr;
}

template <class Table>
struct Plugin {
  std::once_flag once;
  const Table* table = nullptr;
  std::string problem;
  std::atomic<bool> loaded{false};

  const Table& get(const char* file, const char* symbol) {
    std::call_once(once, [&] {
      void* h = openPlugin(file, problem);
      if (!h) return;
      using Entry = const Table* (*)();
      auto entry = reinterpret_cast<Entry>(::dlsym(h, symbol));
      const Table* t = entry ? entry() : nullptr;
      if (!t || t->version != kGwOpenCvIoVersion) {
        problem = std::string(file) + ": no compatible " + symbol;
        return;
      }
      table = t;
      loaded = true;
    });
    if (!table) throw Error(problem);
    return *table;
  }
};

Plugin<GwImageCodecs>& codecs() {
  static Plugin<GwImageCodecs> p;
  return p;
}
Plugin<GwVideoIo>& video() {
  static Plugin<GwVideoIo> p;
  return p;
}

}  // namespace

cv::Mat decodeImageBytes(const std::string& bytes, int flags) {
  cv::Mat out;
  codecs().get("libgw_imgcodecs_io.so", "gw_image_codecs").decode(bytes, flags, out);
  return out;
}

bool encodeImageBytes(const std::string& ext, const cv::Mat& image, std::vector<uchar>& out,
                      const std::vector<int>& params) {
  return codecs().get("libgw_imgcodecs_io.so", "gw_image_codecs").encode(ext, image, out, params);
}

std::unique_ptr<cv::VideoCapture> newVideoCapture() {
  return std::unique_ptr<cv::VideoCapture>(video().get("libgw_videoio_io.so", "gw_video_io").create());
}

bool imageCodecsLoaded() { return codecs().loaded; }
bool videoIoLoaded() { return video().loaded; }

}  // namespace gw
