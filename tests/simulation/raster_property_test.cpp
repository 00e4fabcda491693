// Property test of rasterizeCoverage over 10^5 seeded random polygons of every
// kind the simulated cameras can produce (inside, crossing and far outside the
// borders, tiny, huge, DBL_MAX-sized, NaN/inf, degenerate, self-crossing).
// For all: the coverage lies inside the image, every alpha is in [0, 1] and the
// total never exceeds the polygon's area (under the sanitizer build, any write
// outside the accumulator fails the test). Where it is cheap, the coverage is
// compared with independent references: the exact shoelace area (polygons
// inside the image), "every pixel fully covered" (polygons containing the
// image), and supersampled point-in-polygon on a small image (every 40th).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "simulation/polygon_raster.hpp"

namespace gw {
namespace {

using Ring = std::vector<cv::Point2d>;

enum class Kind {
  Inside,
  Crossing,
  FarOutside,
  Tiny,
  Huge,
  Extreme,
  NonFinite,
  Degenerate,
  SelfCrossing,
  Count
};

const char* kindName(Kind k) {
  static const char* names[] = {"Inside",  "Crossing",  "FarOutside", "Tiny",        "Huge",
                                "Extreme", "NonFinite", "Degenerate", "SelfCrossing"};
  return names[static_cast<int>(k)];
}

double shoelace(const Ring& r) {
  double a = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const cv::Point2d &p = r[i], &q = r[(i + 1) % r.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

// Star-shaped ring (sorted angles, radii in [rmin, rmax]): simple by construction.
// Consecutive vertices are at most 1.8 * 360/n degrees apart, so with n >= 6 the
// ring contains the disc of radius rmin * cos(54 deg) > 0.58 rmin around c.
Ring starRing(std::mt19937& rng, cv::Point2d c, double rmin, double rmax, int nmin = 3) {
  std::uniform_int_distribution<int> n_dist(nmin, 14);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = n_dist(rng);
  const double phase = u(rng) * 2.0 * CV_PI;
  Ring r;
  for (int i = 0; i < n; ++i) {
    const double ang = phase + 2.0 * CV_PI * (i + 0.8 * u(rng)) / n;
    const double rad = rmin + (rmax - rmin) * u(rng);
    r.emplace_back(c.x + rad * std::cos(ang), c.y + rad * std::sin(ang));
  }
  return r;
}

struct Sample {
  Kind kind;
  std::vector<Ring> rings;
};

// One random polygon of `kind` for an image of `size` (pixel centres at integers).
Sample makeSample(std::mt19937& rng, Kind kind, cv::Size size) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double w = size.width, h = size.height;
  auto inImage = [&] { return cv::Point2d(-0.5 + w * u(rng), -0.5 + h * u(rng)); };
  auto logUniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, u(rng)); };
  Sample s{kind, {}};
  switch (kind) {
    case Kind::Inside: {
      const cv::Point2d c(w * (0.25 + 0.5 * u(rng)) - 0.5, h * (0.25 + 0.5 * u(rng)) - 0.5);
      const double room = std::min({c.x + 0.5, w - 0.5 - c.x, c.y + 0.5, h - 0.5 - c.y});
      const double rmax = room * (0.2 + 0.8 * u(rng));
      s.rings.push_back(starRing(rng, c, 0.5 * rmax, rmax, 6));  // contains the disc 0.29 rmax
      if (u(rng) < 0.5) s.rings.push_back(starRing(rng, c, 0.05 * rmax, 0.25 * rmax));
      break;
    }
    case Kind::Crossing: {
      const cv::Point2d c(-10 + (w + 20) * u(rng), -10 + (h + 20) * u(rng));
      const double rmax = 2.0 + 30.0 * u(rng);
      s.rings.push_back(starRing(rng, c, 0.5 * rmax, rmax, 6));  // contains the disc 0.29 rmax
      if (u(rng) < 0.5) s.rings.push_back(starRing(rng, c, 0.05 * rmax, 0.25 * rmax));
      break;
    }
    case Kind::FarOutside: {
      const double dist = logUniform(1e3, 1e12), ang = 2.0 * CV_PI * u(rng);
      const cv::Point2d c(w / 2 + dist * std::cos(ang), h / 2 + dist * std::sin(ang));
      s.rings.push_back(starRing(rng, c, 0.1 * dist, 0.4 * dist));
      break;
    }
    case Kind::Tiny: {
      const double r = logUniform(1e-9, 0.3);
      s.rings.push_back(starRing(rng, inImage(), 0.3 * r, r));
      break;
    }
    case Kind::Huge: {  // contains the whole image
      const double r = logUniform(1e3, 1e150);
      s.rings.push_back(starRing(rng, inImage(), r, 2.0 * r, 6));
      break;
    }
    case Kind::Extreme: {  // vertices anywhere up to DBL_MAX, random signs
      Ring r;
      const int n = 3 + static_cast<int>(6 * u(rng));
      for (int i = 0; i < n; ++i) {
        auto coordinate = [&] {
          const double m = u(rng) < 0.2 ? std::numeric_limits<double>::max() : logUniform(1e-3, 1e308);
          return u(rng) < 0.5 ? -m : m;
        };
        r.emplace_back(coordinate(), coordinate());
      }
      s.rings.push_back(r);
      break;
    }
    case Kind::NonFinite: {
      Ring r = starRing(rng, inImage(), 2.0, 8.0);
      const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity()};
      cv::Point2d& p = r[static_cast<std::size_t>(u(rng) * r.size()) % r.size()];
      (u(rng) < 0.5 ? p.x : p.y) = bad[static_cast<int>(3 * u(rng)) % 3];
      s.rings.push_back(r);
      break;
    }
    case Kind::Degenerate: {  // repeated points, collinear points, fewer than 3 points
      const cv::Point2d a = inImage(), d(u(rng) - 0.5, u(rng) - 0.5);
      const int n = static_cast<int>(7 * u(rng));
      Ring r;
      for (int i = 0; i < n; ++i) r.push_back(u(rng) < 0.5 ? a : a + d * (40.0 * u(rng)));
      s.rings.push_back(r);
      break;
    }
    case Kind::SelfCrossing: {
      Ring r;
      const int n = 3 + static_cast<int>(10 * u(rng));
      for (int i = 0; i < n; ++i) r.emplace_back(-20 + (w + 40) * u(rng), -20 + (h + 40) * u(rng));
      s.rings.push_back(r);
      break;
    }
    case Kind::Count:
      break;
  }
  return s;
}

