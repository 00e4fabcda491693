// libFuzzer target: scene files (loadScene, as `grasp-cli servo SCENE` and the
// workbench open them); a scene that loads is rendered once by the simulated world.
#include "fuzz_support.hpp"
#include "simulation/scene.hpp"
#include "simulation/simulated_world.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = gw::fuzz::writeInput(data, size, ".json", "gw_fuzz_scene");
  gw::fuzz::expectOnlyGwErrors([&] {
    gw::Scene scene = gw::loadScene(path);
    // Rendering is the expensive part: only for heads of at most 320 x 240 pixels.
    if (1LL * scene.calibration.left.width_px * scene.calibration.left.height_px > 320 * 240) return;
    if (1LL * scene.calibration.right.width_px * scene.calibration.right.height_px > 320 * 240) return;
    gw::SimulatedWorld world(std::move(scene));
    world.next();
  });
  return 0;
}
