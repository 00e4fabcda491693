// The table of segmentation methods (perception/segmenter_registry.hpp): every name of
// kSegmentationMethodTable reaches its segmenter and round-trips, an unknown name is refused
// naming the choices, the parameter's help is the table's, and the dispatch (segmentImage)
// gives the same masks as the direct calls of each method's algorithm.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "perception/perception.hpp"
#include "perception/segmenter_registry.hpp"
#include "support/floor_scene.hpp"
#include "support/seeded_noise.hpp"

namespace gw {
namespace {

TEST(SegmenterRegistry, EveryNameReachesItsSegmenterAndRoundTrips) {
  const std::vector<std::string> names = enumChoices<SegmentationMethod>();
  ASSERT_EQ(names.size(), segmenterRows().size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const Segmenter& s = segmenterNamed(names[i]);
    EXPECT_EQ(s.name(), names[i]);
    EXPECT_EQ(s.method(), parseEnum<SegmentationMethod>(names[i]));
    EXPECT_EQ(&segmenterFor(s.method()), &s) << "one instance per method";
    EXPECT_EQ(segmenterRows()[i].method, s.method());
    EXPECT_FALSE(s.description().empty()) << names[i];
    const std::unique_ptr<Segmenter> fresh = segmenterRows()[i].make();
    ASSERT_NE(fresh, nullptr);
    EXPECT_EQ(fresh->method(), s.method());
  }
}

TEST(SegmenterRegistry, AnUnknownNameIsRefusedNamingTheChoices) {
  try {
    segmenterNamed("otsu");
    FAIL() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("segmentation_method = 'otsu'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("{auto, threshold, floor_model}"), std::string::npos) << e.what();
  }
  EXPECT_THROW(segmenterFor(static_cast<SegmentationMethod>(99)), ParameterError);
}

TEST(SegmenterRegistry, TheParametersHelpIsTheTablesDescriptions) {
  const std::string help = segmentationMethodsHelp();
  for (const SegmenterRow& row : segmenterRows()) {
    const Segmenter& s = segmenterFor(row.method);
    EXPECT_NE(help.find(s.name() + " = " + s.description()), std::string::npos) << help;
  }
  bool found = false;
  for (const ParamSpec& spec : PerceptionParams::specs())
    if (spec.name == "segmentation_method") {
      found = true;
      EXPECT_EQ(spec.description, help);
      EXPECT_EQ(spec.choices, enumChoices<SegmentationMethod>());
    }
  EXPECT_TRUE(found);
}

/// A gray lab scene: a dark disc and a bar on a bright background with noise (seeded).
cv::Mat1b labScene() {
  cv::Mat1b img(240, 320, uchar(200));
  cv::circle(img, cv::Point(110, 120), 50, cv::Scalar(40), cv::FILLED);
  cv::rectangle(img, cv::Rect(200, 60, 60, 120), cv::Scalar(60), cv::FILLED);
  test::addSeededNoise(img, 6, 11);
  return img;
}

/// A colour photo of one object on a textured floor (support/floor_scene.hpp), tinted warm.
cv::Mat3b colourScene() {
  cv::Mat1f floor = test::floorImage(cv::Size(320, 240), 4);
  cv::circle(floor, cv::Point(160, 120), 45, cv::Scalar(60), cv::FILLED);
  return test::tintedPhoto(floor, cv::Scalar(0, 4, 10));
}

int differingPixels(const cv::Mat1b& a, const cv::Mat1b& b) {
  if (a.size() != b.size()) return -1;
  return cv::countNonZero(a != b);
}

TEST(SegmenterRegistry, DispatchGivesTheDirectCallsMasks) {
  const BinarizationParams bp;
  const SegmentationParams base;
  const cv::Mat1b lab = labScene();
  const cv::Mat3b colour = colourScene();
  const cv::Mat1b lab_threshold = binarize(lab, bp).mask;
  const cv::Mat1b colour_threshold = binarize(colour, bp).mask;
  const cv::Mat1b lab_floor = segmentByFloorModel(lab, base.floor).mask;
  const cv::Mat1b colour_floor = segmentByFloorModel(colour, base.floor).mask;
  ASSERT_GT(cv::countNonZero(lab_threshold), 1000);
  ASSERT_GT(cv::countNonZero(colour_floor), 1000);
  struct Case {
    const cv::Mat* image;
    SegmentationMethod method;
    const cv::Mat1b* expected;
    SegmentationMethod used;
  };
  const cv::Mat lab_m = lab, colour_m = colour;
  using M = SegmentationMethod;
  const Case cases[] = {
      {&lab_m, M::Threshold, &lab_threshold, M::Threshold},
      {&colour_m, M::Threshold, &colour_threshold, M::Threshold},
      {&lab_m, M::FloorModel, &lab_floor, M::FloorModel},
      {&colour_m, M::FloorModel, &colour_floor, M::FloorModel},
      {&lab_m, M::Auto, &lab_threshold, M::Threshold},     // gray: the threshold
      {&colour_m, M::Auto, &colour_floor, M::FloorModel},  // colour: the floor model
  };
  for (const Case& c : cases) {
    SegmentationParams sp = base;
    sp.method = c.method;
    BinarizationResult via_dispatch, via_segmenter;
    const SegmentationOutcome out = segmentImage(*c.image, sp, bp, via_dispatch);
    const SegmentationOutcome direct = segmenterFor(c.method).segment(*c.image, sp, bp, via_segmenter);
    const std::string what =
        enumName(c.method) + std::string(" on ") + (c.image == &lab_m ? "gray" : "colour");
    EXPECT_EQ(out.used, c.used) << what;
    EXPECT_EQ(direct.used, c.used) << what;
    EXPECT_EQ(out.reason, direct.reason) << what;
    EXPECT_EQ(differingPixels(via_dispatch.mask, *c.expected), 0) << what;
    EXPECT_EQ(differingPixels(via_segmenter.mask, *c.expected), 0) << what;
    EXPECT_EQ(via_dispatch.method, c.used == M::Threshold ? "valley" : "floor_model") << what;
  }
}

TEST(SegmenterRegistry, BorderObjectsFollowTheMethodUsed) {
  const cv::Mat1b lab = labScene();
  SegmentationParams sp;
  BinarizationResult bin;
  sp.method = SegmentationMethod::Threshold;
  EXPECT_FALSE(segmentImage(lab, sp, BinarizationParams{}, bin).ignore_border_objects);
  sp.method = SegmentationMethod::FloorModel;
  EXPECT_TRUE(segmentImage(lab, sp, BinarizationParams{}, bin).ignore_border_objects);
  sp.border_objects = BorderObjects::Keep;
  EXPECT_FALSE(segmentImage(lab, sp, BinarizationParams{}, bin).ignore_border_objects);
  sp.method = SegmentationMethod::Threshold;
  sp.border_objects = BorderObjects::Ignore;
  EXPECT_TRUE(segmentImage(lab, sp, BinarizationParams{}, bin).ignore_border_objects);
}

}  // namespace
}  // namespace gw
