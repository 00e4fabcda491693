// The refinement of 4.4.2 meets the requested accuracy on complex digitised
// contours with thin parts (a wrench, a star, an L with a thin arm, a comb):
// the fit's own error, an independent two-way distance between the sampled
// spline and the contour, and the enclosed area (a spline that skips a thin
// part or matches it to its other side loses that part's area).
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "bspline/bspline_fit.hpp"
#include "bspline/one_sided_distance.hpp"

namespace gw {
namespace {

using Polygon = std::vector<cv::Point>;

using test::oneSidedDistance;

double area(const std::vector<cv::Point2d>& v) {
  return std::abs(cv::contourArea(std::vector<cv::Point2f>(v.begin(), v.end())));
}

double perimeter(const std::vector<cv::Point2d>& v) {
  return cv::arcLength(std::vector<cv::Point2f>(v.begin(), v.end()), true);
}

/// The external contour (every boundary pixel) of the filled polygons, pixel-digitised.
std::vector<cv::Point2d> digitised(const std::vector<Polygon>& polys) {
  cv::Mat img = cv::Mat::zeros(400, 400, CV_8U);
  cv::fillPoly(img, polys, cv::Scalar(255));
  std::vector<std::vector<cv::Point>> found;
  cv::findContours(img, found, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::size_t best = 0;
  for (std::size_t i = 1; i < found.size(); ++i)
    if (found[i].size() > found[best].size()) best = i;
  return {found.at(best).begin(), found.at(best).end()};
}

/// An open-ended wrench: a 10 px handle, a ring head with a 14 px jaw opening.
std::vector<Polygon> wrench() {
  Polygon head;
  for (int d = 40; d <= 320; d += 10) {  // ring of radius 45 open towards +x
    const double a = d * M_PI / 180;
    head.emplace_back(110 + 45 * std::cos(a), 200 + 45 * std::sin(a));
  }
  head.emplace_back(110 + 18 * std::cos(-40 * M_PI / 180), 200 + 18 * std::sin(-40 * M_PI / 180));
  head.emplace_back(110 + 18 * std::cos(40 * M_PI / 180), 200 + 18 * std::sin(40 * M_PI / 180));
  std::reverse(head.begin(), head.end());
  Polygon handle{{150, 195}, {350, 190}, {360, 200}, {350, 210}, {150, 205}};
  return {head, handle};
}

std::vector<Polygon> star() {
  Polygon p;
  for (int i = 0; i < 14; ++i) {  // 7 deep points
    const double a = M_PI * i / 7, r = i % 2 ? 40 : 150;
    p.emplace_back(200 + r * std::cos(a), 200 + r * std::sin(a));
  }
  return {p};
}

std::vector<Polygon> thinL() { return {{{60, 60}, {66, 60}, {66, 330}, {340, 330}, {340, 350}, {60, 350}}}; }

std::vector<Polygon> comb() {
  Polygon p{{50, 300}, {50, 250}};
  for (int x = 50; x < 350; x += 30) {  // teeth 8 px wide, 22 px apart, 150 px long
    p.emplace_back(x, 100);
    p.emplace_back(x + 8, 100);
    p.emplace_back(x + 8, 250);
  }
  p.emplace_back(350, 250);
  p.emplace_back(350, 300);
  return {p};
}

struct ComplexCase {
  const char* name;
  std::vector<Polygon> (*shape)();
  double accuracy_px;
};

std::ostream& operator<<(std::ostream& os, const ComplexCase& c) { return os << c.name; }

class ComplexContours : public testing::TestWithParam<ComplexCase> {};

TEST_P(ComplexContours, RefinementMeetsTheRequestedAccuracy) {
  const ComplexCase& cc = GetParam();
  const std::vector<cv::Point2d> contour = digitised(cc.shape());
  SCOPED_TRACE(std::string(cc.name) + ", " + std::to_string(contour.size()) + " contour points");
  BSplineFitParams p;
  p.accuracy_px = cc.accuracy_px;
  const BSplineFitResult r = fitBSpline(contour, p);
  for (const BSplineIteration& it : r.log)
    std::cout << cc.name << ": " << it.control_points << " control points, max error " << it.max_error_px
              << " px at (" << it.worst_at.x << ", " << it.worst_at.y << "), " << it.splits << " splits, "
              << it.deletions << " deletions\n";
  EXPECT_TRUE(r.converged) << r.stop_reason;
  EXPECT_EQ(r.stop_reason, "converged");
  EXPECT_LE(r.achieved_accuracy_px, cc.accuracy_px);
  const std::vector<cv::Point2d> curve = r.spline.polyline(0.25);
  EXPECT_LE(oneSidedDistance(contour, curve), cc.accuracy_px + 0.05);
  EXPECT_LE(oneSidedDistance(curve, contour), cc.accuracy_px + 0.05);
  EXPECT_LE(std::abs(area(curve) - area(contour)), cc.accuracy_px * perimeter(contour));
  EXPECT_EQ(r.knot_index.size(), static_cast<std::size_t>(r.spline.spans()));
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, ComplexContours,
    testing::Values(ComplexCase{"wrench_2px", &wrench, 2}, ComplexCase{"wrench_1px", &wrench, 1},
                    ComplexCase{"star_2px", &star, 2}, ComplexCase{"star_1px", &star, 1},
                    ComplexCase{"thin_L_2px", &thinL, 2}, ComplexCase{"thin_L_1px", &thinL, 1},
                    ComplexCase{"comb_2px", &comb, 2}, ComplexCase{"comb_1px", &comb, 1}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(ComplexContours, AnIterationCapIsReportedNotHidden) {
  BSplineFitParams p;
  p.accuracy_px = 0.5;
  p.max_iterations = 1;
  const BSplineFitResult r = fitBSpline(digitised(comb()), p);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.stop_reason, "iteration cap");
  EXPECT_GT(r.achieved_accuracy_px, p.accuracy_px);
  EXPECT_EQ(r.iterations, 1);
}

}  // namespace
}  // namespace gw
