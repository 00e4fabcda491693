// libFuzzer target: contour points files (loadPointsFile, as `grasp-cli polyapprox
// CURVE.dat` and `grasp-cli bspline CURVE.dat` read them). A file that loads must keep
// the loader's contract (at least 3 points, every coordinate finite); its curve then
// goes through the Douglas-Peucker baseline, as polyapprox --method dp runs it
// (curves of at most 4096 points, so one execution stays fast).
#include <cmath>

#include "fuzz_support.hpp"
#include "polygon/points_file.hpp"
#include "polygon/polygon_baselines.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = gw::fuzz::writeInput(data, size, ".dat", "gw_fuzz_points");
  gw::fuzz::expectOnlyGwErrors([&] {
    const std::vector<cv::Point2d> pts = gw::loadPointsFile(path);
    if (pts.size() < 3) {
      std::fprintf(stderr, "finding: loadPointsFile returned %zu points (< 3)\n", pts.size());
      std::abort();
    }
    for (const cv::Point2d& p : pts)
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
        std::fprintf(stderr, "finding: loadPointsFile returned a non-finite point\n");
        std::abort();
      }
    if (pts.size() <= 4096) gw::douglasPeucker(pts, 1.0);
  });
  return 0;
}
