#include "perception/contour_ops.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "common/vector_loop.hpp"
#include "perception/chain_code.hpp"

namespace gw {

namespace {
template <class P>
double shoelace(const std::vector<P>& c) {
  const std::size_t n = c.size();
  if (n < 3) return 0.0;
  // Relative to the first point for precision.
  const double u0 = c[0].x, v0 = c[0].y;
  double s = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = i + 1 == n ? 0 : i + 1;
    s += (c[i].x - u0) * (c[j].y - v0) - (c[j].x - u0) * (c[i].y - v0);
  }
  return 0.5 * s;
}

/// Integer points: the same sum in exact 64-bit arithmetic (equal to the double one,
/// whose products and sums of pixel coordinates are exact too), vectorizable.
double shoelace(const std::vector<cv::Point>& c) {
  const std::size_t n = c.size();
  if (n < 3) return 0.0;
  std::int64_t s =
      static_cast<std::int64_t>(c[n - 1].x) * c[0].y - static_cast<std::int64_t>(c[0].x) * c[n - 1].y;
  for (std::size_t i = 0; i + 1 < n; ++i)
    s += static_cast<std::int64_t>(c[i].x) * c[i + 1].y - static_cast<std::int64_t>(c[i + 1].x) * c[i].y;
  return 0.5 * static_cast<double>(s);
}

/// out[t] = sum_j k[j] in[t + 2 j] over t < len (interleaved u, v: a tap j moves by j points),
/// summed in the order j = 0, 1, ... as a point-by-point loop would.
GW_VECTOR_LOOP void convolveTaps(const double* in, const double* k, std::size_t taps, std::size_t len,
                                 double* out) {
  for (std::size_t t = 0; t < len; ++t) out[t] = k[0] * in[t];
  for (std::size_t j = 1; j < taps; ++j) {
    const double w = k[j];
    const double* src = in + 2 * j;
    for (std::size_t t = 0; t < len; ++t) out[t] += w * src[t];
  }
}

cv::Point2d unit(cv::Point2d p) {
  const double l2 = p.x * p.x + p.y * p.y;
  return l2 > 1e-24 ? p * (1.0 / std::sqrt(l2)) : cv::Point2d(0, 0);
}
}  // namespace

double signedAreaScreen(const std::vector<cv::Point2d>& contour) { return shoelace(contour); }
double signedAreaScreen(const std::vector<cv::Point>& contour) { return shoelace(contour); }

cv::Point2d outwardNormal(const std::vector<cv::Point2d>& contour, std::size_t i) {
  const std::size_t n = contour.size();
  if (n < 2) return {0, 0};
  const cv::Point2d t = contour[(i + 1) % n] - contour[i % n];
  return unit({t.y, -t.x});
}

cv::Point2d vertexOutwardNormal(const std::vector<cv::Point2d>& contour, std::size_t i) {
  const std::size_t n = contour.size();
  if (n < 2) return {0, 0};
  const cv::Point2d t = contour[(i + 1) % n] - contour[(i + n - 1) % n];
  return unit({t.y, -t.x});
}

