// The rendered silhouette against the analytic projection of the polygon
// (area and centroid), the rasterizer on known shapes, noise determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "simulation/planar_object.hpp"
#include "simulation/polygon_raster.hpp"
#include "simulation/scene.hpp"
#include "simulation/stereo_renderer.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

TEST(Rasterizer, AxisAlignedSquareHasExactCoverage) {
  // Square [10.25, 20.75] x [5.25, 9.5] in pixel coordinates: area 10.5 * 4.25.
  const std::vector<Ring2d> sq{{{10.25, 5.25}, {20.75, 5.25}, {20.75, 9.5}, {10.25, 9.5}}};
  const Coverage c = rasterizeCoverage(sq, {40, 20});
  EXPECT_NEAR(cv::sum(c.alpha)[0], 10.5 * 4.25, 1e-4);
  // Pixel column 10 covers [9.5, 10.5): 0.25 inside; row 5 covers [4.5, 5.5): 0.25 inside.
  auto at = [&](int v, int u) { return c.roi.contains({u, v}) ? c.alpha(v - c.roi.y, u - c.roi.x) : 0.0f; };
  EXPECT_NEAR(at(6, 10), 0.25, 1e-6);
  EXPECT_NEAR(at(7, 15), 1.0, 1e-6);
  EXPECT_NEAR(at(5, 15), 0.25, 1e-6);
  EXPECT_NEAR(at(5, 10), 0.0625, 1e-6);
  EXPECT_NEAR(at(9, 15), 1.0, 1e-6);
  EXPECT_NEAR(at(10, 15), 0.0, 1e-6);
}

TEST(Rasterizer, SlantedEdgesAreExact) {
  // A triangle with arbitrary slopes: total coverage = analytic area.
  const std::vector<Ring2d> t{{{3.3, 2.7}, {37.9, 11.2}, {12.4, 18.6}}};
  const Coverage c = rasterizeCoverage(t, {40, 20});
  EXPECT_NEAR(cv::sum(c.alpha)[0], std::abs(signedArea(t[0])), 1e-3);
}

TEST(Rasterizer, HolesAreEvenOdd) {
  const std::vector<Ring2d> rings{{{0, 0}, {30, 0}, {30, 30}, {0, 30}},
                                  {{10, 10}, {20, 10}, {20, 20}, {10, 20}}};
  const Coverage c = rasterizeCoverage(rings, {64, 64});
  EXPECT_NEAR(cv::sum(c.alpha)[0], 900.0 - 100.0, 1e-3);
  EXPECT_NEAR(c.alpha(15 - c.roi.y, 15 - c.roi.x), 0.0, 1e-6);
}

TEST(Rasterizer, ClipsToTheImage) {
  const std::vector<Ring2d> r{{{-50, -50}, {10, -50}, {10, 10}, {-50, 10}}};
  const Coverage c = rasterizeCoverage(r, {20, 20});
  // Inside the image: [-0.5, 10] x [-0.5, 10]
  EXPECT_NEAR(cv::sum(c.alpha)[0], 10.5 * 10.5, 1e-3);
  EXPECT_TRUE(rasterizeCoverage({{{100, 100}, {110, 100}, {110, 110}}}, {20, 20}).empty());
}

PlanarObject wrench() { return PlanarObject::polygon("wrench", builtinWrenchOutline()); }

PlanarObject plateWithHole() {
  PlanarObject o = PlanarObject::rectangle("plate", 0.09, 0.06);
  PlanarObject h = PlanarObject::circle("h", 0.012);
  for (auto& p : h.outline_m) p.x += 0.015;
  o.holes_m.push_back(h.outline_m);
  return o;
}

struct SilhouetteCase {
  const char* name;
  int shape;  // 0 wrench, 1 plate with hole, 2 circle
  double x_m, y_m, yaw_deg, depth_m;
  double ee_yaw_deg;  // end-effector yaw
  CameraSide side;
};

void PrintTo(const SilhouetteCase& c, std::ostream* os) { *os << c.name; }

class SilhouetteVsAnalytic : public ::testing::TestWithParam<SilhouetteCase> {};

