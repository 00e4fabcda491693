// The walls of a thick object (perception/object_walls.hpp): a prism rendered with walls of the
// floor's own colour and a shadow beyond its base is segmented whole (the sweep of its top face),
// and the model's offset and convergence are found; a flat object with a soft shadow, and a gray
// image under auto, get no walls. Known answers: the renderer below draws each top rectangle's
// sweep with fillConvexPoly, independently of sweepObject()'s warps.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "perception/object_walls.hpp"
#include "perception/perception.hpp"

namespace gw {
namespace {

/// A prism seen from above: top rectangles (the top face), base point b(p) = p + k (p - nadir).
struct PrismScene {
  std::vector<cv::Rect> top;
  cv::Point2d nadir_px;
  double k = 0;                ///< -h / Z; 0 = a flat object
  cv::Point2d light_px{0, 0};  ///< shadow offset beyond the base
  double shadow_drop = 0;      ///< gray levels
  double shadow_blur_px = 1.5;

  cv::Point2d base(cv::Point2d p) const { return p + k * (p - nadir_px); }
  /// Union over t in [0, 1] of the rectangles moved by t (b(p) - p) (then by `extra` t).
  cv::Mat1b sweep(cv::Size size, bool to_base, cv::Point2d extra) const {
    cv::Mat1b m = cv::Mat1b::zeros(size);
    for (const cv::Rect& r : top)
      for (int i = 0; i <= 60; ++i) {
        const double t = i / 60.0;
        std::vector<cv::Point> poly;
        for (cv::Point2d c : {cv::Point2d(r.x, r.y), cv::Point2d(r.br().x, r.y), cv::Point2d(r.br()),
                              cv::Point2d(r.x, r.br().y)}) {
          const cv::Point2d b = to_base ? base(c) : c;
          const cv::Point2d q = to_base ? c + t * (b - c) : b + t * extra;
          poly.emplace_back(static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y)));
        }
        cv::fillConvexPoly(m, poly, 255);
      }
    return m;
  }
  cv::Mat1b silhouette(cv::Size size) const { return sweep(size, true, {}); }

  /// BGR image: a light gray floor (180, blotches, noise), walls at the floor's mean, the top
  /// face at 215, the shadow beyond the base.
  cv::Mat3b render(cv::Size size, int seed) const {
    cv::RNG rng(static_cast<uint64_t>(seed));
    cv::Mat1f floor(size), blotch(size);
    rng.fill(blotch, cv::RNG::NORMAL, 0, 1);
    cv::GaussianBlur(blotch, blotch, cv::Size(0, 0), 30);
    double lo = 0, hi = 0;
    cv::minMaxLoc(blotch, &lo, &hi);
    rng.fill(floor, cv::RNG::NORMAL, 180, 1.0);
    floor += (blotch - (lo + hi) / 2) * (8 / std::max(1e-9, hi - lo));
    const cv::Mat1b sil = silhouette(size);
    if (shadow_drop > 0) {
      cv::Mat1b shadow = cv::Mat1b::zeros(size);
      for (const cv::Rect& r : top) {
        for (int i = 0; i <= 60; ++i) {
          std::vector<cv::Point> poly;
          for (cv::Point2d c : {cv::Point2d(r.x, r.y), cv::Point2d(r.br().x, r.y), cv::Point2d(r.br()),
                                cv::Point2d(r.x, r.br().y)}) {
            const cv::Point2d q = base(c) + (i / 60.0) * light_px;
            poly.emplace_back(static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y)));
          }
          cv::fillConvexPoly(shadow, poly, 255);
        }
      }
      cv::Mat1f s;
      shadow.convertTo(s, CV_32F, 1.0 / 255);
      cv::GaussianBlur(s, s, cv::Size(0, 0), shadow_blur_px);
      floor -= s * shadow_drop;
    }
    cv::Mat1f walls(size);
    rng.fill(walls, cv::RNG::NORMAL, 180, 1.0);
    walls.copyTo(floor, sil);
    cv::Mat1b top_face = cv::Mat1b::zeros(size);
    for (const cv::Rect& r : top) top_face(r).setTo(255);
    floor.setTo(215, top_face);
    cv::Mat1b gray;
    floor.convertTo(gray, CV_8U);
    cv::Mat3b bgr;
    cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
    return bgr;
  }
};

/// A ladder: two rails and three rungs.
std::vector<cv::Rect> ladderTop() {
  return {{100, 150, 300, 14},
          {100, 250, 300, 14},
          {130, 140, 12, 140},
          {245, 140, 12, 140},
          {360, 140, 12, 140}};
}

double wallsIou(const cv::Mat1b& a, const cv::Mat1b& b) {
  return static_cast<double>(cv::countNonZero(a & b)) / std::max(1, cv::countNonZero(a | b));
}

struct WallCase {
  const char* name;
  cv::Point2d nadir_px;
  double k;
};

class PrismWalls : public ::testing::TestWithParam<WallCase> {};

