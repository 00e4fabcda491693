// The branch and bound's lower bound (grasp/pair_bound.hpp) against every point pair of
// seeded random ranges: no pair scores better than the bound of its two ranges (every
// quality term on, Q_gap included, both grasp types), and the bound of two single points
// is their score without Q_gap within the bound's angle slack (the bound is tight where the
// refinement ends).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "grasp/pair_bound.hpp"
#include "grasp/pair_kernels.hpp"
#include "grasp/shape_objects.hpp"

namespace gw::detail {
namespace {

struct RandomRange {
  std::vector<cv::Point2d> p, n;
  std::vector<double> alpha, fit;
  RangeSummary s;
  std::vector<double> x, y, nx, ny;  ///< p and n as arrays (the leaf kernel's input)
  PointArrays arrays() {
    for (std::size_t k = 0; k < p.size(); ++k)
      x.push_back(p[k].x), y.push_back(p[k].y), nx.push_back(n[k].x), ny.push_back(n[k].y);
    return {x.data(), y.data(), nx.data(), ny.data(), alpha.data(), fit.data()};
  }
};

/// The leaf kernel's constants of the fixture's context (as pair_refinement.cpp sets them).
LeafConstants leafOf(const QualityFrame& f, const BoundContext& ctx, bool squeezing) {
  const GraspParams& prm = ctx.prm;
  LeafConstants k;
  k.cx = f.centroid_px.x, k.cy = f.centroid_px.y;
  k.alpha_deg = prm.alpha_deg, k.beta_deg = prm.beta_deg, k.gamma_px = prm.gamma_px;
  k.min_open_px = squeezing ? prm.min_opening_px : std::max(prm.min_opening_px, prm.finger_width_px);
  k.max_open_px = prm.max_opening_px, k.fw_px = prm.finger_width_px;
  k.jaw_check = prm.jaw_fit_check, k.squeezing = squeezing;
  k.alpha_norm = 1.0 / (2.0 * (180.0 - prm.alpha_deg)), k.beta_norm = 1.0 / (2.0 * prm.beta_deg);
  k.gamma_norm = 1.0 / prm.gamma_px, k.inv_sqrt_area = f.inv_sqrt_area,
  k.inv_gyration = 1.0 / f.gyration_radius_px;
  k.inv_fw = 1.0 / prm.finger_width_px, k.clearance2_px = 2.0 * prm.clearance_px;
  k.inv_usable = 1.0 / std::min(prm.max_opening_px, f.major_hi_px - f.major_lo_px);
  k.major_x = f.major_axis.x, k.major_y = f.major_axis.y, k.major_lo = f.major_lo_px,
  k.major_hi = f.major_hi_px;
  k.inv_half = 1.0 / (0.5 * (f.major_hi_px - f.major_lo_px));
  k.w_alpha = ctx.w.alpha, k.w_beta = ctx.w.beta, k.w_gamma = ctx.w.gamma, k.w_open = ctx.w.opening;
  k.w_torque = ctx.w.torque, k.w_jaw = ctx.w.jaw, k.w_range = ctx.w.range, k.w_ends = ctx.w.ends;
  return k;
}

/// `count` points in a box of side `size` px at a random place of the 200 x 200 image,
/// normals within +-spread_deg of a random direction, curvature angles 150-180 deg,
/// flat-run lengths 0-15 px.
RandomRange randomRange(std::mt19937_64& rng, int count, double size, double spread_deg) {
  std::uniform_real_distribution<double> place(20, 180), in(0, size), dir(-M_PI, M_PI),
      off(-spread_deg / 180.0 * M_PI, spread_deg / 180.0 * M_PI), alpha(150, 180), fit(0, 15);
  RandomRange r;
  const cv::Point2d o(place(rng), place(rng));
  const double d = dir(rng);
  const double ref = d + off(rng);
  r.s.setReference({std::cos(ref), std::sin(ref)});
  for (int k = 0; k < count; ++k) {
    const double a = d + off(rng);
    r.p.push_back(o + cv::Point2d(in(rng), in(rng)));
    r.n.push_back({std::cos(a), std::sin(a)});
    r.alpha.push_back(alpha(rng));
    r.fit.push_back(fit(rng));
    r.s.add(r.p.back(), r.n.back(), r.alpha.back(), r.fit.back());
  }
  return r;
}

struct Fixture {
  ObjectDescription obj = test::makeObject({{40, 40}, {160, 40}, {160, 150}, {40, 150}},
                                           {{{80, 80}, {120, 80}, {120, 110}, {80, 110}}});
  QualityFrame frame = qualityFrame(obj);
  BoundContext ctx;
  Fixture() {
    ctx.frame = &frame;
    ctx.prm.beta_deg = 25;  // looser thresholds: more random pairs stable, Q_gap computed
    ctx.prm.gamma_px = 60;
    ctx.prm.max_opening_px = 150;
    ctx.w = ctx.prm.weights();
    ctx.w.opening = 1;  // every term on
  }
};

/// Checks every pair of 40 random range pairs of seed `seed` against their bound (both
/// types), the bound with a cutoff and the leaf kernel's bounds (odd seeds: with the jaw
/// fit check and a minimum opening); returns how many pairs were stable (their score then
/// holds Q_gap).
int checkSeed(int seed) {
  Fixture fx;
  if (seed % 2 == 1) fx.ctx.prm.jaw_fit_check = true, fx.ctx.prm.min_opening_px = 12;
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
  int stable = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const double size = trial % 4 == 0 ? 2.0 : 30.0, spread = trial % 3 == 0 ? 2.0 : 40.0;
    RandomRange a = randomRange(rng, 6, size, spread), b = randomRange(rng, 6, size, spread);
    const PointArrays pa = a.arrays(), pb = b.arrays();
    for (const bool squeezing : {true, false}) {
      const Score bound = lowerBound(a.s, b.s, squeezing, fx.ctx);
      // With a cutoff: never above the full bound; when below it, not better than the cutoff.
      const Score cutoff{bound.failed, bound.quality - 0.5};
      const Score partial = lowerBound(a.s, b.s, squeezing, fx.ctx, &cutoff);
      EXPECT_FALSE(bound.better(partial)) << "trial " << trial;
      EXPECT_FALSE(partial.better(bound) && partial.better(cutoff)) << "trial " << trial;
      const LeafConstants leaf = leafOf(fx.frame, fx.ctx, squeezing);
      double failed[6], quality[6];
      for (std::size_t i = 0; i < a.p.size(); ++i) {
        leafLowerBounds(leaf, pa, static_cast<int>(i), pb, 6, failed, quality);
        for (std::size_t j = 0; j < b.p.size(); ++j) {
          const Score s = scorePair(a.p[i], b.p[j], a.n[i], b.n[j], a.alpha[i], b.alpha[j], a.fit[i],
                                    b.fit[j], fx.frame, squeezing, fx.ctx.prm, fx.ctx.w, nullptr);
          stable += s.failed == 0;
          EXPECT_FALSE(s.better(bound))
              << "trial " << trial << " pair " << i << "," << j << ": score (" << s.failed << ", "
              << s.quality << ") bound (" << bound.failed << ", " << bound.quality << ")";
          const Score lb{static_cast<int>(failed[j]), quality[j]};
          EXPECT_FALSE(s.better(lb)) << "trial " << trial << " pair " << i << "," << j << ": leaf bound ("
                                     << lb.failed << ", " << lb.quality << ")";
        }
      }
    }
  }
  return stable;
}

class BoundSeeds : public ::testing::TestWithParam<int> {};

TEST_P(BoundSeeds, NoPointPairScoresBetterThanTheBoundOfItsRanges) { checkSeed(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Seeds, BoundSeeds, ::testing::Range(1, 41),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return "seed" + std::to_string(i.param);
                         });

// The sweep reaches stable pairs (whose score holds Q_gap, the bound's 0): a sweep of
// failing pairs only would not test the quality bound where it prunes.
TEST(Bound, SweepHoldsStablePairs) {
  int stable = 0;
  for (int seed = 1; seed < 41; ++seed) stable += checkSeed(seed);
  EXPECT_GT(stable, 20);
}

TEST(Bound, OfTwoSinglePointsIsTheirScoreWithoutGap) {
  Fixture fx;
  fx.ctx.w.gap = 0;
  std::mt19937_64 rng(7);
  int equal = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const RandomRange a = randomRange(rng, 1, 0, 30), b = randomRange(rng, 1, 0, 30);
    for (const bool squeezing : {true, false}) {
      const Score bound = lowerBound(a.s, b.s, squeezing, fx.ctx);
      const Score s = scorePair(a.p[0], b.p[0], a.n[0], b.n[0], a.alpha[0], b.alpha[0], a.fit[0], b.fit[0],
                                fx.frame, squeezing, fx.ctx.prm, fx.ctx.w, nullptr);
      // (a criterion within the slack of its threshold may count as not failed in the bound)
      EXPECT_LE(bound.failed, s.failed) << trial;
      if (bound.failed != s.failed) continue;
      ++equal;
      EXPECT_NEAR(bound.quality, s.quality, 1e-3) << trial;  // 1e-4 rad slack per arc
    }
  }
  EXPECT_GE(equal, 390);  // of 400
}

