// OpenCV's imgcodecs and videoio as plugins loaded on first use
// (common/opencv_io.hpp): round trips through them, and videoio is in the
// process only once something asked for video.
#include "common/opencv_io.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

namespace gw {
namespace {

/// Whether a shared library whose path contains `name` is mapped into this process.
bool mapped(const std::string& name) {
  std::ifstream maps("/proc/self/maps");
  std::stringstream all;
  all << maps.rdbuf();
  return all.str().find(name) != std::string::npos;
}

TEST(OpenCvIo, PngRoundTripThroughTheCodecPlugin) {
  cv::Mat1b img(30, 40, uchar(7));
  img(cv::Rect(5, 6, 10, 12)).setTo(200);
  std::vector<uchar> png;
  ASSERT_TRUE(encodeImageBytes(".png", img, png));
  EXPECT_TRUE(imageCodecsLoaded());
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png[1], 'P');  // \x89PNG
  const cv::Mat back = decodeImageBytes(std::string(png.begin(), png.end()), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.type(), CV_8UC1);
  EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0.0);
}

TEST(OpenCvIo, NotAnImageDecodesEmptyAndAnUnknownExtensionDoesNotEncode) {
  EXPECT_TRUE(decodeImageBytes("definitely not an image", cv::IMREAD_UNCHANGED).empty());
  std::vector<uchar> out;
  EXPECT_FALSE(encodeImageBytes(".no-such-format", cv::Mat1b(4, 4, uchar(0)), out));
}

TEST(OpenCvIo, VideoIoIsMappedOnlyOnceAVideoCaptureIsAskedFor) {
  // This test program does not link videoio: it is in the process only through the plugin.
  EXPECT_EQ(mapped("libopencv_videoio"), videoIoLoaded());
  const std::unique_ptr<cv::VideoCapture> cap = newVideoCapture();
  ASSERT_NE(cap, nullptr);
  EXPECT_FALSE(cap->isOpened());  // a virtual call into the plugin's object
  EXPECT_FALSE(cap->open("/nonexistent/video.avi"));
  EXPECT_TRUE(videoIoLoaded());
  EXPECT_TRUE(mapped("libopencv_videoio"));
}

}  // namespace
}  // namespace gw
