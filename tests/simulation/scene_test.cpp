// Scene files: every sample loads and renders, bad files are refused naming the
// field, JSON round trip; the simulated world as a FrameSource (timing, script, closed loop).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "simulation/scene.hpp"
#include "simulation/simulated_world.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

std::vector<std::string> sampleScenes() {
  std::vector<std::string> out;
  const auto dir = std::filesystem::path(test::sourceDir()) / "samples" / "scenes";
  if (!std::filesystem::is_directory(dir)) return out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".json") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(SampleScenes, ThereAreAtLeastThreeAndADefault) {
  const auto files = sampleScenes();
  EXPECT_GE(files.size(), 3u);
  EXPECT_TRUE(
      std::filesystem::exists(std::filesystem::path(test::sourceDir()) / "samples/scenes/default.json"));
}

TEST(SampleScenes, EveryFileLoadsAndShowsItsObjects) {
  for (const auto& path : sampleScenes()) {
    SCOPED_TRACE(path);
    SimulatedWorld world(loadScene(path));
    ASSERT_FALSE(world.scene().objects.empty());
    auto f = world.next();
    ASSERT_TRUE(f && f->usable() && f->stereo());
    EXPECT_EQ(f->left.size(), world.scene().calibration.left.imageSize());
    EXPECT_TRUE(f->wMe_truth.has_value());
    // The first object (target or landmark) is fully inside both images.
    for (CameraSide side : {CameraSide::Left, CameraSide::Right}) {
      auto rings = world.projectedObject(side, 0);
      ASSERT_TRUE(rings);
      for (const auto& p : (*rings)[0]) EXPECT_TRUE(world.scene().calibration.camera(side).contains(p)) << p;
    }
    // The object is visibly different from the background.
    double minv, maxv;
    cv::minMaxLoc(f->left, &minv, &maxv);
    EXPECT_GT(maxv - minv, 60);
  }
}

TEST(SampleScenes, DefaultHasAWrenchAndBuiltinIsValid) {
  const Scene s = loadScene(test::sourceDir() + "/samples/scenes/default.json");
  ASSERT_NE(s.target(), nullptr);
  EXPECT_EQ(s.target()->name, "wrench");
  const Scene b = builtinScene();
  EXPECT_NO_THROW(b.calibration.validate());
  EXPECT_NO_THROW(b.objects.at(0).validate("builtin"));
}

TEST(SceneFile, JsonRoundTrip) {
  const Scene a = loadScene(test::sourceDir() + "/samples/scenes/wrench_moving.json");
  const std::string path = test::tempDir() + "/s.json";
  saveScene(a, path);
  const Scene b = loadScene(path);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_NEAR(a.objects[i].area_m2(), b.objects[i].area_m2(), 1e-12);
    EXPECT_NEAR(a.objects[i].yaw_rad, b.objects[i].yaw_rad, 1e-12);
    EXPECT_EQ(a.objects[i].role, b.objects[i].role);
  }
  EXPECT_TRUE(a.wMe0.isApprox(b.wMe0, 1e-12));
  EXPECT_EQ(a.motion.segments.size(), b.motion.segments.size());
  EXPECT_NEAR(a.render.noise_sigma_gray, b.render.noise_sigma_gray, 1e-12);
  EXPECT_EQ(a.render.seed, b.render.seed);
}

struct BadScene {
  const char* what;
  const char* patch;     // JSON merged over a valid scene (null removes a key)
  const char* expected;  // substring of the error
};

void PrintTo(const BadScene& c, std::ostream* os) { *os << c.what; }

