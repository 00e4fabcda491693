// Binarization (thesis 4.2.1): valley/Otsu/manual thresholds, polarity, bimodality.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "perception/binarization.hpp"

namespace gw {
namespace {

/// A disc of gray `fg` on `bg`, both with Gaussian noise of std `noise` (seeded).
cv::Mat1b discImage(int fg, int bg, double noise, cv::Size size = {320, 240}, int radius = 50, int seed = 1) {
  cv::Mat1f img(size, static_cast<float>(bg));
  cv::circle(img, {size.width / 2, size.height / 2}, radius, cv::Scalar(fg), cv::FILLED);
  cv::Mat1f n(size);
  cv::RNG rng(static_cast<std::uint64_t>(seed));
  rng.fill(n, cv::RNG::NORMAL, 0.0, noise);
  img += n;
  cv::Mat1b out;
  img.convertTo(out, CV_8U);  // saturates
  return out;
}

struct BinCase {
  int fg, bg;
  ThresholdMethod method;
  bool force_polarity;  // false: auto; true: the matching forced polarity
};

std::string name(const BinCase& c) {
  return "fg" + std::to_string(c.fg) + "_bg" + std::to_string(c.bg) + "_" + toString(c.method) +
         (c.force_polarity ? "_forced" : "_auto");
}

class BinarizationSweep : public ::testing::TestWithParam<BinCase> {};

TEST_P(BinarizationSweep, ThresholdBetweenModesAndObjectSegmented) {
  const BinCase c = GetParam();
  SCOPED_TRACE(name(c));
  const cv::Mat1b img = discImage(c.fg, c.bg, 6.0);
  BinarizationParams p;
  p.threshold_method = c.method;
  if (c.force_polarity) p.polarity = c.fg > c.bg ? ObjectPolarity::BrightObject : ObjectPolarity::DarkObject;
  const BinarizationResult r = binarize(img, p);
  EXPECT_TRUE(r.bimodal) << r.message;
  EXPECT_FALSE(r.fallback);
  EXPECT_EQ(r.method, toString(c.method));
  ASSERT_EQ(r.histogram.size(), 256u);
  ASSERT_EQ(r.smoothed_histogram.size(), 256u);
  const int lo = std::min(c.fg, c.bg), hi = std::max(c.fg, c.bg);
  EXPECT_NEAR(r.mode_low, lo, 4);
  EXPECT_NEAR(r.mode_high, hi, 4);
  EXPECT_GT(r.threshold, lo + 5);
  EXPECT_LT(r.threshold, hi - 5);
  EXPECT_GT(r.threshold, r.mode_low);
  EXPECT_LT(r.threshold, r.mode_high);
  EXPECT_EQ(r.polarity, c.fg > c.bg ? ObjectPolarity::BrightObject : ObjectPolarity::DarkObject);
  ASSERT_EQ(r.mask.size(), img.size());
  EXPECT_EQ(r.mask(120, 160), 255);
  EXPECT_EQ(r.mask(0, 0), 0);
  const double disc_px = CV_PI * 50 * 50;
  EXPECT_NEAR(cv::countNonZero(r.mask), disc_px, 0.02 * disc_px);
}

std::vector<BinCase> binCases() {
  std::vector<BinCase> out;
  const std::pair<int, int> levels[] = {{200, 50}, {50, 200}, {180, 100}, {100, 180}, {240, 20}, {30, 140}};
  for (auto [fg, bg] : levels)
    for (ThresholdMethod m : {ThresholdMethod::Valley, ThresholdMethod::Otsu})
      for (bool forced : {false, true}) out.push_back({fg, bg, m, forced});
  return out;
}

INSTANTIATE_TEST_SUITE_P(PolarityMethodLevels, BinarizationSweep, ::testing::ValuesIn(binCases()),
                         [](const auto& info) { return name(info.param); });

TEST(Binarization, ForcedWrongPolarityInvertsTheMask) {
  const cv::Mat1b img = discImage(200, 50, 5.0);
  BinarizationParams p;
  p.polarity = ObjectPolarity::DarkObject;
  const BinarizationResult r = binarize(img, p);
  EXPECT_EQ(r.polarity, ObjectPolarity::DarkObject);
  EXPECT_EQ(r.mask(120, 160), 0);
  EXPECT_EQ(r.mask(0, 0), 255);
}

TEST(Binarization, ManualThresholdIsUsedAsGiven) {
  const cv::Mat1b img = discImage(200, 50, 5.0);
  BinarizationParams p;
  p.threshold_method = ThresholdMethod::Manual;
  p.manual_threshold = 77;
  const BinarizationResult r = binarize(img, p);
  EXPECT_EQ(r.threshold, 77);
  EXPECT_EQ(r.method, "manual");
  EXPECT_EQ(r.mask(120, 160), 255);
}

TEST(Binarization, TwoLevelImageThresholdInTheMiddleOfTheGap) {
  const cv::Mat1b img = discImage(255, 0, 0.0);
  const BinarizationResult r = binarize(img);
  EXPECT_TRUE(r.bimodal);
  EXPECT_EQ(r.mode_low, 0);
  EXPECT_EQ(r.mode_high, 255);
  EXPECT_EQ(r.smoothing_iterations, 0);
  EXPECT_NEAR(r.threshold, 127, 1);
}

TEST(Binarization, UniformNoiseIsNotBimodalAndFallsBackToOtsu) {
  cv::Mat1b img(240, 320);
  cv::RNG rng(7);
  rng.fill(img, cv::RNG::UNIFORM, 0, 256);
  const BinarizationResult r = binarize(img);
  EXPECT_FALSE(r.bimodal);
  EXPECT_TRUE(r.fallback);
  EXPECT_NE(r.method.find("otsu"), std::string::npos);
  EXPECT_NE(r.method.find("not bimodal"), std::string::npos);
  EXPECT_FALSE(r.message.empty());
  EXPECT_GE(r.threshold, 0);
  EXPECT_LE(r.threshold, 255);
  EXPECT_EQ(r.mask.size(), img.size());
}

TEST(Binarization, RampIsNotBimodal) {
  cv::Mat1b img(100, 256);
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u) img(v, u) = static_cast<uchar>(u);
  for (ThresholdMethod m : {ThresholdMethod::Valley, ThresholdMethod::Otsu, ThresholdMethod::Manual}) {
    SCOPED_TRACE(toString(m));
    BinarizationParams p;
    p.threshold_method = m;
    const BinarizationResult r = binarize(img, p);
    EXPECT_FALSE(r.bimodal);
    EXPECT_EQ(r.mask.size(), img.size());
  }
}

TEST(Binarization, ConstantImageIsNotBimodalAndHasNoCrash) {
  const cv::Mat1b img(50, 60, uchar(90));
  const BinarizationResult r = binarize(img);
  EXPECT_FALSE(r.bimodal);
  EXPECT_EQ(r.mode_low, 90);
  EXPECT_EQ(r.mode_high, -1);
  EXPECT_EQ(cv::countNonZero(r.mask), 0);  // all background
}

TEST(Binarization, EmptyImage) {
  const BinarizationResult r = binarize(cv::Mat());
  EXPECT_TRUE(r.mask.empty());
  EXPECT_EQ(r.threshold, -1);
  EXPECT_FALSE(r.bimodal);
}

TEST(Binarization, ColourAndOtherDepthsAreConvertedToGray) {
  cv::Mat3b col(240, 320, cv::Vec3b(240, 240, 240));
  cv::circle(col, {160, 120}, 50, cv::Scalar(20, 30, 200), cv::FILLED);  // red disc on white
  const BinarizationResult r = binarize(col);
  EXPECT_TRUE(r.bimodal);
  EXPECT_EQ(r.polarity, ObjectPolarity::DarkObject);
  EXPECT_EQ(r.mask(120, 160), 255);
  EXPECT_EQ(r.mask(5, 5), 0);

  cv::Mat4b bgra;
  cv::cvtColor(col, bgra, cv::COLOR_BGR2BGRA);
  EXPECT_EQ(binarize(bgra).mask(120, 160), 255);

  cv::Mat1w deep(240, 320, ushort(1000));
  cv::circle(deep, {160, 120}, 50, cv::Scalar(40000), cv::FILLED);
  const BinarizationResult rd = binarize(deep);
  EXPECT_EQ(rd.mask(120, 160), 255);
  EXPECT_EQ(rd.mask(5, 5), 0);
}

TEST(Binarization, AutoPolarityFollowsTheBorderNotTheArea) {
  // A bright object covering most of the image, dark border: still the bright one is the object.
  cv::Mat1b img(200, 200, uchar(30));
  cv::rectangle(img, cv::Rect(10, 10, 180, 180), cv::Scalar(220), cv::FILLED);
  const BinarizationResult r = binarize(img);
  EXPECT_EQ(r.polarity, ObjectPolarity::BrightObject);
  EXPECT_EQ(r.mask(100, 100), 255);
}

TEST(Binarization, OtsuMatchesOpenCv) {
  const cv::Mat1b img = discImage(170, 60, 20.0);
  cv::Mat1b dummy;
  const double cv_t = cv::threshold(img, dummy, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  EXPECT_NEAR(otsuThreshold(grayHistogram(img)), cv_t, 1.0);
}

TEST(Binarization, HistogramCountsEveryPixel) {
  const cv::Mat1b img = discImage(170, 60, 20.0, {333, 77});
  const auto h = grayHistogram(img);
  long total = 0;
  for (int v : h) total += v;
  EXPECT_EQ(total, 333L * 77L);
  EXPECT_EQ(h[static_cast<std::size_t>(img(3, 3))] > 0, true);
}

TEST(Binarization, StringConversions) {
  for (auto m : {ThresholdMethod::Valley, ThresholdMethod::Otsu, ThresholdMethod::Manual})
    EXPECT_EQ(thresholdMethodFromString(toString(m)), m);
  for (auto p : {ObjectPolarity::Auto, ObjectPolarity::DarkObject, ObjectPolarity::BrightObject})
    EXPECT_EQ(objectPolarityFromString(toString(p)), p);
  EXPECT_ANY_THROW(thresholdMethodFromString("nope"));
  EXPECT_ANY_THROW(objectPolarityFromString("nope"));
}

}  // namespace
}  // namespace gw