TEST_P(SilhouetteVsAnalytic, AreaAndCentroidWithinAPixel) {
  const SilhouetteCase k = GetParam();
  SCOPED_TRACE(::testing::Message() << k.name << " " << toString(k.side));
  PlanarObject o = k.shape == 0 ? wrench() : k.shape == 1 ? plateWithHole() : PlanarObject::circle("c", 0.03);
  o.x_m = k.x_m;
  o.y_m = k.y_m;
  o.yaw_rad = k.yaw_deg * CV_PI / 180;
  o.depth_m = k.depth_m;
  o.gray = 40;
  const StereoCalibration calib =
      StereoCalibration::symmetric(CameraIntrinsics::ideal({640, 480}, 800), 0.12, 0.1);
  RenderSettings rs;  // no noise, blur or gradient
  rs.background_gray = 200;
  const StereoRenderer renderer(calib, rs);
  const Eigen::Isometry3d wMe = poseXyzYaw(0.0, 0.0, 0.0, k.ee_yaw_deg * CV_PI / 180);
  const cv::Mat1b img = renderer.render(k.side, {o}, wMe, 0);
  auto rings = projectObject(o, renderer.cameraPose(k.side, wMe), calib.camera(k.side));
  ASSERT_TRUE(rings);
  const PolygonMoments analytic = polygonMoments(*rings);
  ASSERT_GT(analytic.area, 100.0);

  // Coverage-weighted moments (gray is linear in coverage without noise).
  double area = 0, mx = 0, my = 0;
  int thresholded = 0;
  double tx = 0, ty = 0;
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u) {
      const double a = (200.0 - img(v, u)) / 160.0;
      area += a;
      mx += a * u;
      my += a * v;
      if (img(v, u) < 120) ++thresholded, tx += u, ty += v;
    }
  double perimeter = 0;
  for (const auto& r : *rings)
    for (std::size_t i = 0; i < r.size(); ++i) perimeter += cv::norm(r[i] - r[(i + 1) % r.size()]);
  // Coverage area: only 8-bit quantization error (<= 0.5/160 per boundary pixel).
  EXPECT_NEAR(area, analytic.area, 0.005 * perimeter);
  EXPECT_NEAR(mx / area, analytic.centroid.x, 0.02);
  EXPECT_NEAR(my / area, analytic.centroid.y, 0.02);
  // Thresholded silhouette: boundary within a pixel => area within 0.5 px x perimeter, centroid within 0.5
  // px.
  EXPECT_NEAR(thresholded, analytic.area, 0.5 * perimeter);
  EXPECT_NEAR(tx / thresholded, analytic.centroid.x, 0.5);
  EXPECT_NEAR(ty / thresholded, analytic.centroid.y, 0.5);
}

INSTANTIATE_TEST_SUITE_P(
    Poses, SilhouetteVsAnalytic,
    ::testing::Values(SilhouetteCase{"wrench left", 0, 0.0, 0.0, 0, 0.45, 0, CameraSide::Left},
                      SilhouetteCase{"wrench right", 0, 0.0, 0.0, 0, 0.45, 0, CameraSide::Right},
                      SilhouetteCase{"wrench rotated", 0, 0.01, -0.02, 37, 0.40, 0, CameraSide::Left},
                      SilhouetteCase{"wrench ee yaw", 0, 0.0, 0.0, 10, 0.5, -25, CameraSide::Right},
                      SilhouetteCase{"plate with hole", 1, 0.02, 0.01, -15, 0.42, 0, CameraSide::Left},
                      SilhouetteCase{"plate near", 1, 0.0, 0.0, 5, 0.25, 10, CameraSide::Right},
                      SilhouetteCase{"circle far", 2, -0.05, 0.03, 0, 0.9, 0, CameraSide::Left}),
    [](const auto& info) { return test::testName(info.param.name); });

