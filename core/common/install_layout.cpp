#include "common/install_layout.hpp"

#include <dlfcn.h>
#include <link.h>

#include <cstdlib>
#include <filesystem>

#include "gw_version.hpp"

namespace gw {
namespace {

namespace fs = std::filesystem;

std::string environment(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

std::string under(const std::string& dir, const char* sub) {
  return dir.empty() ? std::string() : (fs::path(dir) / sub).string();
}

}  // namespace

const char* versionString() { return GW_VERSION_STRING; }

std::string binaryDir() {
  // Computed once (a Python module's path may be relative to the working folder at import).
  static const std::string dir = [] {
    std::error_code ec;
    Dl_info info{};
    link_map* map = nullptr;
    // The main program's link map has an empty name (dladdr would give argv[0]).
    if (::dladdr1(reinterpret_cast<void*>(&binaryDir), &info, reinterpret_cast<void**>(&map),
                  RTLD_DL_LINKMAP) != 0 &&
        map && map->l_name && *map->l_name) {
      const fs::path so = fs::canonical(map->l_name, ec);
      if (!ec) return so.parent_path().string();
    }
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string() : exe.parent_path().string();
  }();
  return dir;
}

std::string installPrefix() {
  fs::path dir = binaryDir();
  for (int up = 0; up <= 4 && !dir.empty(); ++up, dir = dir.parent_path()) {
    std::error_code ec;
    if (fs::is_directory(dir / GW_INSTALL_DATA_SUBDIR, ec)) return dir.string();
    if (dir == dir.root_path()) break;
  }
  return {};
}

std::string pluginDir() {
  const std::string env = environment("GW_PLUGIN_DIR");
  return env.empty() ? under(installPrefix(), GW_INSTALL_PLUGIN_SUBDIR) : env;
}

std::string dataDir() {
  const std::string env = environment("GW_DATA_DIR");
  return env.empty() ? under(installPrefix(), GW_INSTALL_DATA_SUBDIR) : env;
}

std::string samplesDir() { return under(dataDir(), "samples"); }
std::string resourcesDir() { return under(dataDir(), "resources"); }

}  // namespace gw
