#include "common/opencv_io.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "common/error.hpp"
#include "common/plugins/opencv_io_plugin.hpp"

#ifndef GW_PLUGIN_DIR_DEFAULT
#define GW_PLUGIN_DIR_DEFAULT ""
#endif

namespace gw {
namespace {

std::string executableDir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

/// dlopen()s `file` from the plugin folders (see the header); "" and the
/// reasons when none has it.
void* openPlugin(const std::string& file, std::string& problem) {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("GW_PLUGIN_DIR"); env && *env) dirs.emplace_back(env);
  dirs.push_back(executableDir());
  dirs.emplace_back(GW_PLUGIN_DIR_DEFAULT);
  for (const std::string& d : dirs) {
    if (d.empty()) continue;
    const std::string path = (std::filesystem::path(d) / file).string();
    if (!std::filesystem::exists(path)) continue;
    if (void* h = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) return h;
    problem += std::string(" ") + ::dlerror() + ";";
  }
  problem = "cannot load the OpenCV I/O plugin " + file + " (looked in $GW_PLUGIN_DIR, beside the program, " +
            GW_PLUGIN_DIR_DEFAULT + ")" + problem;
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