// Even-odd point-in-polygon over all rings (simple rings, holes inside the outline).
bool insideRings(const std::vector<Ring>& rings, double x, double y) {
  bool in = false;
  for (const Ring& r : rings) {
    if (r.size() < 3) continue;
    for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
      if ((r[i].y > y) != (r[j].y > y) && x < (r[j].x - r[i].x) * (y - r[i].y) / (r[j].y - r[i].y) + r[i].x)
        in = !in;
    }
  }
  return in;
}

constexpr int kSuper = 16;  // samples per pixel side of the reference

float alphaAt(const Coverage& c, int u, int v) {
  return c.roi.contains({u, v}) ? c.alpha(v - c.roi.y, u - c.roi.x) : 0.0f;
}

// Checks that hold for every polygon.
void checkInvariants(const Sample& s, const Coverage& c, cv::Size size) {
  ASSERT_TRUE((c.roi & cv::Rect(0, 0, size.width, size.height)) == c.roi) << c.roi;
  if (c.empty()) return;
  ASSERT_EQ(c.alpha.size(), c.roi.size());
  double lo = 1.0, hi = 0.0;
  cv::minMaxLoc(c.alpha, &lo, &hi);
  ASSERT_TRUE(std::isfinite(lo) && std::isfinite(hi) && lo >= 0.0 && hi <= 1.0) << lo << " " << hi;
  const double area = std::abs(shoelace(s.rings[0]));
  if (s.kind != Kind::SelfCrossing && std::isfinite(area))
    ASSERT_LE(cv::sum(c.alpha)[0], area * (1 + 1e-5) + 1e-3);
}

void checkKnownAnswer(const Sample& s, const Coverage& c, cv::Size size) {
  switch (s.kind) {
    case Kind::Inside: {
      double area = std::abs(shoelace(s.rings[0]));
      if (s.rings.size() > 1) area -= std::abs(shoelace(s.rings[1]));
      ASSERT_NEAR(cv::sum(c.alpha)[0], area, 1e-3 + 1e-5 * area);
      break;
    }
    case Kind::Huge:
      ASSERT_EQ(c.roi, cv::Rect(0, 0, size.width, size.height));
      for (int v = 0; v < size.height; ++v)
        for (int u = 0; u < size.width; ++u) ASSERT_NEAR(c.alpha(v, u), 1.0, 1e-4) << u << "," << v;
      break;
    case Kind::FarOutside:
    case Kind::NonFinite:
    case Kind::Degenerate:
      // Zero area; collinear back-and-forth edges cancel up to float rounding.
      ASSERT_TRUE(c.empty() || cv::sum(c.alpha)[0] < 1e-4) << cv::sum(c.alpha)[0];
      break;
    default:
      break;
  }
}

// Supersampled point-in-polygon on every pixel of a small image.
void checkAgainstSupersampling(const Sample& s, const Coverage& c, cv::Size size) {
  double sum_err = 0;
  for (int v = 0; v < size.height; ++v) {
    for (int u = 0; u < size.width; ++u) {
      int hits = 0;
      for (int j = 0; j < kSuper; ++j)
        for (int i = 0; i < kSuper; ++i)
          hits += insideRings(s.rings, u - 0.5 + (i + 0.5) / kSuper, v - 0.5 + (j + 0.5) / kSuper);
      const double ref = static_cast<double>(hits) / (kSuper * kSuper);
      const double err = std::abs(alphaAt(c, u, v) - ref);
      ASSERT_LE(err, 0.1) << "pixel (" << u << ", " << v << ") coverage " << alphaAt(c, u, v) << " reference "
                          << ref;
      sum_err += err;
    }
  }
  EXPECT_LE(sum_err / size.area(), 0.02);
}

TEST(RasterizerProperty, HundredThousandRandomPolygons) {
  std::mt19937 rng(20261214);
  const cv::Size big(32, 24), small(10, 8);
  const int n = 100000, kinds = static_cast<int>(Kind::Count);
  int compared = 0;
  for (int i = 0; i < n; ++i) {
    const Kind kind = static_cast<Kind>(i % kinds);
    const bool reference = (i / kinds) % 30 == 0 && kind != Kind::SelfCrossing && kind != Kind::Extreme &&
                           kind != Kind::NonFinite;
    const cv::Size size = reference ? small : big;
    const Sample s = makeSample(rng, kind, size);
    SCOPED_TRACE(::testing::Message() << "polygon " << i << " kind " << kindName(kind));
    const Coverage c = rasterizeCoverage(s.rings, size);
    ASSERT_NO_FATAL_FAILURE(checkInvariants(s, c, size));
    ASSERT_NO_FATAL_FAILURE(checkKnownAnswer(s, c, size));
    if (reference) {
      ASSERT_NO_FATAL_FAILURE(checkAgainstSupersampling(s, c, size));
      ++compared;
    }
  }
  EXPECT_GE(compared, 2000);
}

}  // namespace
}  // namespace gw