void smoothClosedContour(const std::vector<cv::Point2d>& in, double sigma_px, std::vector<cv::Point2d>& out) {
  const std::size_t n = in.size();
  if (sigma_px <= 0 || n < 3) {
    out = in;
    return;
  }
  const int radius = static_cast<int>(std::ceil(3.0 * sigma_px));
  std::vector<double> k(static_cast<std::size_t>(2 * radius + 1));
  double ks = 0;
  for (int j = -radius; j <= radius; ++j)
    ks += k[static_cast<std::size_t>(j + radius)] = std::exp(-0.5 * j * j / (sigma_px * sigma_px));
  for (double& w : k) w /= ks;
  out.resize(n);
  const auto nn = static_cast<std::ptrdiff_t>(n);
  if (static_cast<std::size_t>(2 * radius + 1) <= n) {
    // Fast path: indices wrap at most once. The contour padded by `radius` points each side
    // (circularly), then one tap at a time over all points: the same sums in the same order as
    // point by point, without its chain of dependent additions.
    thread_local std::vector<cv::Point2d> padded;
    padded.resize(n + 2 * static_cast<std::size_t>(radius));
    const auto r = static_cast<std::size_t>(radius);
    std::copy(in.end() - radius, in.end(), padded.begin());
    std::copy(in.begin(), in.end(), padded.begin() + radius);
    std::copy(in.begin(), in.begin() + radius, padded.begin() + static_cast<std::ptrdiff_t>(r + n));
    convolveTaps(&padded[0].x, k.data(), k.size(), 2 * n, &out[0].x);
  } else {
    for (std::ptrdiff_t i = 0; i < nn; ++i) {
      double su = 0, sv = 0;
      for (int j = -radius; j <= radius; ++j) {
        const std::ptrdiff_t q = ((i + j) % nn + nn) % nn;
        const double w = k[static_cast<std::size_t>(j + radius)];
        su += w * in[static_cast<std::size_t>(q)].x;
        sv += w * in[static_cast<std::size_t>(q)].y;
      }
      out[static_cast<std::size_t>(i)] = {su, sv};
    }
  }
}

std::vector<int> mSampleIndices(std::size_t n, int m) {
  m = std::max(1, m);
  std::vector<int> idx;
  idx.reserve(n / static_cast<std::size_t>(m) + 1);
  for (std::size_t i = 0; i < n; i += static_cast<std::size_t>(m)) idx.push_back(static_cast<int>(i));
  return idx;
}

namespace {

/// A polygon to integrate, optionally traversed backwards (index 0 kept, then
/// n-1, n-2, ...) so that it follows the orientation convention.
template <class P>
struct PolyRef {
  const std::vector<P>* pts;
  bool reversed;
  std::size_t size() const { return pts->size(); }
  cv::Point2d at(std::size_t i) const {
    const std::size_t n = pts->size();
    const P& p = (*pts)[reversed && i != 0 ? n - i : i];
    return {static_cast<double>(p.x), static_cast<double>(p.y)};
  }
};

/// Unit vector from a to b; (0,0) for a zero-length edge. Integer 8-connected
/// steps (the raw borders of findContours) use a table instead of sqrt.
cv::Point2d unitEdge(const cv::Point2d& a, const cv::Point2d& b, bool integer_steps) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  if (integer_steps && std::abs(dx) <= 1 && std::abs(dy) <= 1) {
    constexpr double r = 0.70710678118654752440;
    static const cv::Point2d table[3][3] = {
        {{-r, -r}, {-1, 0}, {-r, r}}, {{0, -1}, {0, 0}, {0, 1}}, {{r, -r}, {1, 0}, {r, r}}};
    return table[static_cast<int>(dx) + 1][static_cast<int>(dy) + 1];
  }
  return unit({dx, dy});
}

/// Calls emit(q) for each vertex of the polygon offset outward by d (see offsetOutward()).
template <class Poly, class Emit>
void forEachOffsetVertex(const Poly& in, double d, bool integer_steps, Emit&& emit) {
  const std::size_t n = in.size();
  if (n == 0) return;
  if (d == 0) {
    for (std::size_t i = 0; i < n; ++i) emit(in.at(i));
    return;
  }
  if (n == 1) {
    // A single pixel: its square.
    const cv::Point2d p = in.at(0);
    emit({p.x - d, p.y - d});
    emit({p.x + d, p.y - d});
    emit({p.x + d, p.y + d});
    emit({p.x - d, p.y + d});
    return;
  }
  // Unit tangent of edge i -> i+1; a zero-length edge takes the previous direction.
  // The tangent of the last non-degenerate edge seeds the edge into vertex 0.
  cv::Point2d tin(0, 0);
  for (std::size_t k = n; k-- > 0;) {
    tin = unitEdge(in.at(k), in.at((k + 1) % n), integer_steps);
    if (tin != cv::Point2d(0, 0)) break;
  }
  cv::Point2d p = in.at(0);
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2d next = in.at(i + 1 == n ? 0 : i + 1);
    cv::Point2d tout = unitEdge(p, next, integer_steps);
    if (tout == cv::Point2d(0, 0)) tout = tin;
    const cv::Point2d nin(tin.y, -tin.x), nout(tout.y, -tout.x);
    const double dot = nin.dot(nout);
    if (dot < -0.5) {
      // Sharp turn (> 120 deg): square cap, two points.
      emit(p + d * (nin + tin));
      emit(p + d * (nout - tout));
    } else {
      const cv::Point2d s = nin + nout;  // |s|^2 = 2 + 2 dot >= 1
      emit(p + s * (2.0 * d / s.dot(s)));
    }
    tin = tout;
    p = next;
  }
}