TEST(StereoRenderer, TiltedHeadStillMatchesProjection) {
  PlanarObject o = wrench();
  o.depth_m = 0.45;
  const StereoCalibration calib =
      StereoCalibration::symmetric(CameraIntrinsics::ideal({640, 480}, 800), 0.12, 0.1);
  RenderSettings rs;
  const StereoRenderer renderer(calib, rs);
  Eigen::Isometry3d wMe = Eigen::Isometry3d::Identity();
  wMe.linear() = Eigen::AngleAxisd(0.15, Eigen::Vector3d(1, 0.5, 0).normalized()).toRotationMatrix();
  const cv::Mat1b img = renderer.render(CameraSide::Left, {o}, wMe, 0);
  auto rings = projectObject(o, renderer.cameraPose(CameraSide::Left, wMe), calib.left);
  ASSERT_TRUE(rings);
  const double analytic = polygonMoments(*rings).area;
  double area = 0;
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u)
      area += (rs.background_gray - img(v, u)) / (rs.background_gray - o.gray);
  EXPECT_NEAR(area, analytic, 0.01 * analytic);
}

TEST(StereoRenderer, HomographyAgreesWithPointProjection) {
  PlanarObject o = wrench();
  o.x_m = 0.02;
  o.yaw_rad = 0.4;
  const CameraIntrinsics cam = CameraIntrinsics::ideal({640, 480}, 700);
  const Eigen::Isometry3d wMc = poseXyzYaw(0.01, -0.02, -0.1, 0.2);
  const Eigen::Matrix3d H = objectToImageHomography(o, wMc, cam);
  auto rings = projectObject(o, wMc, cam);
  ASSERT_TRUE(rings);
  for (std::size_t i = 0; i < o.outline_m.size(); ++i) {
    const Eigen::Vector3d q = H * Eigen::Vector3d(o.outline_m[i].x, o.outline_m[i].y, 1.0);
    EXPECT_NEAR(q.x() / q.z(), (*rings)[0][i].x, 1e-9);
    EXPECT_NEAR(q.y() / q.z(), (*rings)[0][i].y, 1e-9);
  }
}

TEST(StereoRenderer, NoiseIsSeededAndHasTheRequestedSigma) {
  const StereoCalibration calib =
      StereoCalibration::symmetric(CameraIntrinsics::ideal({320, 240}, 400), 0.1, 0.1);
  RenderSettings rs;
  rs.background_gray = 128;
  rs.noise_sigma_gray = 4.0;
  rs.seed = 42;
  const StereoRenderer a(calib, rs), b(calib, rs);
  const cv::Mat1b f0 = a.render(CameraSide::Left, {}, Eigen::Isometry3d::Identity(), 0);
  const cv::Mat1b g0 = b.render(CameraSide::Left, {}, Eigen::Isometry3d::Identity(), 0);
  const cv::Mat1b f1 = a.render(CameraSide::Left, {}, Eigen::Isometry3d::Identity(), 1);
  EXPECT_EQ(cv::norm(f0, g0, cv::NORM_L1), 0.0);
  EXPECT_GT(cv::norm(f0, f1, cv::NORM_L1), 0.0);
  cv::Scalar mean, sd;
  cv::meanStdDev(f0, mean, sd);
  EXPECT_NEAR(mean[0], 128.0, 0.3);
  EXPECT_NEAR(sd[0], 4.0, 0.3);
  rs.seed = 43;
  const StereoRenderer c(calib, rs);
  EXPECT_GT(cv::norm(f0, c.render(CameraSide::Left, {}, Eigen::Isometry3d::Identity(), 0), cv::NORM_L1), 0.0);
}

TEST(StereoRenderer, GradientAndFingers) {
  const StereoCalibration calib =
      StereoCalibration::symmetric(CameraIntrinsics::ideal({320, 240}, 400), 0.1, 0.1);
  RenderSettings rs;
  rs.background_gray = 150;
  rs.gradient_u = 0.2;
  rs.fingers.visible = true;
  rs.fingers.opening_m = 0.08;
  rs.fingers.offset_y_m = 0.02;
  rs.fingers.tip_z_m = 0.0;
  rs.fingers.gray = 20;
  const StereoRenderer r(calib, rs);
  const cv::Mat1b img = r.render(CameraSide::Left, {}, Eigen::Isometry3d::Identity(), 0);
  EXPECT_LT(img(5, 5), img(5, 314));  // brighter to the right
  // A finger tip centre, projected through the mount, is dark.
  auto p = projectFromEndEffector(calib, CameraSide::Left, Eigen::Vector3d(-0.04, 0.02, 0.0));
  ASSERT_TRUE(p && calib.left.contains(*p));
  EXPECT_LT(img(cvRound(p->y), cvRound(p->x)), 40);
}

