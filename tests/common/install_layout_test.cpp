// The install layout (common/install_layout.hpp) seen from a test program of the build
// tree: the prefix is the build folder (it holds share/grasp-workbench, linked to the
// source tree's samples and resources), the plugins are under it, and the environment
// variables override the folders.
#include "common/install_layout.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <regex>

namespace gw {
namespace {

namespace fs = std::filesystem;

TEST(InstallLayout, TheVersionIsMajorMinorPatch) {
  EXPECT_TRUE(std::regex_match(std::string(versionString()), std::regex(R"(\d+\.\d+\.\d+)")))
      << versionString();
}

TEST(InstallLayout, TheBuildTreeIsAPrefixWithSamplesResourcesAndPlugins) {
  const std::string prefix = installPrefix();
  ASSERT_FALSE(prefix.empty()) << "no prefix above " << binaryDir();
  // The prefix is an ancestor of the program's folder.
  EXPECT_EQ(binaryDir().rfind(prefix, 0), 0u) << binaryDir() << " vs " << prefix;
  EXPECT_TRUE(fs::exists(fs::path(prefix) / "CMakeCache.txt")) << prefix;
  if (!std::getenv("GW_DATA_DIR")) {
    EXPECT_TRUE(fs::exists(fs::path(samplesDir()) / "scenes" / "default.json")) << samplesDir();
    EXPECT_TRUE(fs::exists(fs::path(resourcesDir()) / "guided_demo.json")) << resourcesDir();
  }
  if (!std::getenv("GW_PLUGIN_DIR"))
    EXPECT_TRUE(fs::exists(fs::path(pluginDir()) / "libgw_imgcodecs_io.so")) << pluginDir();
}

TEST(InstallLayout, EnvironmentVariablesOverrideTheFolders) {
  const char* old_data = std::getenv("GW_DATA_DIR");
  const std::string keep = old_data ? old_data : "";
  ::setenv("GW_DATA_DIR", "/somewhere/data", 1);
  EXPECT_EQ(dataDir(), "/somewhere/data");
  EXPECT_EQ(samplesDir(), "/somewhere/data/samples");
  EXPECT_EQ(resourcesDir(), "/somewhere/data/resources");
  if (old_data)
    ::setenv("GW_DATA_DIR", keep.c_str(), 1);
  else
    ::unsetenv("GW_DATA_DIR");
  EXPECT_NE(dataDir(), "/somewhere/data");
}

}  // namespace
}  // namespace gw