/// forEachOffsetVertex's one or two offset vertices of a raw pixel border's vertex, as
/// displacements for every pair (incoming step, outgoing step), computed by the same
/// formulas (ContourOps.PixelBorderMomentsEqualPolygonMomentsOfTheSameBorders compares
/// the moments of the two paths).
struct StepTurns {
  double d;  ///< the offset the table was built for, px
  cv::Point2d first[8][8], second[8][8];
  bool two[8][8] = {};
  explicit StepTurns(double offset_px) : d(offset_px) {
    for (int a = 0; a < 8; ++a)
      for (int b = 0; b < 8; ++b) {
        const cv::Point2d tin = unitEdge({0, 0}, {double(kChainDu[a]), double(kChainDv[a])}, true);
        const cv::Point2d tout = unitEdge({0, 0}, {double(kChainDu[b]), double(kChainDv[b])}, true);
        const cv::Point2d nin(tin.y, -tin.x), nout(tout.y, -tout.x);
        two[a][b] = nin.dot(nout) < -0.5;
        if (two[a][b]) {
          first[a][b] = d * (nin + tin);
          second[a][b] = d * (nout - tout);
        } else {
          const cv::Point2d s = nin + nout;
          first[a][b] = s * (2.0 * d / s.dot(s));
        }
      }
  }
};

/// forEachOffsetVertex() for a raw pixel border (every step an 8-connected unit step,
/// the output of border following): a table lookup a vertex instead of two unit
/// vectors and a division. Other polygons go the general way.
template <class Emit>
void forEachPixelOffsetVertex(const PolyRef<cv::Point>& in, double d, Emit&& emit) {
  const std::size_t n = in.size();
  if (n < 2 || d == 0) return forEachOffsetVertex(in, d, true, emit);
  auto pixel = [&](std::size_t i) -> const cv::Point& {
    return (*in.pts)[in.reversed && i != 0 ? n - i : i];
  };
  thread_local std::vector<signed char> codes;
  codes.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point& p = pixel(i);
    const cv::Point& q = pixel(i + 1 == n ? 0 : i + 1);
    const int c = chainCode(q.x - p.x, q.y - p.y);
    if (c < 0) return forEachOffsetVertex(in, d, true, emit);
    codes[i] = static_cast<signed char>(c);
  }
  thread_local StepTurns turns(d);
  if (turns.d != d) turns = StepTurns(d);
  int cin = codes[n - 1];
  for (std::size_t i = 0; i < n; ++i) {
    const int cout = codes[i];
    const cv::Point2d p(pixel(i).x, pixel(i).y);
    emit(p + turns.first[cin][cout]);
    if (turns.two[cin][cout]) emit(p + turns.second[cin][cout]);
    cin = cout;
  }
}

}  // namespace

void offsetOutward(const std::vector<cv::Point2d>& in, double d, std::vector<cv::Point2d>& out) {
  out.clear();
  out.reserve(in.size() + 8);
  forEachOffsetVertex(PolyRef<cv::Point2d>{&in, false}, d, false,
                      [&](const cv::Point2d& q) { out.push_back(q); });
}

