// Known masks of segmentImage() (perception/segmentation.hpp) on the sample images of
// samples/images, for every segmentation method: the object-class pixel count, a checksum of
// their positions, and the threshold, with the graph cut at t = 4, gamma = 30. The figures were
// recorded with the segmentation before its methods were put behind one interface; the dispatch
// must give them bit for bit.
#include <gtest/gtest.h>

#include <cstdint>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "perception/segmentation.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

struct KnownMask {
  const char* image;          ///< file in samples/images
  bool gray;                  ///< converted to 8-bit gray first
  SegmentationMethod method;  ///< asked for
  SegmentationMethod used;
  int pixels;              ///< object-class pixels
  std::uint64_t checksum;  ///< sum over object pixels of (v * cols + u + 1)
  int threshold;
};

std::uint64_t positionChecksum(const cv::Mat1b& mask) {
  std::uint64_t s = 0;
  for (int v = 0; v < mask.rows; ++v)
    for (int u = 0; u < mask.cols; ++u)
      if (mask(v, u)) s += static_cast<std::uint64_t>(v) * mask.cols + u + 1;
  return s;
}

cv::Mat sampleImage(const KnownMask& k) {
  cv::Mat img = cv::imread(test::sourceDir() + "/samples/images/" + k.image, cv::IMREAD_COLOR);
  if (k.gray && !img.empty()) cv::cvtColor(img, img, cv::COLOR_BGR2GRAY);
  return img;
}

class SegmentationKnownMask : public ::testing::TestWithParam<KnownMask> {};

TEST_P(SegmentationKnownMask, DispatchGivesTheRecordedMask) {
  const KnownMask& k = GetParam();
  const cv::Mat img = sampleImage(k);
  ASSERT_FALSE(img.empty()) << k.image;
  SegmentationParams sp;
  sp.method = k.method;
  // The graph cut's constants the masks were recorded with (not the defaults, which the dev
  // views' sweeps move): this test checks the dispatch, docs/segmentation.md the defaults.
  sp.floor.cut.object_threshold_sigma = 4.0;
  sp.floor.cut.smoothness = 30.0;
  sp.floor.pieces.join_gap_px = 0;  // the cut's mask itself (the assembly: floor_pieces_test.cpp)
  BinarizationResult bin;
  const SegmentationOutcome out = segmentImage(img, sp, BinarizationParams{}, bin);
  EXPECT_EQ(out.used, k.used) << out.reason;
  EXPECT_EQ(cv::countNonZero(bin.mask), k.pixels);
  EXPECT_EQ(positionChecksum(bin.mask), k.checksum);
  EXPECT_EQ(bin.threshold, k.threshold);
}

using M = SegmentationMethod;
INSTANTIATE_TEST_SUITE_P(
    SampleImages, SegmentationKnownMask,
    ::testing::Values(KnownMask{"pic1.png", true, M::Auto, M::Threshold, 47769, 2707130024u, 154},
                      KnownMask{"pic1.png", true, M::Threshold, M::Threshold, 47769, 2707130024u, 154},
                      KnownMask{"pic1.png", true, M::FloorModel, M::FloorModel, 47994, 2722379890u, -1},
                      KnownMask{"pic1.png", false, M::Auto, M::FloorModel, 47953, 2719111692u, -1},
                      KnownMask{"pic1.png", false, M::Threshold, M::Threshold, 47769, 2707130024u, 154},
                      KnownMask{"pic1.png", false, M::FloorModel, M::FloorModel, 47953, 2719111692u, -1},
                      KnownMask{"pic5.png", true, M::Auto, M::Threshold, 67344, 3856845814u, 165},
                      KnownMask{"pic5.png", true, M::Threshold, M::Threshold, 67344, 3856845814u, 165},
                      KnownMask{"pic5.png", true, M::FloorModel, M::FloorModel, 67553, 3873461727u, -1},
                      KnownMask{"pic5.png", false, M::Auto, M::FloorModel, 77702, 4694172190u, -1},
                      KnownMask{"pic5.png", false, M::Threshold, M::Threshold, 67344, 3856845814u, 165},
                      KnownMask{"pic5.png", false, M::FloorModel, M::FloorModel, 77702, 4694172190u, -1},
                      KnownMask{"horse.png", true, M::Auto, M::Threshold, 43589, 2544748400u, 152},
                      KnownMask{"horse.png", true, M::Threshold, M::Threshold, 43589, 2544748400u, 152},
                      KnownMask{"horse.png", true, M::FloorModel, M::FloorModel, 43844, 2563549062u, -1},
                      KnownMask{"horse.png", false, M::Auto, M::Threshold, 43589, 2544748400u, 152},
                      KnownMask{"horse.png", false, M::Threshold, M::Threshold, 43589, 2544748400u, 152},
                      KnownMask{"horse.png", false, M::FloorModel, M::FloorModel, 43789, 2559487980u, -1}),
    [](const auto& info) {
      std::string n = info.param.image;
      n = n.substr(0, n.find('.')) + (info.param.gray ? "_gray_" : "_colour_") + enumName(info.param.method);
      return n;
    });

}  // namespace
}  // namespace gw
