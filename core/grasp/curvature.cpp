#include "grasp/curvature.hpp"

#include <algorithm>
#include <cmath>

#include "common/cyclic_index.hpp"
#include "common/error.hpp"
#include "common/geometry.hpp"

namespace gw {
namespace {

/// Angle (deg, [0, 180]) between vectors a and b; 180 when one is null.
inline double angleBetween(cv::Point2d a, cv::Point2d b) {
  const double cr = a.x * b.y - a.y * b.x, dt = a.dot(b);
  if ((cr == 0 && dt == 0)) return 180.0;
  return fastAngleDeg(dt, cr);
}

/// Means of the k points before (pa) and after (pb) point i, O(k).
void neighbourMeans(const std::vector<cv::Point2d>& p, int i, int k, cv::Point2d& pa, cv::Point2d& pb) {
  const int n = static_cast<int>(p.size());
  pa = pb = {0, 0};
  for (int j = 1; j <= k; ++j) {
    pa += p[static_cast<std::size_t>(wrapIndex(i - j, n))];
    pb += p[static_cast<std::size_t>(wrapIndex(i + j, n))];
  }
  pa *= 1.0 / k;
  pb *= 1.0 / k;
}

/// Prefix sums over the contour repeated three times, so that sums over
/// windows [i-k, i+k] are O(1) for every i in [0, n).
struct PrefixSums {
  std::vector<cv::Point2d> s;  // s[j] = sum of q[0..j-1], q = p repeated 3 times
  int n;
  explicit PrefixSums(const std::vector<cv::Point2d>& p) : n(static_cast<int>(p.size())) {
    s.resize(static_cast<std::size_t>(3 * n + 1));
    for (int j = 0; j < 3 * n; ++j)
      s[static_cast<std::size_t>(j + 1)] =
          s[static_cast<std::size_t>(j)] + p[static_cast<std::size_t>(j % n)];
  }
  /// Sum of p[a..b] (inclusive), -n <= a <= b < 2n.
  cv::Point2d sum(int a, int b) const {
    return s[static_cast<std::size_t>(b + n + 1)] - s[static_cast<std::size_t>(a + n)];
  }
};

}  // namespace

double angleFromDotCross(double c, double s) { return fastAngleDeg(c, s); }

double meanPointSpacing(const std::vector<cv::Point2d>& points) {
  const std::size_t n = points.size();
  if (n < 2) return 0;
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2d d = points[i + 1 == n ? 0 : i + 1] - points[i];
    sum += std::sqrt(d.x * d.x + d.y * d.y);
  }
  return sum / static_cast<double>(n);
}

int kFromFingerWidth(double finger_width_px, double spacing_px, std::size_t n_points) {
  int k = 1;
  if (spacing_px > 0 && std::isfinite(finger_width_px))
    k = static_cast<int>(std::lround(finger_width_px / (2.0 * spacing_px)));
  const int kmax = std::max(1, (static_cast<int>(n_points) - 1) / 2);
  return std::clamp(k, 1, kmax);
}

double curvatureAt(const std::vector<cv::Point2d>& p, int i, int k, CurvatureFunction f) {
  const int n = static_cast<int>(p.size());
  if (n < 3) return 180.0;
  k = std::clamp(k, 1, std::max(1, (n - 1) / 2));
  i = wrapIndex(i, n);
  const cv::Point2d& pi = p[static_cast<std::size_t>(i)];
  switch (f) {
    case CurvatureFunction::KTorsion: {
      cv::Point2d pa, pb;
      neighbourMeans(p, i, k, pa, pb);
      return angleBetween(pa - pi, pb - pi);
    }
    case CurvatureFunction::KCosine:
      return angleBetween(p[static_cast<std::size_t>(wrapIndex(i - k, n))] - pi,
                          p[static_cast<std::size_t>(wrapIndex(i + k, n))] - pi);
    case CurvatureFunction::KCurvature: {
      cv::Point2d before(0, 0), after(0, 0);
      for (int j = 0; j < k; ++j) {
        after += unit(p[static_cast<std::size_t>(wrapIndex(i + j + 1, n))] -
                      p[static_cast<std::size_t>(wrapIndex(i + j, n))]);
        before += unit(p[static_cast<std::size_t>(wrapIndex(i - j, n))] -
                       p[static_cast<std::size_t>(wrapIndex(i - j - 1, n))]);
      }
      // angle between -before and after == 180 - |turning|
      return angleBetween(-before, after);
    }
  }
  return 180.0;
}

std::vector<double> curvatureFunction(const std::vector<cv::Point2d>& p, int k, CurvatureFunction f) {
  const int n = static_cast<int>(p.size());
  std::vector<double> out(static_cast<std::size_t>(n), 180.0);
  if (n < 3) return out;
  k = std::clamp(k, 1, std::max(1, (n - 1) / 2));
  if (f != CurvatureFunction::KTorsion) {
    for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = curvatureAt(p, i, k, f);
    return out;
  }
  const PrefixSums ps(p);
  const double inv = 1.0 / k;
  for (int i = 0; i < n; ++i) {
    const cv::Point2d& pi = p[static_cast<std::size_t>(i)];
    const cv::Point2d pa = ps.sum(i - k, i - 1) * inv, pb = ps.sum(i + 1, i + k) * inv;
    out[static_cast<std::size_t>(i)] = angleBetween(pa - pi, pb - pi);
  }
  return out;
}

