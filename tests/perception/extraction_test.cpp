// Object extraction (thesis 4.2.2-4.2.4): contours with holes, orientation,
// smoothing, m-sampling, moments (Green's theorem vs cv::moments), selection.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "perception/contour_ops.hpp"
#include "perception/object_extraction.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

const cv::Size kSize(640, 480);

cv::Mat1b discMask(cv::Point c, int r, cv::Size size = kSize) {
  cv::Mat1b m(size, uchar(0));
  cv::circle(m, c, r, cv::Scalar(255), cv::FILLED);
  return m;
}

/// Relative difference |a - b| / |b|.
double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

/// Fraction of contour points whose outward normal, followed `d` px, leaves
/// the object (mask == 0) while the opposite direction stays inside.
double normalsPointOut(const Contour& c, const cv::Mat1b& mask, double d = 2.0) {
  int good = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const cv::Point2d n = vertexOutwardNormal(c.points, i);
    const cv::Point out = c.points[i] + d * n, in = c.points[i] - d * n;
    const cv::Rect r(0, 0, mask.cols, mask.rows);
    const bool out_ok = !r.contains(out) || mask(out) == 0;
    const bool in_ok = r.contains(in) && mask(in) != 0;
    good += out_ok && in_ok;
  }
  return c.size() ? static_cast<double>(good) / static_cast<double>(c.size()) : 0.0;
}

/// Expectations shared by every extracted object.
void checkObjectInvariants(const ObjectDescription& o, const cv::Mat1b& mask) {
  ASSERT_FALSE(o.empty());
  EXPECT_TRUE(o.contours.front().external);
  for (std::size_t k = 0; k < o.contours.size(); ++k) {
    SCOPED_TRACE("contour " + std::to_string(k));
    const Contour& c = o.contours[k];
    EXPECT_EQ(c.external, k == 0);
    if (c.size() < 8) continue;
    const double a = signedAreaScreen(c.points);
    if (c.external)
      EXPECT_GT(a, 0.0);
    else
      EXPECT_LT(a, 0.0);
    EXPECT_GT(normalsPointOut(c, mask), 0.9);
  }
}

TEST(Extraction, AxisAlignedRectangleAreaCentroidAndAxis) {
  cv::Mat1b m(kSize, uchar(0));
  m(cv::Rect(220, 190, 200, 100)).setTo(255);  // pixels u 220..419, v 190..289
  const auto objs = extractObjects(m);
  ASSERT_EQ(objs.size(), 1u);
  const auto& o = objs[0];
  checkObjectInvariants(o, m);
  EXPECT_EQ(o.contours.size(), 1u);
  EXPECT_NEAR(o.moments.area_px2, 20000.0, 0.01 * 20000.0);
  EXPECT_NEAR(o.moments.centroid_px.x, 319.5, 0.2);
  EXPECT_NEAR(o.moments.centroid_px.y, 239.5, 0.2);
  EXPECT_NEAR(o.moments.theta_min_rad, 0.0, 1e-3);
  EXPECT_EQ(o.bounding_box, cv::Rect(220, 190, 200, 100));
  EXPECT_FALSE(o.external().touches_border);
  // Central moments of a w x h rectangle: w^3 h / 12, w h^3 / 12.
  EXPECT_LT(rel(o.moments.mu20, 200.0 * 200 * 200 * 100 / 12), 0.02);
  EXPECT_LT(rel(o.moments.mu02, 200.0 * 100 * 100 * 100 / 12), 0.03);
  EXPECT_NEAR(o.moments.mu11, 0.0, 1e-3 * o.moments.mu20);
}

class RotatedRectangle : public ::testing::TestWithParam<double> {};

