#pragma once
// OpenCV's image codecs (imgcodecs) and video input (videoio), loaded on first
// use from two small plugins (plugins/: libgw_imgcodecs_io.so,
// libgw_videoio_io.so) instead of being linked into every program: those two
// OpenCV libraries pull ~240 shared libraries (GDAL, GStreamer, FFmpeg...),
// which made every grasp-cli process pay ~0.2 s before doing anything. A
// command that reads no image and no video (grasp-cli --help, contour files)
// loads neither; reading images loads imgcodecs only; videos and cameras load
// videoio only.
//
// The plugins are loaded from pluginDir() (common/install_layout.hpp): $GW_PLUGIN_DIR,
// else lib/grasp-workbench/plugins under the prefix the program runs from (installed or
// build tree), found relative to the program itself.
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>  // the class only: every member used is virtual (no link)
#include <string>
#include <vector>

namespace gw {

/// cv::imdecode(bytes, flags) (flags: cv::IMREAD_*). Empty Mat when the bytes
/// are no image OpenCV decodes. Throws Error when the codec plugin is missing.
cv::Mat decodeImageBytes(const std::string& bytes, int flags);

/// cv::imencode(ext, image, out, params) (ext e.g. ".png"); false when OpenCV
/// cannot encode it. Throws Error when the codec plugin is missing.
bool encodeImageBytes(const std::string& ext, const cv::Mat& image, std::vector<uchar>& out,
                      const std::vector<int>& params = {});

/// A new, closed cv::VideoCapture created by the videoio plugin (call its
/// virtual open()). Throws Error when the plugin is missing.
std::unique_ptr<cv::VideoCapture> newVideoCapture();

/// Whether each plugin has been loaded in this process (for tests and timing).
bool imageCodecsLoaded();
bool videoIoLoaded();

}  // namespace gw