TEST_P(PrismWalls, AreFoundFromTheirBaseEdgeAndAdded) {
  const WallCase& wc = GetParam();
  SCOPED_TRACE(wc.name);
  PrismScene scene;
  scene.top = ladderTop();
  scene.nadir_px = wc.nadir_px;
  scene.k = wc.k;
  // The shadow lies beyond the base, along the walls' side.
  const cv::Point2d mid = scene.base({250, 210}) - cv::Point2d(250, 210);
  scene.light_px = mid * (8.0 / std::max(1e-9, std::hypot(mid.x, mid.y)));
  scene.shadow_drop = 25;
  const cv::Size size(512, 420);
  const cv::Mat3b image = scene.render(size, 7);
  const cv::Mat1b truth = scene.silhouette(size);

  PerceptionParams off;
  off.walls.mode = ObjectWallsMode::Off;
  const PerceptionResult flat = perceive(image, off);
  ASSERT_EQ(flat.status, PerceptionStatus::Ok) << flat.message;
  EXPECT_LT(wallsIou(flat.binarization.mask, truth), 0.75);  // the top face only

  const PerceptionResult r = perceive(image, PerceptionParams{});
  ASSERT_EQ(r.status, PerceptionStatus::Ok) << r.message;
  ASSERT_TRUE(r.walls.searched);
  EXPECT_TRUE(r.walls.applied) << r.walls.message;
  EXPECT_GT(r.walls.evidence_ratio, 10.0) << r.walls.message;
  EXPECT_GT(wallsIou(r.binarization.mask, truth), 0.93) << r.walls.message;
  // The model's base of the top face's centre, against the scene's.
  const cv::Point2d c = r.walls.centre_px;
  const cv::Point2d want = scene.base(c) - c;
  const cv::Point2d got = wallOffsetAt(r.walls, c);
  EXPECT_LT(std::hypot(got.x - want.x, got.y - want.y), 2.0) << r.walls.message;
  EXPECT_NEAR(r.walls.convergence, wc.k, 0.012) << r.walls.message;
  EXPECT_NE(r.message.find("walls: offset"), std::string::npos) << r.message;
}

INSTANTIATE_TEST_SUITE_P(Views, PrismWalls,
                         ::testing::Values(WallCase{"nadir below", {260, 700}, -0.04},
                                           WallCase{"nadir left", {-300, 220}, -0.03},
                                           WallCase{"nadir above right", {700, -300}, -0.02},
                                           WallCase{"nadir below, tall", {250, 650}, -0.05}),
                         [](const auto& info) { return "Case" + std::to_string(info.index); });

TEST(PrismWalls, ASharpDarkShadowBeyondTheBaseDoesNotMoveThem) {
  PrismScene scene;
  scene.top = ladderTop();
  scene.nadir_px = {260, 650};
  scene.k = -0.025;  // walls about 11 px at the centre
  scene.light_px = {0, 12};
  scene.shadow_drop = 40;  // a dark shadow with a sharp far edge, 12 px beyond the base
  scene.shadow_blur_px = 1.0;
  const cv::Size size(512, 420);
  const cv::Mat3b image = scene.render(size, 11);
  const PerceptionResult r = perceive(image, PerceptionParams{});
  ASSERT_TRUE(r.walls.applied) << r.walls.message;
  const cv::Point2d c = r.walls.centre_px;
  const cv::Point2d want = scene.base(c) - c;
  const cv::Point2d got = wallOffsetAt(r.walls, c);
  EXPECT_LT(std::hypot(got.x - want.x, got.y - want.y), 3.0) << r.walls.message;
  EXPECT_GT(wallsIou(r.binarization.mask, scene.silhouette(size)), 0.93) << r.walls.message;
  EXPECT_LT(r.walls.edge_on_the_way, 0.5) << r.walls.message;
}

TEST(PrismWalls, AFlatObjectWithASoftShadowGetsNone) {
  PrismScene scene;
  scene.top = ladderTop();
  scene.light_px = {3, 9};
  scene.shadow_drop = 20;
  scene.shadow_blur_px = 5;  // a penumbra: no edge as sharp as a base's
  const cv::Mat3b image = scene.render({512, 420}, 3);
  const PerceptionResult r = perceive(image, PerceptionParams{});
  ASSERT_EQ(r.status, PerceptionStatus::Ok) << r.message;
  ASSERT_TRUE(r.walls.searched);
  EXPECT_FALSE(r.walls.applied) << r.walls.message;
  EXPECT_LT(r.walls.sharpness, 2.0);
  EXPECT_NE(r.message.find("walls: none"), std::string::npos) << r.message;
  PerceptionParams off;
  off.walls.mode = ObjectWallsMode::Off;
  EXPECT_EQ(cv::countNonZero(r.binarization.mask != perceive(image, off).binarization.mask), 0);
}

TEST(PrismWalls, AutoLeavesGrayImagesAloneAndOnSearchesThem) {
  PrismScene scene;
  scene.top = ladderTop();
  scene.nadir_px = {260, 700};
  scene.k = -0.04;
  scene.light_px = {0, 8};
  scene.shadow_drop = 25;
  cv::Mat1b gray;
  cv::cvtColor(scene.render({512, 420}, 5), gray, cv::COLOR_BGR2GRAY);
  const PerceptionResult automatic = perceive(gray, PerceptionParams{});
  EXPECT_FALSE(automatic.walls.searched);
  EXPECT_EQ(automatic.message.find("walls"), std::string::npos) << automatic.message;
  PerceptionParams on;
  on.walls.mode = ObjectWallsMode::On;
  const PerceptionResult r = perceive(gray, on);
  EXPECT_TRUE(r.walls.applied) << r.walls.message;
  EXPECT_GT(wallsIou(r.binarization.mask, scene.silhouette({512, 420})), 0.93);
}

TEST(PrismWalls, SweepObjectMovesEachPixelAlongTheModel) {
  cv::Mat1b mask = cv::Mat1b::zeros(100, 100);
  mask(cv::Rect(40, 40, 10, 10)).setTo(255);
  ObjectWallsResult w;
  w.offset_px = {0, 6};
  w.centre_px = {45, 45};
  const int added = sweepObject(mask, cv::Rect(0, 0, 100, 100), w);
  EXPECT_EQ(added, 10 * 6);
  EXPECT_EQ(cv::countNonZero(mask), 10 * 16);
  EXPECT_EQ(cv::countNonZero(mask(cv::Rect(40, 40, 10, 16))), 160);
}

}  // namespace
}  // namespace gw