TEST_P(RotatedRectangle, MinimumInertiaAxisFollowsTheLongSide) {
  const double a = GetParam();
  SCOPED_TRACE("angle " + std::to_string(a));
  const auto poly = test::rotatedRect({320, 240}, 240, 90, a);
  const cv::Mat1b m = test::drawPolygon(kSize, poly);
  const auto objs = extractObjects(m);
  ASSERT_EQ(objs.size(), 1u);
  checkObjectInvariants(objs[0], m);
  // cv::fillPoly paints the boundary pixels too: the mask is ~perimeter/2 larger than the polygon.
  EXPECT_NEAR(objs[0].moments.area_px2, cv::countNonZero(m), 0.01 * 240 * 90);
  EXPECT_NEAR(objs[0].moments.area_px2, 240.0 * 90.0, 0.03 * 240 * 90);
  EXPECT_NEAR(objs[0].moments.centroid_px.x, 320, 0.5);
  EXPECT_NEAR(objs[0].moments.centroid_px.y, 240, 0.5);
  // Counter-clockwise on screen by a: the long axis is at -a from +u towards +v.
  double expect = -a * CV_PI / 180.0;
  while (expect <= -CV_PI / 2) expect += CV_PI;
  while (expect > CV_PI / 2) expect -= CV_PI;
  double d = objs[0].moments.theta_min_rad - expect;
  d = std::remainder(d, CV_PI);
  EXPECT_NEAR(d, 0.0, 0.01);
  EXPECT_GT(objs[0].moments.theta_min_rad, -CV_PI / 2);
  EXPECT_LE(objs[0].moments.theta_min_rad, CV_PI / 2);
  EXPECT_LT(objs[0].moments.inertia_min, objs[0].moments.inertia_max);
}

INSTANTIATE_TEST_SUITE_P(Angles, RotatedRectangle,
                         ::testing::Values(0.0, 17.0, 30.0, 45.0, 60.0, 89.0, 120.0, 160.0));

TEST(Extraction, DiscAreaAndCentroid) {
  const cv::Mat1b m = discMask({300, 250}, 80);
  const auto objs = extractObjects(m);
  ASSERT_EQ(objs.size(), 1u);
  checkObjectInvariants(objs[0], m);
  EXPECT_NEAR(objs[0].moments.area_px2, CV_PI * 80 * 80, 0.01 * CV_PI * 80 * 80);
  EXPECT_NEAR(objs[0].moments.centroid_px.x, 300, 0.2);
  EXPECT_NEAR(objs[0].moments.centroid_px.y, 250, 0.2);
}

TEST(Extraction, AnnulusHasOneHoleGroupedWithItsExternalContour) {
  cv::Mat1b m = discMask({320, 240}, 120);
  cv::circle(m, {320, 240}, 60, cv::Scalar(0), cv::FILLED);
  const auto objs = extractObjects(m);
  ASSERT_EQ(objs.size(), 1u);
  const auto& o = objs[0];
  ASSERT_EQ(o.contours.size(), 2u);
  EXPECT_TRUE(o.contours[0].external);
  EXPECT_FALSE(o.contours[1].external);
  checkObjectInvariants(o, m);
  const double area = CV_PI * (120.0 * 120 - 60.0 * 60);
  EXPECT_NEAR(o.moments.area_px2, area, 0.01 * area);
  EXPECT_NEAR(o.moments.centroid_px.x, 320, 0.2);
  EXPECT_NEAR(o.moments.centroid_px.y, 240, 0.2);
  // Hole normals point into the hole, i.e. towards the centre.
  const Contour& hole = o.contours[1];
  int towards = 0;
  for (std::size_t i = 0; i < hole.size(); ++i)
    towards += vertexOutwardNormal(hole.points, i).dot(cv::Point2d(320, 240) - hole.points[i]) > 0;
  EXPECT_EQ(towards, static_cast<int>(hole.size()));
}

TEST(Extraction, ObjectInsideAHoleIsASeparateObject) {
  cv::Mat1b m = discMask({320, 240}, 150);
  cv::circle(m, {320, 240}, 100, cv::Scalar(0), cv::FILLED);
  cv::circle(m, {320, 240}, 40, cv::Scalar(255), cv::FILLED);
  const auto objs = extractObjects(m);
  ASSERT_EQ(objs.size(), 2u);
  int with_hole = 0;
  for (const auto& o : objs) {
    checkObjectInvariants(o, m);
    with_hole += o.contours.size() == 2;
  }
  EXPECT_EQ(with_hole, 1);
}

