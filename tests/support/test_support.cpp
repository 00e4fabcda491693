#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgproc.hpp>

namespace gw::test {

// ctest keeps only the first entry of the ENVIRONMENT list given to
// gtest_discover_tests, so GW_SHARED_DATA / GW_SOURCE_DIR may be missing from
// the environment: fall back to the values CMake compiled in (build_paths.cpp).
extern const char* const kSharedDataDefault;
extern const char* const kSourceDirDefault;

std::string sharedDataDir() {
  const char* env = std::getenv("GW_SHARED_DATA");
  std::string dir = env ? env : "";
  if (dir.empty()) dir = kSharedDataDefault;
  if (dir.empty() || !std::filesystem::is_directory(dir)) return "";
  return dir;
}

std::string sourceDir() {
  const char* env = std::getenv("GW_SOURCE_DIR");
  return env ? env : kSourceDirDefault;
}

std::string tempDir() {
  static std::atomic<int> counter{0};
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "_" + info->name() : "gw";
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  auto dir = std::filesystem::temp_directory_path() /
             ("gw_test_" + name + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

cv::Mat1b drawPolygon(cv::Size size, const std::vector<cv::Point2d>& polygon, int fg, int bg) {
  cv::Mat1b img(size, static_cast<uchar>(bg));
  std::vector<cv::Point> pts;
  constexpr int shift = 4;
  for (const auto& p : polygon) pts.emplace_back(cvRound(p.x * (1 << shift)), cvRound(p.y * (1 << shift)));
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(fg), cv::LINE_8, shift);
  return img;
}

std::vector<cv::Point2d> rotatedRect(cv::Point2d c, double w, double h, double angle_deg) {
  const double a = -angle_deg * CV_PI / 180.0;  // screen counter-clockwise with v down
  const double ca = std::cos(a), sa = std::sin(a);
  std::vector<cv::Point2d> out;
  for (auto [x, y] : {std::pair{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}})
    out.emplace_back(c.x + ca * x - sa * y, c.y + sa * x + ca * y);
  return out;
}

}  // namespace gw::test
