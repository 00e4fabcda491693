#include "grasp/curvature.hpp"

#include <algorithm>
#include <cmath>

#include "common/cyclic_index.hpp"
#include "common/error.hpp"
#include "common/geometry.hpp"
#include "common/vector_loop.hpp"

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

namespace {

/// len[i] = |p[i + 1] - p[i]| for i in [0, n) (p interleaved x, y; n + 1 points): the
/// square roots vectorized, the same operations as one by one.
GW_VECTOR_LOOP void stepLengths(int n, const double* __restrict p, double* __restrict len) {
  for (int i = 0; i < n; ++i) {
    const double dx = p[2 * i + 2] - p[2 * i], dy = p[2 * i + 3] - p[2 * i + 1];
    len[i] = __builtin_sqrt(dx * dx + dy * dy);
  }
}

}  // namespace

double meanPointSpacing(const std::vector<cv::Point2d>& points) {
  const std::size_t n = points.size();
  if (n < 2) return 0;
  thread_local std::vector<double> len;
  len.resize(n);
  stepLengths(static_cast<int>(n) - 1, &points[0].x, len.data());
  const cv::Point2d d = points[0] - points[n - 1];  // the closing step
  len[n - 1] = std::sqrt(d.x * d.x + d.y * d.y);
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) sum += len[i];  // in order: the same sum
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

namespace {

/// contourGeometry's per-point formulas from the means pa, pb of the k points before and
/// after each point (m = pa.x, pa.y, pb.x, pb.y per point; p and nrm interleaved x, y):
/// the curvature angle (angleBetween: fastAngleDeg's operations without branches, so the
/// loop vectorizes with the same values), the outward normal from the chord pb - pa (0
/// where the chord is null: fixed afterwards) and the turn sign. Builtins only: the
/// vectorized clone inlines nothing.
GW_VECTOR_LOOP void geometryKernel(int n, const double* __restrict p, const double* __restrict m,
                                   double* __restrict curv, double* __restrict nrm, int* __restrict sgn) {
  for (int i = 0; i < n; ++i) {
    const double x = p[2 * i], y = p[2 * i + 1];
    const double pax = m[4 * i], pay = m[4 * i + 1], pbx = m[4 * i + 2], pby = m[4 * i + 3];
    const double ax = pax - x, ay = pay - y, bx = pbx - x, by = pby - y;
    const double dt = ax * bx + ay * by, cr = ax * by - ay * bx;
    const double sa = __builtin_fabs(cr), ac = __builtin_fabs(dt);
    const bool swap = sa > ac;
    const double z = (swap ? ac : sa) / (swap ? sa : ac), z2 = z * z;
    double t =
        z *
        (0.99997726 +
         z2 * (-0.33262347 + z2 * (0.19354346 + z2 * (-0.11643287 + z2 * (0.05265332 - 0.01172120 * z2)))));
    t = swap ? CV_PI / 2 - t : t;
    t = dt < 0 ? CV_PI - t : t;
    curv[i] = (sa == 0) & (ac == 0) ? 180.0 : t * kRadToDeg;
    const double tx = pbx - pax, ty = pby - pay;
    const double vx = ty, vy = -tx, l2 = vx * vx + vy * vy;
    const bool ok = l2 > 1e-24;
    const double inv = 1.0 / __builtin_sqrt(ok ? l2 : 1.0);
    nrm[2 * i] = ok ? vx * inv : 0.0;
    nrm[2 * i + 1] = ok ? vy * inv : 0.0;
    const double a2x = x - pax, a2y = y - pay;
    const double c = a2x * by - a2y * bx, eps = 1e-12 * (__builtin_fabs(a2x) + __builtin_fabs(a2y)) *
                                                (__builtin_fabs(bx) + __builtin_fabs(by));
    sgn[i] = static_cast<int>(c > eps) - static_cast<int>(c < -eps);
  }
}

}  // namespace

void contourGeometry(const std::vector<cv::Point2d>& p, int k, CurvatureFunction f, std::vector<double>* curv,
                     std::vector<cv::Point2d>* nrm, std::vector<int>* sgn) {
  const int n = static_cast<int>(p.size());
  const auto un = static_cast<std::size_t>(n);
  if (n < 3) {
    if (curv) curv->assign(un, 180.0);
    if (nrm) nrm->assign(un, cv::Point2d(0, 0));
    if (sgn) sgn->assign(un, 0);
  } else {  // every value written below (curvatureFunction or the kernel): sized, not filled
    if (curv) curv->resize(un);
    if (nrm) nrm->resize(un);
    if (sgn) sgn->resize(un);
  }
  if (n < 2) return;
  k = std::clamp(k, 1, std::max(1, (n - 1) / 2));
  if (curv && (f != CurvatureFunction::KTorsion || n < 3)) {
    *curv = curvatureFunction(p, k, f);
    curv = nullptr;
  }
  if (n < 3) sgn = nullptr;
  // Sliding sums of the k points before (sa) and after (sb) point i -> their means.
  thread_local std::vector<double> means, curv_scratch;
  thread_local std::vector<int> sgn_scratch;
  thread_local std::vector<cv::Point2d> nrm_scratch;
  means.resize(4 * un);
  cv::Point2d sa(0, 0), sb(0, 0);
  for (int j = 1; j <= k; ++j) {
    sa += p[static_cast<std::size_t>(wrapIndex(-j, n))];
    sb += p[static_cast<std::size_t>(wrapIndex(j, n))];
  }
  const double inv = 1.0 / k;
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const cv::Point2d pa = sa * inv, pb = sb * inv;
    means[4 * ui] = pa.x, means[4 * ui + 1] = pa.y, means[4 * ui + 2] = pb.x, means[4 * ui + 3] = pb.y;
    // advance to i + 1
    const int out_a = i - k < 0 ? i - k + n : i - k;
    const int in_b = i + 1 + k >= n ? i + 1 + k - n : i + 1 + k;
    const int nx = i + 1 == n ? 0 : i + 1;
    sa += p[ui] - p[static_cast<std::size_t>(out_a)];
    sb += p[static_cast<std::size_t>(in_b)] - p[static_cast<std::size_t>(nx)];
  }
  if (!curv) curv_scratch.resize(un);
  if (!nrm) nrm_scratch.resize(un);
  if (!sgn) sgn_scratch.resize(un);
  std::vector<cv::Point2d>& nv = nrm ? *nrm : nrm_scratch;
  geometryKernel(n, &p[0].x, means.data(), curv ? curv->data() : curv_scratch.data(), &nv[0].x,
                 sgn ? sgn->data() : sgn_scratch.data());
  if (!nrm) return;
  for (int i = 0; i < n; ++i) {  // a null chord: normalFromChord's fallbacks
    const auto ui = static_cast<std::size_t>(i);
    if (means[4 * ui] == means[4 * ui + 2] && means[4 * ui + 1] == means[4 * ui + 3])
      nv[ui] = normalFromChord(p, i, {0, 0});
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
