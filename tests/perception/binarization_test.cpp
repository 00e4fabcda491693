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

void PrintTo(const BinCase& c, std::ostream* os) { *os << name(c); }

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

namespace gw {
namespace {

/// Reference valley method: iterated 3-tap mean in double, modes counted every pass.
struct RefValley {
  int iterations = 0, threshold = -1, modes = 0;
  std::vector<double> smoothed;
};
RefValley referenceValley(const std::vector<int>& hist, int max_it = 10000) {
  const int n = static_cast<int>(hist.size());
  std::vector<double> h(hist.begin(), hist.end()), t(h.size());
  auto modeRuns = [&](std::vector<std::pair<int, int>>& runs) {
    runs.clear();
    int i = 0;
    while (i < n) {
      int j = i;
      while (j + 1 < n && h[static_cast<std::size_t>(j + 1)] == h[static_cast<std::size_t>(i)]) ++j;
      const double v = h[static_cast<std::size_t>(i)];
      const bool l = i == 0 || h[static_cast<std::size_t>(i - 1)] < v;
      const bool r = j == n - 1 || h[static_cast<std::size_t>(j + 1)] < v;
      if (l && r && !(i == 0 && j == n - 1)) runs.emplace_back(i, j);
      i = j + 1;
    }
  };
  RefValley out;
  std::vector<std::pair<int, int>> runs;
  modeRuns(runs);
  while (runs.size() > 2 && out.iterations < max_it) {
    t[0] = (2 * h[0] + h[1]) / 3;
    for (int i = 1; i + 1 < n; ++i)
      t[static_cast<std::size_t>(i)] = (h[static_cast<std::size_t>(i - 1)] + h[static_cast<std::size_t>(i)] +
                                        h[static_cast<std::size_t>(i + 1)]) /
                                       3;
    t[static_cast<std::size_t>(n - 1)] =
        (h[static_cast<std::size_t>(n - 2)] + 2 * h[static_cast<std::size_t>(n - 1)]) / 3;
    h.swap(t);
    ++out.iterations;
    modeRuns(runs);
  }
  out.modes = static_cast<int>(runs.size());
  if (runs.size() == 2) {
    int best = runs[0].second + 1;
    for (int i = runs[0].second + 1; i < runs[1].first; ++i)
      if (h[static_cast<std::size_t>(i)] < h[static_cast<std::size_t>(best)]) best = i;
    out.threshold = best;
  }
  out.smoothed = h;
  return out;
}

TEST(Valley, BlockedSmoothingMatchesTheIteratedThreeTapMean) {
  // Differential test on noisy bimodal histograms of many shapes.
  cv::RNG rng(2024);
  for (int trial = 0; trial < 40; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const double m1 = rng.uniform(20.0, 110.0), m2 = rng.uniform(140.0, 235.0);
    const double s1 = rng.uniform(3.0, 25.0), s2 = rng.uniform(3.0, 25.0);
    const double w = rng.uniform(0.1, 0.9);
    const int samples = rng.uniform(2000, 80000);
    std::vector<int> hist(256, 0);
    for (int i = 0; i < samples; ++i) {
      const bool first = rng.uniform(0.0, 1.0) < w;
      const int g = cvRound(first ? m1 + rng.gaussian(s1) : m2 + rng.gaussian(s2));
      ++hist[static_cast<std::size_t>(std::clamp(g, 0, 255))];
    }
    BinarizationParams p;
    const ValleyAnalysis a = analyzeValley(hist, p);
    const RefValley ref = referenceValley(hist);
    ASSERT_EQ(ref.modes, 2);
    // float vs double rounding may shift the stopping pass very slightly; in a
    // wide, almost empty valley the minimum is flat, so compare values there.
    EXPECT_NEAR(a.iterations, ref.iterations, 2);
    ASSERT_GE(a.threshold, 0);
    const double peak = *std::max_element(ref.smoothed.begin(), ref.smoothed.end());
    EXPECT_LE(ref.smoothed[static_cast<std::size_t>(a.threshold)],
              ref.smoothed[static_cast<std::size_t>(ref.threshold)] + 1e-3 * peak);
    EXPECT_GT(a.threshold, a.mode_low);
    EXPECT_LT(a.threshold, a.mode_high);
  }
}

TEST(Valley, ModesAtTheEndsAndFlatHistograms) {
  std::vector<int> h(256, 0);
  h[0] = 100;
  h[255] = 50;
  ValleyAnalysis a = analyzeValley(h, {});
  EXPECT_TRUE(a.bimodal);
  EXPECT_EQ(a.mode_low, 0);
  EXPECT_EQ(a.mode_high, 255);
  EXPECT_EQ(a.threshold, 127);
  a = analyzeValley(std::vector<int>(256, 7), {});
  EXPECT_FALSE(a.bimodal);
  EXPECT_EQ(a.mode_low, -1);
  a = analyzeValley(std::vector<int>(256, 0), {});
  EXPECT_FALSE(a.bimodal);
  BinarizationParams capped;
  capped.max_smoothing_iterations = 0;
  std::vector<int> spiky(256, 0);
  for (int i = 0; i < 256; i += 2) spiky[static_cast<std::size_t>(i)] = 10;
  a = analyzeValley(spiky, capped);
  EXPECT_FALSE(a.bimodal);
  EXPECT_EQ(a.iterations, 0);
  EXPECT_NE(a.message.find("more than two modes"), std::string::npos);
}

TEST(Binarization, IntoReusesBuffersWithoutTouchingHeldResults) {
  const cv::Mat1b a = discImage(200, 50, 5.0), b = discImage(50, 200, 5.0);
  BinarizationResult r;
  binarizeInto(a, {}, r);
  const cv::Mat held = r.mask;  // somebody keeps the first mask
  const uchar* first_data = r.mask.data;
  binarizeInto(b, {}, r);
  EXPECT_EQ(held.at<uchar>(120, 160), 255);
  EXPECT_EQ(held.at<uchar>(0, 0), 0);
  EXPECT_NE(r.mask.data, first_data);  // not written in place: it was shared
  const uchar* second_data = r.mask.data;
  binarizeInto(a, {}, r);
  EXPECT_EQ(r.mask.data, second_data);  // reused: nobody else held it
  EXPECT_EQ(cv::norm(r.mask, binarize(a).mask, cv::NORM_INF), 0.0);
  // Colour input: the gray buffer is reused too.
  cv::Mat3b col;
  cv::cvtColor(a, col, cv::COLOR_GRAY2BGR);
  binarizeInto(col, {}, r);
  const uchar* gray_data = r.gray.data;
  binarizeInto(col, {}, r);
  EXPECT_EQ(r.gray.data, gray_data);
  // Gray input is not copied.
  binarizeInto(a, {}, r);
  EXPECT_EQ(r.gray.data, a.data);
}

TEST(Binarization, HistogramStep) {
  const cv::Mat1b img = discImage(170, 60, 20.0, {333, 77});
  for (int step : {1, 2, 3, 5}) {
    const auto h = grayHistogram(img, step);
    long total = 0;
    for (int v : h) total += v;
    EXPECT_EQ(total, static_cast<long>((333 + step - 1) / step) * ((77 + step - 1) / step)) << step;
  }
}

}  // namespace
}  // namespace gw

