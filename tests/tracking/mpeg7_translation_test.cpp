// Translation accuracy over the MPEG-7 silhouettes (../shared/data/mpeg7):
// each silhouette (scaled to 160 px) is moved by seeded random similarity
// transforms (moments method) and plane-induced perspective (homography),
// re-rasterized and re-extracted; the translated grasp points are compared with
// the transformed reference points. A deterministic subset (every 20th file)
// runs in the test; GW_MPEG7_FULL=1 runs all files (measurement for the report).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <random>

#include "support/gif_reader.hpp"
#include "support/test_support.hpp"
#include "tracking/bspline_translator.hpp"
#include "tracking/homography_translator.hpp"
#include "tracking/moments_translator.hpp"
#include "tracking_fixtures.hpp"

namespace gw {
namespace {

struct Stats {
  std::string label;
  std::vector<double> err, best_err;  // primary; best of primary/alternatives
  int failures = 0, trials = 0, ambiguous = 0;
  std::map<std::string, int> reasons;
  void add(const TranslationResult& r, const cv::Matx33d& t, const GraspPoints& g) {
    ++trials;
    if (!r.ok) {
      ++failures;
      ++reasons[name(r.reason)];
      return;
    }
    if (r.diagnostics.axis_ambiguous) ++ambiguous;
    const cv::Point2d q1 = test::apply(t, g.p1_px), q2 = test::apply(t, g.p2_px);
    auto e = [&](const TranslatedGrasp& x) {
      return std::max(cv::norm(x.points.p1_px - q1), cv::norm(x.points.p2_px - q2));
    };
    err.push_back(cv::norm(r.grasp.points.p1_px - q1));
    err.push_back(cv::norm(r.grasp.points.p2_px - q2));
    double b = e(r.grasp);
    for (const auto& a : r.alternatives) b = std::min(b, e(a));
    best_err.push_back(b);
  }
  void print() const {
    std::cout << label << ": trials " << trials << ", failures " << failures << " (";
    for (const auto& [k, v] : reasons) std::cout << k << " " << v << "; ";
    std::cout << "), point error median " << test::median(err) << " px, p95 " << test::percentile(err, 0.95)
              << " px; ambiguous axis " << ambiguous << ", best-candidate max-point error median "
              << test::median(best_err) << " px, p95 " << test::percentile(best_err, 0.95) << " px\n";
  }
};

cv::Mat1b normalizedMask(const cv::Mat1b& img, int extent, cv::Size canvas) {
  cv::Mat1b bin = img > 127;
  const cv::Rect bb = cv::boundingRect(bin);
  if (bb.area() == 0) return {};
  cv::Mat1b crop = bin(bb), scaled;
  const double s = static_cast<double>(extent) / std::max(bb.width, bb.height);
  cv::resize(crop, scaled, cv::Size(), s, s, cv::INTER_AREA);
  cv::Mat1b out(canvas, 0);
  const cv::Rect dst((canvas.width - scaled.cols) / 2, (canvas.height - scaled.rows) / 2, scaled.cols,
                     scaled.rows);
  cv::Mat1b(scaled > 127).copyTo(out(dst));
  return out;
}

cv::Mat1b warp(const cv::Mat1b& m, const cv::Matx33d& t) {
  cv::Mat1b w;
  cv::warpPerspective(m, w, cv::Mat(t), m.size(), cv::INTER_LINEAR);
  return w > 127;
}

TEST(Mpeg7Translation, KnownTransformErrors) {
  GW_REQUIRE_SHARED_DATA();
  const std::string dir = test::sharedDataDir() + "/mpeg7";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no mpeg7 folder";
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".gif") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  const bool full = std::getenv("GW_MPEG7_FULL") != nullptr;
  const std::size_t stride = full ? 1 : 20;
  const int per_file = full ? 3 : 2;

  Stats moments{"mpeg7 moments / similarity"}, homog{"mpeg7 homography(4) / perspective"},
      homog_sim{"mpeg7 homography(4) / similarity"},
      robust{"mpeg7 homography(12, RANSAC, 2 refinements) / perspective"},
      bspline{"mpeg7 bspline / similarity"};
  HomographyTranslatorParams rp;
  rp.matching.count = 12;
  rp.ransac = true;
  rp.refine_iterations = 2;
  const MomentsTranslator mt;
  const BSplineTranslator bt;
  const HomographyTranslator ht, hr(rp);
  int unreadable = 0;
  const cv::Size canvas(480, 480);
  const cv::Point2d c(240, 240);
  const cv::Matx33d to_c(1, 0, c.x, 0, 1, c.y, 0, 0, 1), from_c(1, 0, -c.x, 0, 1, -c.y, 0, 0, 1);
  for (std::size_t i = 0; i < files.size(); i += stride) {
    const cv::Mat1b img = test::readGifGray(files[i]);
    if (img.empty()) {
      ++unreadable;
      continue;
    }
    const cv::Mat1b ref_mask = normalizedMask(img, 160, canvas);
    if (ref_mask.empty()) continue;
    const auto ref = test::describeMask(ref_mask);
    if (ref.empty()) continue;
    std::mt19937 rng(static_cast<unsigned>(i));
    std::uniform_real_distribution<double> ang(0, 180);
    for (int k = 0; k < per_file; ++k) {
      const auto g = test::graspAcross(ref, ang(rng), 0);
      if (g.p1 == g.p2) continue;
      const cv::Matx33d s = test::randomSimilarity(rng, {0, 0}, 0.8, 1.25);
      const cv::Matx33d ts = to_c * s * from_c;
      const auto sim = test::describeMask(warp(ref_mask, ts));
      moments.add(mt.translate(g, ref, sim), ts, g);
      homog_sim.add(ht.translate(g, ref, sim), ts, g);
      if (k == 0)
        bspline.add(bt.translate(g, ref, sim), ts, g);  // one trial per file: the spline fit is slow
      const cv::Matx33d tp = to_c * test::randomPerspective(rng, {0, 0}, 30, 600) * from_c;
      const auto per = test::describeMask(warp(ref_mask, tp));
      homog.add(ht.translate(g, ref, per), tp, g);
      robust.add(hr.translate(g, ref, per), tp, g);
    }
  }
  std::cout << "files every " << stride << ", unreadable " << unreadable << "\n";
  moments.print();
  homog_sim.print();
  homog.print();
  robust.print();
  bspline.print();
  EXPECT_EQ(unreadable, 0);
  ASSERT_GT(moments.trials, 20);
  EXPECT_LT(test::median(moments.err), 1.0);
  EXPECT_LE(test::median(bspline.err), 1.0);
  EXPECT_LT(test::median(homog.err), 3.0);
  EXPECT_LT(homog.failures, homog.trials / 2);
}

}  // namespace
}  // namespace gw
