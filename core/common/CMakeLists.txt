gw_core_module(common)
target_precompile_headers(gw_common PRIVATE
  <vector> <string> <memory> <map> <optional> <variant> <functional> <algorithm> <cmath>
  <opencv2/core.hpp> <opencv2/imgproc.hpp> <Eigen/Dense> <nlohmann/json.hpp>)
# GIF decoding (common/image_file.cpp): OpenCV 4.6 reads no GIF.
find_package(GIF REQUIRED)
target_link_libraries(gw_common PRIVATE GIF::GIF)
# The OpenCV I/O plugins (opencv_io.hpp), dlopen()ed on first use; built beside
# the executables' folder-independent default path GW_PLUGIN_DIR_DEFAULT.
set(GW_PLUGIN_DIR "${PROJECT_BINARY_DIR}/plugins")
foreach(_io imgcodecs videoio)
  add_library(gw_${_io}_io MODULE plugins/${_io}_io.cpp)
  target_include_directories(gw_${_io}_io PRIVATE ${PROJECT_SOURCE_DIR}/core)
  target_link_libraries(gw_${_io}_io PRIVATE opencv_core opencv_${_io})
  set_target_properties(gw_${_io}_io PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY "${GW_PLUGIN_DIR}")
  add_dependencies(gw_common gw_${_io}_io)
endforeach()
set_source_files_properties(opencv_io.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON
  COMPILE_DEFINITIONS "GW_PLUGIN_DIR_DEFAULT=\"${GW_PLUGIN_DIR}\"")
target_link_libraries(gw_common PUBLIC ${CMAKE_DL_LIBS})