class BadSceneFiles : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadSceneFiles, AreRefusedNamingFileAndField) {
  const BadScene b = GetParam();
  SCOPED_TRACE(b.what);
  nlohmann::json j = sceneToJson(builtinScene());
  j.merge_patch(nlohmann::json::parse(b.patch));
  const std::string path = test::tempDir() + "/bad.json";
  std::ofstream(path) << j.dump();
  try {
    loadScene(path);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(b.expected), std::string::npos) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadSceneFiles,
    ::testing::Values(
        BadScene{"version", R"({"version": 2})", "version: unsupported version 2"},
        BadScene{"typo", R"({"objets": []})", "objets: unknown field"},
        BadScene{"no cameras", R"({"cameras": null})", "cameras: missing"},
        BadScene{"bad focal", R"({"cameras": {"left": {"intrinsics": {"f_m": -1}}}})",
                 "cameras.left.intrinsics.f_m"},
        BadScene{"no objects", R"({"objects": []})", "objects: must contain"},
        BadScene{"bad depth", R"({"objects": [{"shape": "circle", "radius_m": 0.01, "depth_m": -1}]})",
                 "objects[0].depth_m"},
        BadScene{"bad shape", R"({"objects": [{"shape": "blob"}]})", "objects[0].shape: unknown shape"},
        BadScene{"short polygon", R"({"objects": [{"polygon_m": [[0,0],[1,0]]}]})", "objects[0].polygon_m"},
        BadScene{"bad gray", R"({"objects": [{"shape": "circle", "radius_m": 0.01, "gray": 300}]})",
                 "objects[0].gray"},
        BadScene{"missing silhouette",
                 R"({"objects": [{"shape": "silhouette", "file": "nope.png", "width_m": 0.1}]})",
                 "objects[0].file"},
        BadScene{"bad role", R"({"objects": [{"shape": "circle", "radius_m": 0.01, "role": "boss"}]})",
                 "objects[0].role"},
        BadScene{"bad dof", R"({"robot": {"dof": 5}})", "robot.dof"},
        BadScene{"bad motion", R"({"motion": {"segments": [{"duration_s": 1, "v_mps": [1, 2]}]}})",
                 "motion.segments[0].v_mps"},
        BadScene{"bad noise", R"({"render": {"noise_sigma_gray": -3}})", "render.noise_sigma_gray"},
        BadScene{"texture on a circle",
                 R"({"objects": [{"shape": "circle", "radius_m": 0.01, "texture_file": "x.png"}]})",
                 "objects[0].texture_file: only for"}),
    [](const auto& info) { return test::testName(info.param.what); });

TEST(SceneFile, SyntaxErrorAndMissingFile) {
  const std::string path = test::tempDir() + "/broken.json";
  std::ofstream(path) << "{ \"format\": ";
  EXPECT_THROW(loadScene(path), InputError);
  EXPECT_THROW(loadScene("/nonexistent/scene.json"), InputError);
}

TEST(SimulatedWorld, TimeAdvancesByTheFrameInterval) {
  Scene s = builtinScene();
  s.frame_interval_s = 0.05;
  SimulatedWorld w(s);
  auto f0 = w.next();
  auto f1 = w.next();
  auto f2 = w.next();
  ASSERT_TRUE(f0 && f1 && f2);
  EXPECT_EQ(f0->index, 0);
  EXPECT_EQ(f2->index, 2);
  EXPECT_NEAR(f0->time_s, 0.0, 1e-12);
  EXPECT_NEAR(f2->time_s, 0.10, 1e-12);
  EXPECT_EQ(w.frameCount(), -1);
  ASSERT_TRUE(w.calibration());
  w.rewind();
  auto g0 = w.next();
  EXPECT_EQ(cv::norm(f0->left, g0->left, cv::NORM_L1), 0.0);  // same noise after rewind
}

TEST(SimulatedWorld, ClosedLoopCommandsMoveTheHead) {
  SimulatedWorld w(builtinScene());
  auto f0 = w.next();
  w.robot().command(VelocityScrew::fourDof(0.05, 0.0, 0.0, 0.0));
  auto f1 = w.next();
  ASSERT_TRUE(f1->wMe_truth);
  EXPECT_NEAR(f1->wMe_truth->translation().x(), 0.05 * w.scene().frame_interval_s, 1e-12);
  EXPECT_GT(cv::norm(f0->left, f1->left, cv::NORM_L1), 0.0);
}

TEST(SimulatedWorld, ScriptedMotionHonoursSegmentBoundaries) {
  Scene s = builtinScene();
  s.robot.four_dof = true;
  s.robot.max_linear_mps = 1;
  s.frame_interval_s = 0.3;
  s.motion.segments = {{0.5, VelocityScrew::fourDof(0.1, 0, 0, 0)},
                       {0.5, VelocityScrew::fourDof(0, 0.1, 0, 0)}};
  SimulatedWorld w(s);
  for (int i = 0; i < 5; ++i) w.next();  // t = 1.2: 0.5 s along x, 0.5 s along y, then stopped
  const Eigen::Vector3d t = w.robot().pose().translation();
  EXPECT_NEAR(t.x(), 0.05, 1e-12);
  EXPECT_NEAR(t.y(), 0.05, 1e-12);
  EXPECT_NEAR(w.robot().time_s(), 1.2, 1e-12);
}

TEST(SimulatedWorld, LandmarkSceneRendersTheTemplate) {
  const Scene s = loadScene(test::sourceDir() + "/samples/scenes/landmark.json");
  ASSERT_NE(s.landmark(), nullptr);
  SimulatedWorld w(s);
  auto f = w.next();
  auto rings = w.projectedObject(CameraSide::Left, 0);
  ASSERT_TRUE(rings);
  EXPECT_EQ((*rings)[0].size(), 4u);
  const cv::Point2d c = polygonMoments(*rings).centroid;
  EXPECT_LT(f->left.at<uchar>(cvRound(c.y), cvRound(c.x)), 80);
}

}  // namespace
}  // namespace gw