namespace {
template <class P>
ShapeMoments momentsOf(const std::vector<PolyRef<P>>& polygons, double offset, bool integer_steps) {
  ShapeMoments m;
  double m00 = 0, m10 = 0, m01 = 0, m20 = 0, m11 = 0, m02 = 0;
  // Accumulate relative to a common origin for precision.
  cv::Point2d o(0, 0);
  for (const auto& poly : polygons)
    if (poly.size() > 0) {
      o = poly.at(0);
      break;
    }
  for (const auto& poly : polygons) {
    // Green's theorem over the (offset) polygon, streamed: no buffer.
    bool first = true;
    cv::Point2d q0, prev;
    int count = 0;
    auto edge = [&](const cv::Point2d& a, const cv::Point2d& b) {
      const double x0 = a.x, y0 = a.y, x1 = b.x, y1 = b.y;
      const double cr = x0 * y1 - x1 * y0;
      m00 += cr;
      m10 += (x0 + x1) * cr;
      m01 += (y0 + y1) * cr;
      m20 += (x0 * x0 + x0 * x1 + x1 * x1) * cr;
      m02 += (y0 * y0 + y0 * y1 + y1 * y1) * cr;
      m11 += (x0 * y1 + 2 * x0 * y0 + 2 * x1 * y1 + x1 * y0) * cr;
    };
    auto vertex = [&](const cv::Point2d& q) {
      const cv::Point2d r = q - o;
      if (first) {
        q0 = r;
        first = false;
      } else {
        edge(prev, r);
      }
      prev = r;
      ++count;
    };
    if constexpr (std::is_same_v<P, cv::Point>)
      forEachPixelOffsetVertex(poly, offset, vertex);
    else
      forEachOffsetVertex(poly, offset, integer_steps, vertex);
    if (count > 1) edge(prev, q0);  // closing edge (with 2 vertices it cancels the first)
  }
  m00 /= 2;
  m10 /= 6;
  m01 /= 6;
  m20 /= 12;
  m02 /= 12;
  m11 /= 24;
  m.area_px2 = m00;
  if (std::abs(m00) < 1e-12) {
    m.centroid_px = o;
    return m;
  }
  const double cx = m10 / m00, cy = m01 / m00;
  m.centroid_px = {cx + o.x, cy + o.y};
  m.mu20 = m20 - cx * m10;
  m.mu02 = m02 - cy * m01;
  m.mu11 = m11 - cx * m01;
  m.theta_min_rad = 0.5 * std::atan2(2 * m.mu11, m.mu20 - m.mu02);
  if (m.theta_min_rad <= -CV_PI / 2) m.theta_min_rad += CV_PI;
  const double mean = 0.5 * (m.mu20 + m.mu02);
  const double dev = std::sqrt(0.25 * (m.mu20 - m.mu02) * (m.mu20 - m.mu02) + m.mu11 * m.mu11);
  m.inertia_min = mean - dev;
  m.inertia_max = mean + dev;
  return m;
}

}  // namespace

ShapeMoments polygonMoments(const std::vector<std::vector<cv::Point2d>>& polygons, double offset) {
  std::vector<PolyRef<cv::Point2d>> polys;
  polys.reserve(polygons.size());
  for (const auto& p : polygons) polys.push_back({&p, false});
  return momentsOf(polys, offset, false);
}

ShapeMoments polygonMoments(const std::vector<Contour>& contours, double offset) {
  std::vector<PolyRef<cv::Point2d>> polys;
  polys.reserve(contours.size());
  for (const auto& c : contours) polys.push_back({&c.points, false});
  return momentsOf(polys, offset, false);
}

ShapeMoments pixelBorderMoments(const std::vector<const std::vector<cv::Point>*>& borders,
                                const std::vector<bool>& external, double offset) {
  std::vector<PolyRef<cv::Point>> polys;
  polys.reserve(borders.size());
  for (std::size_t i = 0; i < borders.size(); ++i) {
    const double a = signedAreaScreen(*borders[i]);
    const bool ext = i < external.size() ? external[i] : i == 0;
    polys.push_back({borders[i], ext ? a < 0 : a > 0});
  }
  return momentsOf(polys, offset, true);
}

}  // namespace gw