// The leaf kernel's bound is tight: the score of the pair without Q_gap, but for the 2e-3
// deg taken off each beta, the polynomial atan's error (< 1e-3 deg each) and 1e-9.
TEST(LeafBound, IsTheScoreWithoutGapWithinTheAngleSlack) {
  Fixture fx;
  fx.ctx.w.gap = 0;
  std::mt19937_64 rng(11);
  int equal = 0, total = 0;
  for (int trial = 0; trial < 100; ++trial) {
    RandomRange a = randomRange(rng, 5, 40, 30), b = randomRange(rng, 5, 40, 30);
    const PointArrays pa = a.arrays(), pb = b.arrays();
    for (const bool squeezing : {true, false}) {
      const LeafConstants leaf = leafOf(fx.frame, fx.ctx, squeezing);
      double failed[5], quality[5];
      for (int i = 0; i < 5; ++i) {
        leafLowerBounds(leaf, pa, i, pb, 5, failed, quality);
        for (int j = 0; j < 5; ++j) {
          const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
          const Score s = scorePair(a.p[ui], b.p[uj], a.n[ui], b.n[uj], a.alpha[ui], b.alpha[uj], a.fit[ui],
                                    b.fit[uj], fx.frame, squeezing, fx.ctx.prm, fx.ctx.w, nullptr);
          ++total;
          if (static_cast<int>(failed[j]) != s.failed) continue;
          ++equal;
          EXPECT_NEAR(quality[j], s.quality, 3e-3 / fx.ctx.prm.beta_deg + 1e-8)
              << trial;  // (2e-3 + 1e-3) x 2 / (2 beta)
        }
      }
    }
  }
  EXPECT_GE(equal, total - total / 100);
}

}  // namespace
}  // namespace gw::detail
