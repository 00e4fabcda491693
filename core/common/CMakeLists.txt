gw_core_module(common)
target_precompile_headers(gw_common PRIVATE
  <vector> <string> <memory> <map> <optional> <variant> <functional> <algorithm> <cmath>
  <opencv2/core.hpp> <opencv2/imgproc.hpp> <Eigen/Dense> <nlohmann/json.hpp>)
# GIF decoding (common/image_file.cpp): OpenCV 4.6 reads no GIF.
find_package(GIF REQUIRED)
target_link_libraries(gw_common PRIVATE GIF::GIF)