TEST(Extraction, LShapeAreaAndCentroid) {
  // L = 200x60 bar + 60x140 leg: union of [100,300)x[300,360) and [100,160)x[160,300).
  const std::vector<cv::Point2d> poly = {{100, 160}, {160, 160}, {160, 300},
                                         {300, 300}, {300, 360}, {100, 360}};
  cv::Mat1b m(kSize, uchar(0));
  m(cv::Rect(100, 300, 200, 60)).setTo(255);
  m(cv::Rect(100, 160, 60, 140)).setTo(255);
  const auto objs = extractObjects(m);
  ASSERT_EQ(objs.size(), 1u);
  checkObjectInvariants(objs[0], m);
  const double a1 = 200 * 60, a2 = 60 * 140;
  const cv::Point2d c1(199.5, 329.5), c2(129.5, 229.5);
  const cv::Point2d c = (a1 * c1 + a2 * c2) / (a1 + a2);
  EXPECT_NEAR(objs[0].moments.area_px2, a1 + a2, 0.01 * (a1 + a2));
  EXPECT_NEAR(objs[0].moments.centroid_px.x, c.x, 0.5);
  EXPECT_NEAR(objs[0].moments.centroid_px.y, c.y, 0.5);
  // The polygon formula itself on the exact L (pixel-edge outline) with no offset.
  std::vector<cv::Point2d> edge;
  for (auto p : poly) edge.push_back(p - cv::Point2d(0.5, 0.5));
  const ShapeMoments exact = polygonMoments(std::vector<std::vector<cv::Point2d>>{edge}, 0.0);
  EXPECT_NEAR(exact.area_px2, a1 + a2, 1e-6);
  EXPECT_NEAR(exact.centroid_px.x, c.x, 1e-9);
  EXPECT_NEAR(exact.centroid_px.y, c.y, 1e-9);
}

TEST(Extraction, MomentsMatchCvMomentsOfTheFilledMask) {
  // Random star-shaped polygons with a hole: differential test against cv::moments.
  cv::RNG rng(42);
  for (int trial = 0; trial < 12; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    std::vector<cv::Point> outer, inner;
    const int k = 5 + trial;
    for (int i = 0; i < k; ++i) {
      const double a = 2 * CV_PI * i / k;
      const double r = rng.uniform(120.0, 200.0);
      outer.emplace_back(cvRound(320 + r * std::cos(a)), cvRound(240 + r * 0.9 * std::sin(a)));
      inner.emplace_back(cvRound(320 + 40 * std::cos(a)), cvRound(240 + 40 * std::sin(a)));
    }
    cv::Mat1b m(kSize, uchar(0));
    cv::fillPoly(m, std::vector<std::vector<cv::Point>>{outer}, cv::Scalar(255));
    cv::fillPoly(m, std::vector<std::vector<cv::Point>>{inner}, cv::Scalar(0));
    const cv::Moments ref = cv::moments(m, true);
    ExtractionParams p;
    p.smoothing_sigma_px = 0.0;  // raw pixel contours: the pixel-edge outline is exact
    const auto objs = extractObjects(m, p);
    ASSERT_EQ(objs.size(), 1u);
    ASSERT_EQ(objs[0].contours.size(), 2u);
    checkObjectInvariants(objs[0], m);
    const ShapeMoments& sm = objs[0].moments;
    EXPECT_LT(rel(sm.area_px2, ref.m00), 0.005);
    EXPECT_NEAR(sm.centroid_px.x, ref.m10 / ref.m00, 0.1);
    EXPECT_NEAR(sm.centroid_px.y, ref.m01 / ref.m00, 0.1);
    EXPECT_LT(rel(sm.mu20, ref.mu20), 0.01);
    EXPECT_LT(rel(sm.mu02, ref.mu02), 0.01);
    EXPECT_NEAR(sm.mu11, ref.mu11, 0.01 * std::max(ref.mu20, ref.mu02));
    // With the default smoothing: the description's moments (raw borders) are
    // unchanged, and polygonMoments() of the smoothed contours stays within 1%.
    const auto smoothed = extractObjects(m);
    ASSERT_EQ(smoothed.size(), 1u);
    EXPECT_LT(rel(smoothed[0].moments.area_px2, ref.m00), 0.005);
    const ShapeMoments ps = polygonMoments(smoothed[0].contours);
    EXPECT_LT(rel(ps.area_px2, ref.m00), 0.01);
    EXPECT_NEAR(ps.centroid_px.x, ref.m10 / ref.m00, 0.2);
    EXPECT_NEAR(ps.centroid_px.y, ref.m01 / ref.m00, 0.2);
    EXPECT_LT(rel(ps.mu20, ref.mu20), 0.02);
  }
}

