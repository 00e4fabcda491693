#pragma once
// Where a program finds what it reads at run time besides its arguments: the OpenCV I/O
// plugins (common/opencv_io.hpp), the samples (scenes, images, calibration) and the
// resources (the guided demo's steps). Nothing is found through a path fixed at build time:
// everything is relative to the binary that holds this code (the executable, or the Python
// module's shared object), so an installed tree can be moved as a whole.
//
// The prefix is the first of that binary's folder and its four parents that holds
// share/grasp-workbench/: <prefix>/bin/grasp-cli and
// <prefix>/lib/python3/dist-packages/grasp_workbench/_native*.so when installed, build/ for the
// programs of a build tree (CMake links build/share/grasp-workbench/{samples,resources} to
// the source tree and writes the plugins to build/lib/grasp-workbench/plugins). Under it:
//   plugins    <prefix>/lib/grasp-workbench/plugins   ($GW_PLUGIN_DIR overrides)
//   samples    <prefix>/share/grasp-workbench/samples   ($GW_DATA_DIR overrides the data folder)
//   resources  <prefix>/share/grasp-workbench/resources
#include <string>

namespace gw {

/// The project's version, from project(VERSION) in CMakeLists.txt ("0.1.0").
const char* versionString();

/// The folder of the binary holding this code (dladdr; /proc/self/exe when that fails).
std::string binaryDir();

/// The install prefix found from binaryDir() as above; "" when no candidate holds
/// share/grasp-workbench.
std::string installPrefix();

/// $GW_PLUGIN_DIR, else <prefix>/lib/grasp-workbench/plugins ("" without a prefix).
std::string pluginDir();

/// $GW_DATA_DIR, else <prefix>/share/grasp-workbench ("" without a prefix).
std::string dataDir();

/// dataDir()/samples and dataDir()/resources ("" when dataDir() is "").
std::string samplesDir();
std::string resourcesDir();

}  // namespace gw
