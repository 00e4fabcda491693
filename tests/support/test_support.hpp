#pragma once
// Helpers shared by the tests: synthetic shapes with known answers and access
// to the optional evaluation data in ../shared/data.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace gw::test {

/// Folder of the evaluation data, or "" when it is absent (then tests GTEST_SKIP()).
std::string sharedDataDir();
/// Root of the source tree (for samples/ and resources/).
std::string sourceDir();
/// A fresh empty temporary folder for this test.
std::string tempDir();

/// White-on-black (or `fg` on `bg`) filled polygon image.
cv::Mat1b drawPolygon(cv::Size size, const std::vector<cv::Point2d>& polygon, int fg = 255, int bg = 0);
/// Corners of a w x h rectangle centred at c rotated by angle_deg (counter-clockwise on screen).
std::vector<cv::Point2d> rotatedRect(cv::Point2d c, double w, double h, double angle_deg);

}  // namespace gw::test

/// Skips the current test when the shared evaluation data is absent.
#define GW_REQUIRE_SHARED_DATA()                                      \
  do {                                                                \
    if (::gw::test::sharedDataDir().empty()) GTEST_SKIP() << "../shared/data is absent"; \
  } while (0)