TEST(Extraction, MSamplingCount) {
  const cv::Mat1b m = discMask({320, 240}, 90);
  for (int mm : {1, 2, 3, 4, 7}) {
    SCOPED_TRACE("m = " + std::to_string(mm));
    ExtractionParams p;
    p.sampling_m = mm;
    const auto objs = extractObjects(m, p);
    ASSERT_EQ(objs.size(), 1u);
    const Contour& c = objs[0].external();
    const std::size_t n = c.size();
    ASSERT_EQ(c.reference.size(), (n + static_cast<std::size_t>(mm) - 1) / static_cast<std::size_t>(mm));
    for (std::size_t k = 0; k < c.reference.size(); ++k) EXPECT_EQ(c.reference[k], static_cast<int>(k) * mm);
  }
}

TEST(Extraction, LocationRrpRoundTripForEveryPoint) {
  cv::Mat1b m = discMask({320, 240}, 120);
  cv::circle(m, {320, 240}, 50, cv::Scalar(0), cv::FILLED);
  for (int mm : {1, 3, 5}) {
    ExtractionParams p;
    p.sampling_m = mm;
    const auto objs = extractObjects(m, p);
    ASSERT_EQ(objs.size(), 1u);
    const auto& o = objs[0];
    for (int ci = 0; ci < static_cast<int>(o.contours.size()); ++ci)
      for (int pi = 0; pi < static_cast<int>(o.contours[static_cast<std::size_t>(ci)].size()); ++pi) {
        const LocationCoord loc{ci, pi};
        const RrpCoord rrp = o.toRrp(loc);
        ASSERT_EQ(o.toLocation(rrp), loc) << "m " << mm << " C " << ci << " P " << pi;
        ASSERT_GE(rrp.interp, 0);
        ASSERT_LT(rrp.interp, mm);
      }
  }
}

TEST(Extraction, SmoothingOffKeepsIntegerPixelContours) {
  const cv::Mat1b m = discMask({320, 240}, 40);
  ExtractionParams p;
  p.smoothing_sigma_px = 0;
  const auto objs = extractObjects(m, p);
  ASSERT_EQ(objs.size(), 1u);
  for (const auto& q : objs[0].external().points) {
    EXPECT_EQ(q.x, std::round(q.x));
    EXPECT_EQ(m(cvRound(q.y), cvRound(q.x)), 255);
  }
}

TEST(Extraction, SmoothingReducesContourNoise) {
  // A jagged (pixel staircase) rotated rectangle side becomes straighter.
  const cv::Mat1b m = test::drawPolygon(kSize, test::rotatedRect({320, 240}, 300, 150, 7));
  auto roughness = [&](double sigma) {
    ExtractionParams p;
    p.smoothing_sigma_px = sigma;
    const auto objs = extractObjects(m, p);
    const auto& pts = objs.at(0).external().points;
    double s = 0;
    const std::size_t n = pts.size();
    for (std::size_t i = 0; i < n; ++i) {
      const cv::Point2d d2 = pts[(i + 1) % n] - 2 * pts[i] + pts[(i + n - 1) % n];
      s += d2.dot(d2);
    }
    return s / static_cast<double>(n);
  };
  EXPECT_LT(roughness(2.0), 0.2 * roughness(0.0));
}

