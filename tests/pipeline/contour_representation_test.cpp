// The contour representation filter: each method on a synthetic object with a
// hole (polygon vertices recovered on a pentagon, the spline within its
// accuracy), the vertex budget shared by the three polygons, and the engine
// filling FrameResult::contour (recomputed on a parameter change, reused when
// nothing it depends on changed, GA progress reported per generation).
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/contour_representation.hpp"
#include "pipeline/engine.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

/// A 60 x 35 px ellipse sampled at 360 points (the spline's case), clockwise on screen.
Contour ellipse() {
  Contour c;
  for (int i = 0; i < 360; ++i) {
    const double t = 2 * M_PI * i / 360;  // v down: increasing t runs clockwise on screen
    c.points.emplace_back(65 + 60 * std::cos(t), 60 + 35 * std::sin(t));
  }
  return c;
}

/// A pentagon sampled every px (corners are points) with a square hole, as an ObjectDescription.
ObjectDescription pentagonObject(std::vector<int>* corners) {
  const std::vector<cv::Point2d> c{{10, 10}, {90, 5}, {120, 60}, {60, 110}, {5, 80}};
  ObjectDescription obj;
  Contour outer, hole;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const cv::Point2d a = c[i], b = c[(i + 1) % c.size()];
    const int steps = static_cast<int>(std::round(cv::norm(b - a)));
    corners->push_back(static_cast<int>(outer.points.size()));
    for (int k = 0; k < steps; ++k) outer.points.push_back(a + (b - a) * (static_cast<double>(k) / steps));
  }
  for (int k = 0; k < 80; ++k) {  // a 20 px square hole
    const int side = k / 20, t = k % 20;
    const cv::Point2d corner[4] = {{50, 40}, {50, 60}, {70, 60}, {70, 40}};
    hole.points.push_back(corner[side] + (corner[(side + 1) % 4] - corner[side]) * (t / 20.0));
  }
  hole.external = false;
  obj.contours = {outer, hole};
  return obj;
}

struct MethodCase {
  ContourMethod method;
  const char* name;
};

class EachMethod : public testing::TestWithParam<MethodCase> {};

TEST_P(EachMethod, RepresentsTheExternalContourAndTheHole) {
  std::vector<int> corners;
  ObjectDescription obj = pentagonObject(&corners);
  ContourRepresentationParams p;
  p.method = GetParam().method;
  if (p.method == ContourMethod::BSpline) obj.contours[0] = ellipse();
  p.ga.nd_threshold = 5;
  p.ga.evaluation = PolygonEvaluation::ErrorNd;
  p.ga.error = PolygonErrorFunction::E2;
  p.ga.ga.population = 100;
  p.ga.ga.max_generations = 60;
  p.spline.accuracy_px = 1.0;
  const ContourRepresentationResult r = representContours(obj, p);
  ASSERT_EQ(r.contours.size(), 2u);
  const ContourShape& ext = r.contours[0];
  EXPECT_TRUE(ext.error.empty()) << ext.error;
  if (p.method == ContourMethod::BSpline) {
    ASSERT_TRUE(ext.spline.has_value());
    EXPECT_TRUE(ext.spline->converged);
    EXPECT_LE(ext.spline->achieved_accuracy_px, 1.0);
    EXPECT_FALSE(ext.polygon.has_value());
  } else {
    ASSERT_TRUE(ext.polygon.has_value());
    EXPECT_EQ(ext.polygon->vertices, corners);  // the pentagon's own vertices
    ASSERT_TRUE(r.contours[1].polygon.has_value());
    if (p.method == ContourMethod::DouglasPeucker)  // the largest count <= the budget DP can reach
      EXPECT_LE(r.contours[1].polygon->errors.n_d, 5);
    else
      EXPECT_EQ(r.contours[1].polygon->errors.n_d, 5);  // same budget on the hole
    EXPECT_NEAR(r.contours[1].polygon->errors.e2_px2, 0.0, 1e-9);
  }
  p.holes = false;
  EXPECT_EQ(representContours(obj, p).contours.size(), 1u);
}

INSTANTIATE_TEST_SUITE_P(Methods, EachMethod,
                         testing::Values(MethodCase{ContourMethod::GaPolygon, "ga"},
                                         MethodCase{ContourMethod::OptimalPolygon, "optimal"},
                                         MethodCase{ContourMethod::DouglasPeucker, "dp"},
                                         MethodCase{ContourMethod::BSpline, "bspline"}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ContourRepresentation, NoneAndTooSmallContoursSayWhy) {
  std::vector<int> corners;
  ContourRepresentationParams p;
  EXPECT_TRUE(representContours(pentagonObject(&corners), p).empty());
  ObjectDescription tiny;
  tiny.contours.resize(1);
  tiny.contours[0].points = {{0, 0}, {1, 0}};
  p.method = ContourMethod::OptimalPolygon;
  const auto r = representContours(tiny, p);
  ASSERT_EQ(r.contours.size(), 1u);
  EXPECT_FALSE(r.contours[0].error.empty());
  EXPECT_FALSE(r.contours[0].polygon.has_value());
}

class OneImage : public FrameSource {
 public:
  std::string description() const override { return "one image"; }
  bool isStereo() const override { return false; }
  int frameCount() const override { return 1; }
  std::optional<StereoFrame> next() override {
    if (done_) return std::nullopt;
    done_ = true;
    StereoFrame f;
    f.left = test::drawPolygon({320, 240}, test::rotatedRect({160, 120}, 120, 50, 15));
    return f;
  }
  void rewind() override { done_ = false; }

 private:
  bool done_ = false;
};

TEST(ContourRepresentation, TheEngineFillsTheFrameResultAndReusesAnUnchangedResult) {
  Engine e;
  e.setSource(std::make_unique<OneImage>());
  int progress_calls = 0;
  e.setContourProgress([&](int contour, const GaResult& g) {
    EXPECT_EQ(contour, 0);
    EXPECT_EQ(g.history.size(), static_cast<std::size_t>(g.generations) + 1);
    ++progress_calls;
    return true;
  });
  auto r = e.step();
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->contour.method, ContourMethod::None);
  EXPECT_TRUE(r->contour.contours.empty());
  e.parameters().set("contour_representation", std::string("ga"));
  e.parameters().set("ga_population", std::int64_t{40});
  e.parameters().set("ga_generations", std::int64_t{25});
  r = e.reprocess();
  ASSERT_EQ(r->contour.contours.size(), 1u);
  ASSERT_TRUE(r->contour.contours[0].polygon.has_value());
  EXPECT_EQ(r->contour.contours[0].polygon->generations, 25);
  EXPECT_FALSE(r->contour.reused);
  EXPECT_EQ(progress_calls, 25);
  EXPECT_GT(r->timings.contour_ms, 0.0);
  r = e.reprocess();  // same contour, same parameters
  EXPECT_TRUE(r->contour.reused);
  EXPECT_EQ(progress_calls, 25);
  e.parameters().set("contour_representation", std::string("bspline"));
  r = e.reprocess();
  ASSERT_EQ(r->contour.contours.size(), 1u);
  EXPECT_TRUE(r->contour.contours[0].spline.has_value());
  EXPECT_FALSE(r->contour.reused);
}

}  // namespace
}  // namespace gw