namespace gw {
namespace {

// binarizeInto's own threshold loop (no OpenCV thread pool) against cv::threshold: every
// threshold at the ends and inside, both polarities, a continuous image and a strided view.
TEST(Binarization, ThresholdLoopEqualsOpenCvThreshold) {
  cv::Mat1b big(97, 131);
  cv::RNG rng(21);
  rng.fill(big, cv::RNG::UNIFORM, 0, 256);
  const cv::Mat1b view = big(cv::Rect(3, 5, 101, 77));
  for (const cv::Mat1b& img : {big, view}) {
    for (const int t : {0, 1, 100, 254, 255}) {
      for (const ObjectPolarity pol : {ObjectPolarity::BrightObject, ObjectPolarity::DarkObject}) {
        SCOPED_TRACE(std::to_string(t) + " " + toString(pol) +
                     (img.isContinuous() ? " continuous" : " view"));
        BinarizationParams p;
        p.threshold_method = ThresholdMethod::Manual;
        p.manual_threshold = t;
        p.polarity = pol;
        const BinarizationResult r = binarize(img, p);
        cv::Mat1b ref;
        cv::threshold(img, ref, t, 255,
                      pol == ObjectPolarity::BrightObject ? cv::THRESH_BINARY : cv::THRESH_BINARY_INV);
        ASSERT_EQ(r.mask.size(), img.size());
        EXPECT_EQ(cv::norm(r.mask, ref, cv::NORM_INF), 0.0);
      }
    }
  }
}

}  // namespace
}  // namespace gw