TEST(Extraction, TouchesBorder) {
  cv::Mat1b m(kSize, uchar(0));
  m(cv::Rect(0, 100, 80, 60)).setTo(255);    // touches the left border
  m(cv::Rect(300, 200, 80, 60)).setTo(255);  // free
  m(cv::Rect(560, 420, 80, 60)).setTo(255);  // touches right and bottom
  const auto objs = extractObjects(m);
  ASSERT_EQ(objs.size(), 3u);
  int touching = 0;
  for (const auto& o : objs) {
    checkObjectInvariants(o, m);
    // Border pixels are part of the object: area still w*h.
    EXPECT_NEAR(o.moments.area_px2, 80.0 * 60.0, 0.01 * 80 * 60);
    touching += o.external().touches_border;
    const bool expect = o.bounding_box.x == 0 || o.bounding_box.br().x == kSize.width ||
                        o.bounding_box.br().y == kSize.height;
    EXPECT_EQ(o.external().touches_border, expect);
  }
  EXPECT_EQ(touching, 2);
}

TEST(Extraction, FullImageObject) {
  const cv::Mat1b m(100, 120, uchar(255));
  const auto objs = extractObjects(m);
  ASSERT_EQ(objs.size(), 1u);
  EXPECT_TRUE(objs[0].external().touches_border);
  EXPECT_NEAR(objs[0].moments.area_px2, 12000.0, 0.01 * 12000);
}

TEST(Extraction, TinyObjectsBelowMinimumAreaAreDropped) {
  cv::Mat1b m(kSize, uchar(0));
  m(cv::Rect(10, 10, 3, 3)).setTo(255);      // 9 px
  m(cv::Rect(50, 50, 1, 1)).setTo(255);      // 1 px
  m(cv::Rect(80, 80, 5, 1)).setTo(255);      // a 5-px line
  m(cv::Rect(200, 200, 30, 30)).setTo(255);  // 900 px
  ExtractionParams p;
  p.min_object_area_px2 = 100;
  auto objs = extractObjects(m, p);
  ASSERT_EQ(objs.size(), 1u);
  EXPECT_NEAR(objs[0].moments.area_px2, 900, 9);
  p.min_object_area_px2 = 0;
  p.smoothing_sigma_px = 0;
  objs = extractObjects(m, p);
  ASSERT_EQ(objs.size(), 4u);
  std::vector<double> areas;
  for (const auto& o : objs) areas.push_back(o.moments.area_px2);
  std::sort(areas.begin(), areas.end());
  EXPECT_NEAR(areas[0], 1.0, 1e-9);  // single pixel: its square
  EXPECT_NEAR(areas[1], 5.0, 1e-9);  // line: square caps
  EXPECT_NEAR(areas[2], 9.0, 1e-9);
  EXPECT_NEAR(areas[3], 900.0, 1e-6);
}

TEST(Extraction, EmptyAndBlackMasksGiveNoObject) {
  EXPECT_TRUE(extractObjects(cv::Mat1b()).empty());
  EXPECT_TRUE(extractObjects(cv::Mat1b(kSize, uchar(0))).empty());
}

TEST(Extraction, MinimumHoleArea) {
  cv::Mat1b m(kSize, uchar(0));
  m(cv::Rect(100, 100, 200, 200)).setTo(255);
  m(cv::Rect(150, 150, 2, 2)).setTo(0);    // tiny hole
  m(cv::Rect(200, 200, 50, 50)).setTo(0);  // real hole
  ExtractionParams p;
  EXPECT_EQ(extractObjects(m, p).at(0).contours.size(), 3u);
  p.min_hole_area_px2 = 20;
  EXPECT_EQ(extractObjects(m, p).at(0).contours.size(), 2u);
}

