#pragma once
// Where the benchmarks find samples/: the source folder, taken from GW_SOURCE_DIR, else the
// one the program was built from (compiled into one small object, tests/support/build_paths.cpp,
// so that the benchmarks' own objects do not depend on the folder), else the current folder.
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace gw::test {
extern const char* const kSourceDirDefault;  // tests/support/build_paths.cpp
}  // namespace gw::test

namespace gw::bench {

/// samples/scenes/<name> under the first of GW_SOURCE_DIR, the build's source folder and the
/// current folder that holds it; else the relative path (the scene loader reports it missing).
inline std::string scenePath(const std::string& name) {
  std::vector<std::string> roots;
  if (const char* src = std::getenv("GW_SOURCE_DIR")) roots.push_back(src);
  roots.push_back(gw::test::kSourceDirDefault);
  roots.push_back(".");
  for (const auto& r : roots)
    if (std::filesystem::exists(r + "/samples/scenes/" + name)) return r + "/samples/scenes/" + name;
  return "samples/scenes/" + name;
}

}  // namespace gw::bench
