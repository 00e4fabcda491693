// The tracking window in the closed loop (perception/window_perception.hpp): every shipped
// scene (samples/scenes/*.json) runs twice from its own start pose to the end of its run,
// window_perception on and off; frame by frame the tracked grasp points of both images and
// the selected objects' centroids agree within 0.1 px, and the window is what the tracked
// frames used. GW_WINDOW_LOOP_FRAMES caps each run (default 400 frames); the sanitizer
// suite compares the first 50 frames of each scene.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "perception/perception.hpp"
#include "pipeline/engine.hpp"
#include "simulation/simulated_world.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

constexpr double kTolPx = 0.1;

int maxFrames() {
  const char* env = std::getenv("GW_WINDOW_LOOP_FRAMES");
  return env ? std::atoi(env) : 400;
}

std::vector<std::shared_ptr<const FrameResult>> runScene(const std::string& path, bool window,
                                                         const char* window_threshold = "image",
                                                         int frame_cap = maxFrames()) {
  Engine e;
  e.parameters().set("window_perception", window);
  e.parameters().setFromText("window_threshold", window_threshold);
  e.setSource(std::make_unique<SimulatedWorld>(loadScene(path)));
  std::vector<std::shared_ptr<const FrameResult>> frames;
  while (static_cast<int>(frames.size()) < frame_cap && !e.finished()) {
    auto r = e.step();
    if (!r) break;
    frames.push_back(r);
  }
  return frames;
}

double distance(const cv::Point2d& a, const cv::Point2d& b) { return cv::norm(a - b); }

std::vector<std::string> shippedScenes() {
  std::vector<std::string> out;
  for (const auto& f : std::filesystem::directory_iterator(test::sourceDir() + "/samples/scenes"))
    if (f.path().extension() == ".json") out.push_back(f.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(WindowPerceptionLoop, EqualsWholeImagePerceptionOnEveryShippedScene) {
  const std::vector<std::string> scenes = shippedScenes();
  ASSERT_GE(scenes.size(), 5u);
  for (const std::string& path : scenes) {
    SCOPED_TRACE(path);
    const auto with = runScene(path, true), without = runScene(path, false);
    ASSERT_EQ(with.size(), without.size());
    int window_frames = 0, tracked_frames = 0;
    double worst_px = 0;
    for (std::size_t k = 0; k < with.size(); ++k) {
      const FrameResult &a = *with[k], &b = *without[k];
      EXPECT_EQ(b.left_perception.region.region, PerceptionRegion::Full);
      for (int c = 0; c < 2; ++c) {
        const PerceptionResult& pa = c == 0 ? a.left_perception : a.right_perception;
        const PerceptionResult& pb = c == 0 ? b.left_perception : b.right_perception;
        window_frames += pa.region.region == PerceptionRegion::Window;
        tracked_frames += b.grasp[c].valid;
        ASSERT_EQ(a.grasp[c].valid, b.grasp[c].valid) << "frame " << k << " camera " << c;
        ASSERT_EQ(pa.selectedObject() != nullptr, pb.selectedObject() != nullptr) << "frame " << k;
        if (pa.selectedObject())
          worst_px = std::max(worst_px, distance(pa.selectedObject()->moments.centroid_px,
                                                 pb.selectedObject()->moments.centroid_px));
        if (!a.grasp[c].valid) continue;
        worst_px = std::max({worst_px, distance(a.grasp[c].p1_px, b.grasp[c].p1_px),
                             distance(a.grasp[c].p2_px, b.grasp[c].p2_px)});
      }
      EXPECT_EQ(a.control.state, b.control.state) << "frame " << k;
    }
    EXPECT_LE(worst_px, kTolPx) << "over " << with.size() << " frames";
    // Most tracked images are window frames (whole ones: the first, contrast, leaving).
    EXPECT_GT(window_frames, tracked_frames * 8 / 10) << window_frames << " of " << tracked_frames;
    std::cout << path << ": " << with.size() << " frames, " << window_frames << " window images of "
              << tracked_frames << " tracked, worst " << worst_px << " px\n";
  }
}

// window_threshold = carried: a window frame is the whole image's perception at the carried
// threshold and polarity (the same selected object: centroid within 1e-9 px, same box). The
// carried threshold is not the image's own valley threshold, which moves by tens of gray levels
// between frames of one scene; the spread and how far it moves the centroid are printed, not
// checked (docs/performance-loop.md, section 3).
TEST(WindowPerceptionLoop, CarriedWindowFramesEqualTheWholeImageAtTheCarriedThreshold) {
  constexpr int kFrames = 120;
  for (const std::string& path : shippedScenes()) {
    SCOPED_TRACE(path);
    // Only the frames compared are run.
    const auto frames = runScene(path, true, "carried", std::min(kFrames, maxFrames()));
    int window_images = 0, lo = 255, hi = 0;
    double apart_px = 0;  // centroid at the carried threshold vs at the image's own, same image
    for (std::size_t k = 0; k < frames.size() && k < kFrames; ++k) {
      for (int c = 0; c < 2; ++c) {
        const FrameResult& f = *frames[k];
        const PerceptionResult& w = c == 0 ? f.left_perception : f.right_perception;
        if (w.region.region != PerceptionRegion::Window) continue;
        ++window_images;
        ASSERT_EQ(w.binarization.method, "carried");
        PerceptionParams pp = f.paramsOf<PerceptionParams>();
        const PerceptionResult whole = perceive(c == 0 ? f.left_gray : f.right_gray, pp);
        lo = std::min(lo, whole.binarization.threshold);
        hi = std::max(hi, whole.binarization.threshold);
        pp.binarization.threshold_method = ThresholdMethod::Manual;
        pp.binarization.manual_threshold = w.binarization.threshold;
        pp.binarization.polarity = w.binarization.polarity;
        const PerceptionResult at = perceive(c == 0 ? f.left_gray : f.right_gray, pp);
        ASSERT_TRUE(w.selectedObject() && at.selectedObject()) << "frame " << k << " camera " << c;
        EXPECT_LE(distance(w.selectedObject()->moments.centroid_px, at.selectedObject()->moments.centroid_px),
                  1e-9)
            << "frame " << k << " camera " << c;
        EXPECT_EQ(w.selectedObject()->bounding_box, at.selectedObject()->bounding_box) << "frame " << k;
        if (whole.selectedObject())
          apart_px = std::max(apart_px, distance(whole.selectedObject()->moments.centroid_px,
                                                 at.selectedObject()->moments.centroid_px));
      }
    }
    EXPECT_GT(window_images, 0);
    std::cout << path << ": " << window_images << " carried window images; the whole image's own threshold "
              << lo << ".." << hi << ", centroid up to " << apart_px << " px from the carried one's\n";
  }
}

}  // namespace
}  // namespace gw