TEST(Selection, LargestSmallestClosestFarthest) {
  cv::Mat1b m(kSize, uchar(0));
  cv::circle(m, {100, 100}, 20, cv::Scalar(255), cv::FILLED);  // small, top-left
  cv::circle(m, {340, 250}, 40, cv::Scalar(255), cv::FILLED);  // large, near the centre
  cv::circle(m, {520, 380}, 30, cv::Scalar(255), cv::FILLED);  // medium, bottom-right
  const auto objs = extractObjects(m);
  ASSERT_EQ(objs.size(), 3u);
  auto centreOf = [&](int i) { return objs.at(static_cast<std::size_t>(i)).moments.centroid_px; };
  const cv::Point2d image_centre(319.5, 239.5);
  EXPECT_NEAR(centreOf(selectObject(objs, ObjectSelection::Largest, image_centre)).x, 340, 0.5);
  EXPECT_NEAR(centreOf(selectObject(objs, ObjectSelection::Smallest, image_centre)).x, 100, 0.5);
  EXPECT_NEAR(centreOf(selectObject(objs, ObjectSelection::Closest, image_centre)).x, 340, 0.5);
  EXPECT_NEAR(centreOf(selectObject(objs, ObjectSelection::Farthest, image_centre)).x, 100, 0.5);
  // A settable reference point, e.g. the previous centroid.
  EXPECT_NEAR(centreOf(selectObject(objs, ObjectSelection::Closest, {550, 390})).x, 520, 0.5);
  EXPECT_NEAR(centreOf(selectObject(objs, ObjectSelection::Farthest, {550, 390})).x, 100, 0.5);
  EXPECT_EQ(selectObject({}, ObjectSelection::Largest, image_centre), -1);
}

TEST(Selection, StringConversions) {
  for (auto s : {ObjectSelection::Largest, ObjectSelection::Smallest, ObjectSelection::Closest,
                 ObjectSelection::Farthest})
    EXPECT_EQ(objectSelectionFromString(toString(s)), s);
  EXPECT_ANY_THROW(objectSelectionFromString("biggest"));
}

TEST(ContourOps, SignedAreaAndNormalsOfAScreenClockwiseSquare) {
  // (0,0) -> (10,0) -> (10,10) -> (0,10): right, down, left = clockwise on screen.
  const std::vector<cv::Point2d> sq = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  EXPECT_DOUBLE_EQ(signedAreaScreen(sq), 100.0);
  std::vector<cv::Point2d> rev(sq.rbegin(), sq.rend());
  EXPECT_DOUBLE_EQ(signedAreaScreen(rev), -100.0);
  const cv::Point2d n0 = outwardNormal(sq, 0);  // top edge: outward is up (-v)
  EXPECT_DOUBLE_EQ(n0.x, 0.0);
  EXPECT_DOUBLE_EQ(n0.y, -1.0);
  const cv::Point2d n1 = outwardNormal(sq, 1);  // right edge: outward is +u
  EXPECT_DOUBLE_EQ(n1.x, 1.0);
  const cv::Point2d v0 = vertexOutwardNormal(sq, 0);  // corner (0,0): out is (-1,-1)/sqrt 2
  EXPECT_NEAR(v0.x, -std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(v0.y, -std::sqrt(0.5), 1e-12);
  std::vector<cv::Point2d> grown;
  offsetOutward(sq, 1.0, grown);
  EXPECT_NEAR(signedAreaScreen(grown), 144.0, 1e-9);
}

TEST(ContourOps, SmoothingPreservesAStraightLineAndACircleCentroid) {
  std::vector<cv::Point2d> c;
  for (int i = 0; i < 200; ++i)
    c.emplace_back(100 + 50 * std::cos(2 * CV_PI * i / 200), 80 + 50 * std::sin(2 * CV_PI * i / 200));
  std::vector<cv::Point2d> s;
  smoothClosedContour(c, 3.0, s);
  ASSERT_EQ(s.size(), c.size());
  cv::Point2d mean(0, 0);
  for (auto p : s) mean += p;
  mean /= 200.0;
  EXPECT_NEAR(mean.x, 100, 1e-9);
  EXPECT_NEAR(mean.y, 80, 1e-9);
  // Short contours (kernel longer than the contour) wrap without crashing.
  const std::vector<cv::Point2d> tri = {{0, 0}, {4, 0}, {0, 4}};
  smoothClosedContour(tri, 5.0, s);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_NEAR(s[0].x, 4.0 / 3, 0.2);
}

TEST(ContourOps, PixelBorderMomentsAnyOrientation) {
  // A 3x2 block of pixels, border traced either way round: exact pixel moments.
  const std::vector<cv::Point> cw = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}};
  const std::vector<cv::Point> ccw(cw.rbegin(), cw.rend());
  for (const auto* b : {&cw, &ccw}) {
    const ShapeMoments m = pixelBorderMoments({b}, {true});
    EXPECT_NEAR(m.area_px2, 6.0, 1e-9);
    EXPECT_NEAR(m.centroid_px.x, 1.0, 1e-9);
    EXPECT_NEAR(m.centroid_px.y, 0.5, 1e-9);
    EXPECT_NEAR(m.mu20, 6 * (2.0 / 3 + 1.0 / 12), 1e-9);  // pixel centres var 2/3, plus 1/12 per unit square
  }
}

