#include "contour_input.hpp"

#include <opencv2/core/utils/logger.hpp>

#include "common/error.hpp"
#include "common/file_io.hpp"
#include "common/image_file.hpp"
#include "perception/perception.hpp"
#include "polygon/points_file.hpp"

namespace gw::cli {

std::vector<cv::Point2d> loadContourInput(const std::string& path, const ParameterSet& perception) {
  if (isPointsFileName(path)) return loadPointsFile(path);
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  const std::string bytes = readTextFile(path);
  if (bytes.empty()) throw InputError(path, "empty file");
  std::string problem;
  const cv::Mat img = decodeImageFileBytes(bytes, ImageReadMode::Unchanged, problem);
  if (img.empty())
    throw InputError(path,
                     "neither a points file (.txt, .dat, .pts, .xy) nor a readable image (" + problem + ")");
  const PerceptionResult per = perceive(img, PerceptionParams::fromParameters(perception));
  const ObjectDescription* obj = per.selectedObject();
  if (!obj || obj->empty()) throw InputError(path, "no object found in the image (" + per.message + ")");
  if (obj->external().size() < 8) throw InputError(path, "the object's contour is too small (< 8 points)");
  return obj->external().points;
}

}  // namespace gw::cli
