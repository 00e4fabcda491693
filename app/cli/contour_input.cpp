#include "contour_input.hpp"

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>  // IMREAD_* flags (the codecs are a plugin: common/opencv_io.hpp)

#include "common/error.hpp"
#include "common/file_io.hpp"
#include "common/image_file.hpp"
#include "common/opencv_io.hpp"
#include "perception/perception.hpp"
#include "polygon/points_file.hpp"

namespace gw::cli {

std::vector<cv::Point2d> loadContourInput(const std::string& path, const ParameterSet& perception) {
  if (isPointsFileName(path)) return loadPointsFile(path);
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  const std::string bytes = readTextFile(path);
  if (bytes.empty()) throw InputError(path, "empty file");
  cv::Mat img;
  try {
    img = looksLikeGif(bytes) ? readImageFile(path)
                              : decodeImageBytes(bytes, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
  } catch (const cv::Exception&) {
    img.release();
  } catch (const InputError&) {
    img.release();
  }
  if (img.empty())
    throw InputError(path, "neither a points file (.txt, .dat, .pts, .xy) nor a readable image");
  const PerceptionResult per = perceive(img, PerceptionParams::fromParameters(perception));
  const ObjectDescription* obj = per.selectedObject();
  if (!obj || obj->empty()) throw InputError(path, "no object found in the image (" + per.message + ")");
  if (obj->external().size() < 8) throw InputError(path, "the object's contour is too small (< 8 points)");
  return obj->external().points;
}

}  // namespace gw::cli