TEST(ContourOps, PixelBorderMomentsEqualPolygonMomentsOfTheSameBorders) {
  // The raw-border path (a table of turns) against the general polygon path (unit
  // vectors and a division a vertex) on the same borders: random blobs with holes.
  for (int seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    cv::Mat1f noise(120, 160);
    cv::RNG rng(static_cast<std::uint64_t>(seed));
    rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
    cv::GaussianBlur(noise, noise, cv::Size(), 3.0);
    cv::Mat1b mask = noise > 0.5;
    std::vector<std::vector<cv::Point>> borders;
    std::vector<cv::Vec4i> hierarchy;
    cv::findContours(mask, borders, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
    int compared = 0;
    for (std::size_t i = 0; i < borders.size(); ++i) {
      if (hierarchy[i][3] >= 0 || borders[i].size() < 3) continue;
      std::vector<const std::vector<cv::Point>*> raw{&borders[i]};
      for (int h = hierarchy[i][2]; h >= 0; h = hierarchy[static_cast<std::size_t>(h)][0])
        raw.push_back(&borders[static_cast<std::size_t>(h)]);
      std::vector<bool> external(raw.size(), false);
      external[0] = true;
      // The same polygons, oriented as pixelBorderMoments traverses them (index 0 kept).
      std::vector<std::vector<cv::Point2d>> polys;
      for (std::size_t k = 0; k < raw.size(); ++k) {
        const auto& b = *raw[k];
        const double a = signedAreaScreen(b);
        const bool reverse = external[k] ? a < 0 : a > 0;
        std::vector<cv::Point2d> q;
        for (std::size_t j = 0; j < b.size(); ++j) {
          const cv::Point& p = b[reverse && j != 0 ? b.size() - j : j];
          q.emplace_back(p.x, p.y);
        }
        polys.push_back(q);
      }
      const ShapeMoments fast = pixelBorderMoments(raw, external), general = polygonMoments(polys);
      const double scale = std::max(1.0, std::abs(general.area_px2));
      EXPECT_NEAR(fast.area_px2, general.area_px2, 1e-9 * scale);
      EXPECT_NEAR(fast.centroid_px.x, general.centroid_px.x, 1e-9);
      EXPECT_NEAR(fast.centroid_px.y, general.centroid_px.y, 1e-9);
      EXPECT_NEAR(fast.mu20, general.mu20, 1e-9 * scale * scale);
      EXPECT_NEAR(fast.mu11, general.mu11, 1e-9 * scale * scale);
      EXPECT_NEAR(fast.mu02, general.mu02, 1e-9 * scale * scale);
      ++compared;
    }
    EXPECT_GT(compared, 3);
  }
}

TEST(ContourOps, MSampleIndices) {
  EXPECT_EQ(mSampleIndices(10, 3), (std::vector<int>{0, 3, 6, 9}));
  EXPECT_EQ(mSampleIndices(9, 3), (std::vector<int>{0, 3, 6}));
  EXPECT_EQ(mSampleIndices(0, 3), std::vector<int>{});
  EXPECT_EQ(mSampleIndices(3, 0), (std::vector<int>{0, 1, 2}));  // m clamped to 1
}

}  // namespace
}  // namespace gw