std::vector<int> turnSigns(const std::vector<cv::Point2d>& p, int k) {
  const int n = static_cast<int>(p.size());
  std::vector<int> out(static_cast<std::size_t>(n), 0);
  if (n < 3) return out;
  k = std::clamp(k, 1, std::max(1, (n - 1) / 2));
  const PrefixSums ps(p);
  const double inv = 1.0 / k;
  for (int i = 0; i < n; ++i) {
    const cv::Point2d& pi = p[static_cast<std::size_t>(i)];
    const cv::Point2d a = pi - ps.sum(i - k, i - 1) * inv, b = ps.sum(i + 1, i + k) * inv - pi;
    const double c = a.x * b.y - a.y * b.x,
                 eps = 1e-12 * (std::abs(a.x) + std::abs(a.y)) * (std::abs(b.x) + std::abs(b.y));
    out[static_cast<std::size_t>(i)] = c > eps ? 1 : (c < -eps ? -1 : 0);
  }
  return out;
}

double bendingGain(CurvatureFunction f, int k) {
  k = std::max(1, k);
  return f == CurvatureFunction::KTorsion ? (2.0 * k + 1.0) / 3.0 : static_cast<double>(k);
}

namespace {
cv::Point2d normalFromChord(const std::vector<cv::Point2d>& p, int i, cv::Point2d t) {
  const int n = static_cast<int>(p.size());
  if (t.x == 0 && t.y == 0)
    t = p[static_cast<std::size_t>(wrapIndex(i + 1, n))] - p[static_cast<std::size_t>(wrapIndex(i - 1, n))];
  if (t.x == 0 && t.y == 0)
    t = p[static_cast<std::size_t>(wrapIndex(i + 1, n))] - p[static_cast<std::size_t>(i)];
  return unit(cv::Point2d(t.y, -t.x));
}
}  // namespace

void contourGeometry(const std::vector<cv::Point2d>& p, int k, CurvatureFunction f, std::vector<double>* curv,
                     std::vector<cv::Point2d>* nrm, std::vector<int>* sgn) {
  const int n = static_cast<int>(p.size());
  const auto un = static_cast<std::size_t>(n);
  if (curv) curv->assign(un, 180.0);
  if (nrm) nrm->assign(un, cv::Point2d(0, 0));
  if (sgn) sgn->assign(un, 0);
  if (n < 2) return;
  k = std::clamp(k, 1, std::max(1, (n - 1) / 2));
  if (curv && (f != CurvatureFunction::KTorsion || n < 3)) {
    *curv = curvatureFunction(p, k, f);
    curv = nullptr;
  }
  if (n < 3) sgn = nullptr;
  // Sliding sums of the k points before (sa) and after (sb) point i.
  cv::Point2d sa(0, 0), sb(0, 0);
  for (int j = 1; j <= k; ++j) {
    sa += p[static_cast<std::size_t>(wrapIndex(-j, n))];
    sb += p[static_cast<std::size_t>(wrapIndex(j, n))];
  }
  const double inv = 1.0 / k;
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const cv::Point2d& pi = p[ui];
    const cv::Point2d pa = sa * inv, pb = sb * inv;
    if (curv) (*curv)[ui] = angleBetween(pa - pi, pb - pi);
    if (nrm) (*nrm)[ui] = normalFromChord(p, i, pb - pa);
    if (sgn) {
      const cv::Point2d a = pi - pa, b = pb - pi;
      const double c = a.x * b.y - a.y * b.x,
                   eps = 1e-12 * (std::abs(a.x) + std::abs(a.y)) * (std::abs(b.x) + std::abs(b.y));
      (*sgn)[ui] = c > eps ? 1 : (c < -eps ? -1 : 0);
    }
    // advance to i + 1
    const int out_a = i - k < 0 ? i - k + n : i - k;
    const int in_b = i + 1 + k >= n ? i + 1 + k - n : i + 1 + k;
    const int nx = i + 1 == n ? 0 : i + 1;
    sa += pi - p[static_cast<std::size_t>(out_a)];
    sb += p[static_cast<std::size_t>(in_b)] - p[static_cast<std::size_t>(nx)];
  }
}

cv::Point2d normalAt(const std::vector<cv::Point2d>& p, int i, int k) {
  const int n = static_cast<int>(p.size());
  if (n < 2) return {0, 0};
  k = std::clamp(k, 1, std::max(1, (n - 1) / 2));
  i = wrapIndex(i, n);
  cv::Point2d pa, pb;
  neighbourMeans(p, i, k, pa, pb);
  return normalFromChord(p, i, pb - pa);
}

std::vector<cv::Point2d> normals(const std::vector<cv::Point2d>& p, int k) {
  const int n = static_cast<int>(p.size());
  std::vector<cv::Point2d> out(static_cast<std::size_t>(n), cv::Point2d(0, 0));
  if (n < 2) return out;
  k = std::clamp(k, 1, std::max(1, (n - 1) / 2));
  const PrefixSums ps(p);
  for (int i = 0; i < n; ++i)
    out[static_cast<std::size_t>(i)] =
        normalFromChord(p, i, (ps.sum(i + 1, i + k) - ps.sum(i - k, i - 1)) * (1.0 / k));
  return out;
}

}  // namespace gw