TEST(PlanarObject, SilhouetteKeepsHolesAndScale) {
  cv::Mat1b m = cv::Mat1b::zeros(200, 300);
  cv::rectangle(m, cv::Rect(50, 40, 200, 100), 255, cv::FILLED);
  cv::circle(m, {150, 90}, 20, 0, cv::FILLED);
  const PlanarObject o = PlanarObject::fromSilhouette("s", m, 0.2);
  EXPECT_EQ(o.holes_m.size(), 1u);
  const double scale = 0.2 / 200;  // bounding box 200 px wide
  // Traced 0.25 px inside the pixel edges (perimeter ~725 px): within 1.5 %.
  EXPECT_NEAR(o.area_m2(), (200 * 100 - CV_PI * 400) * scale * scale, 0.015 * o.area_m2());
  EXPECT_NEAR(o.centroid_m().x, 0, 1e-9);
  EXPECT_NEAR(o.centroid_m().y, 0, 1e-9);
  EXPECT_THROW(PlanarObject::fromSilhouette("empty", cv::Mat1b::zeros(10, 10), 0.1), ParameterError);
}

}  // namespace
}  // namespace gw

namespace gw {
namespace {

TEST(StereoRenderer, RegionBlurEqualsFullImageBlur) {
  PlanarObject a = wrench(), b = PlanarObject::circle("far", 0.01);
  a.depth_m = b.depth_m = 0.45;
  b.x_m = -0.12;
  b.y_m = 0.08;
  const StereoCalibration calib =
      StereoCalibration::symmetric(CameraIntrinsics::ideal({640, 480}, 800), 0.12, 0.1);
  RenderSettings rs;
  rs.gradient_u = 0.15;
  rs.vignetting = 0.1;
  const StereoRenderer sharp(calib, rs);
  rs.blur_sigma_px = 1.2;
  const StereoRenderer blurred(calib, rs);
  for (CameraSide side : {CameraSide::Left, CameraSide::Right}) {
    cv::Mat1b ref = sharp.render(side, {a, b}, Eigen::Isometry3d::Identity(), 0);
    cv::GaussianBlur(ref, ref, cv::Size(0, 0), 1.2);
    const cv::Mat1b got = blurred.render(side, {a, b}, Eigen::Isometry3d::Identity(), 0);
    EXPECT_LE(cv::norm(ref, got, cv::NORM_INF), 1.0) << toString(side);
  }
}

}  // namespace
}  // namespace gw

namespace gw {
namespace {

TEST(StereoRenderer, TexturedObjectShowsItsTexture) {
  // A 200x100 px "photo": left half dark, right half light; the mask is the whole rectangle.
  cv::Mat1b mask = cv::Mat1b::zeros(120, 220), photo(120, 220, static_cast<uchar>(0));
  cv::rectangle(mask, cv::Rect(10, 10, 200, 100), 255, cv::FILLED);
  photo(cv::Rect(10, 10, 100, 100)).setTo(50);
  photo(cv::Rect(110, 10, 100, 100)).setTo(150);
  PlanarObject o = PlanarObject::fromSilhouette("photo", mask, 0.1);
  o.texture = photo;
  o.depth_m = 0.4;
  const StereoCalibration calib =
      StereoCalibration::symmetric(CameraIntrinsics::ideal({640, 480}, 800), 0.12, 0.1);
  RenderSettings rs;
  rs.background_gray = 220;
  const StereoRenderer r(calib, rs);
  const Eigen::Isometry3d wMc = r.cameraPose(CameraSide::Left, Eigen::Isometry3d::Identity());
  const cv::Mat1b img = r.render(CameraSide::Left, {o}, Eigen::Isometry3d::Identity(), 0);
  // Object points a quarter of the width from each end (object frame metres).
  for (auto [x_m, expected] : {std::pair{-0.025, 50}, std::pair{0.025, 150}}) {
    auto p = project(calib.left, wMc.inverse() * o.wMo() * Eigen::Vector3d(x_m, 0, 0));
    ASSERT_TRUE(p);
    EXPECT_NEAR(img(cvRound(p->y), cvRound(p->x)), expected, 2) << x_m;
  }
}

}  // namespace
}  // namespace gw
