#pragma once
// Helpers shared by the tests: synthetic shapes with known answers and access
// to the optional evaluation data in ../shared/data.
#include <cctype>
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

/// A TEST_P case name from free text: letters and digits kept, everything else '_'
/// (so a failing sweep case reads "wrench_rotated", not "32-byte object <...>").
inline std::string testName(const std::string& text) {
  std::string out;
  for (char c : text) out += (std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  return out.empty() ? std::string("case") : out;
}

}  // namespace gw::test

/// Skips the current test when the shared evaluation data is absent.
#define GW_REQUIRE_SHARED_DATA()                                                         \
  do {                                                                                   \
    if (::gw::test::sharedDataDir().empty()) GTEST_SKIP() << "../shared/data is absent"; \
  } while (0)
