// libFuzzer target: image decoding + perception + grasp search, as `grasp-cli
// search IMAGE` runs them (readImageFile's decoding: the format from its signature,
// then OpenCV's decoder or the GIF reader; gray). So that one execution stays
// fast: at most 64 x 64 pixels (OPENCV_IO_MAX_IMAGE_PIXELS, which the GIF reader obeys
// too; at 128 x 128 the fuzzer soon fed mostly jagged noise objects with thousands of
// grasp pairs, ~1 s each under ASan: 29 exec/s; that case is
// tests/grasp/image_search_test.cpp's), and the valley method's smoothing capped at 256
// passes instead of 10 000 (a random histogram is rarely bimodal, and each pass is the
// same fixed loop; the capped path, the Otsu fallback, is the one the product takes too).
// A libFuzzer report raised inside a decoder (out-of-memory: -malloc_limit_mb) is not
// printed: the product silences decoders' stderr. Rerun the artifact under gdb, `break _exit`.
#include <opencv2/core.hpp>
#include <string>

#include "common/image_file.hpp"
#include "fuzz_support.hpp"
#include "grasp/grasp_search.hpp"
#include "perception/perception.hpp"

constexpr int kMaxPixels = 64 * 64;  // both limits below

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  setenv("OPENCV_IO_MAX_IMAGE_PIXELS", std::to_string(kMaxPixels).c_str(), 1);
  cv::setNumThreads(0);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  gw::fuzz::expectOnlyGwErrors([&] {
    std::string problem;
    const cv::Mat img = gw::decodeImageFileBytes(std::string(reinterpret_cast<const char*>(data), size),
                                                 gw::ImageReadMode::Gray8, problem);
    if (img.empty() && problem.empty()) std::abort();  // every refusal says why
    if (img.empty() || img.total() > static_cast<std::size_t>(kMaxPixels)) return;
    gw::PerceptionParams params;
    params.binarization.max_smoothing_iterations = 256;
    const gw::PerceptionResult per = gw::perceive(img, params);
    if (const gw::ObjectDescription* obj = per.selectedObject()) gw::searchGrasps(*obj);
  });
  return 0;
}
