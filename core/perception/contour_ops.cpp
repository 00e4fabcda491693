#include "perception/contour_ops.hpp"

#include <algorithm>
#include <cmath>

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
  for (int j = -radius; j <= radius; ++j) ks += k[static_cast<std::size_t>(j + radius)] = std::exp(-0.5 * j * j / (sigma_px * sigma_px));
  for (double& w : k) w /= ks;
  out.resize(n);
  const auto nn = static_cast<std::ptrdiff_t>(n);
  if (static_cast<std::size_t>(2 * radius + 1) <= n) {
    // Fast path: indices wrap at most once. Interior without modulo.
    for (std::ptrdiff_t i = 0; i < nn; ++i) {
      double su = 0, sv = 0;
      if (i >= radius && i + radius < nn) {
        const cv::Point2d* p = &in[static_cast<std::size_t>(i - radius)];
        for (std::size_t j = 0; j < k.size(); ++j) {
          su += k[j] * p[j].x;
          sv += k[j] * p[j].y;
        }
      } else {
        for (int j = -radius; j <= radius; ++j) {
          std::ptrdiff_t q = i + j;
          if (q < 0) q += nn;
          else if (q >= nn) q -= nn;
          const double w = k[static_cast<std::size_t>(j + radius)];
          su += w * in[static_cast<std::size_t>(q)].x;
          sv += w * in[static_cast<std::size_t>(q)].y;
        }
      }
      out[static_cast<std::size_t>(i)] = {su, sv};
    }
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

void offsetOutward(const std::vector<cv::Point2d>& in, double d, std::vector<cv::Point2d>& out) {
  out.clear();
  const std::size_t n = in.size();
  if (n == 0) return;
  if (d == 0) {
    out = in;
    return;
  }
  out.reserve(n + 8);
  if (n == 1) {
    // A single pixel: its square.
    const cv::Point2d p = in[0];
    out = {{p.x - d, p.y - d}, {p.x + d, p.y - d}, {p.x + d, p.y + d}, {p.x - d, p.y + d}};
    return;
  }
  // Unit tangent of edge i -> i+1; a zero-length edge takes the previous direction.
  // The tangent of the last non-degenerate edge seeds the edge into vertex 0.
  cv::Point2d tin(0, 0);
  for (std::size_t k = n; k-- > 0;) {
    tin = unit(in[(k + 1) % n] - in[k]);
    if (tin != cv::Point2d(0, 0)) break;
  }
  for (std::size_t i = 0; i < n; ++i) {
    cv::Point2d tout = unit(in[i + 1 == n ? 0 : i + 1] - in[i]);
    if (tout == cv::Point2d(0, 0)) tout = tin;
    const cv::Point2d nin(tin.y, -tin.x), nout(tout.y, -tout.x);
    const double dot = nin.dot(nout);
    const cv::Point2d& p = in[i];
    if (dot < -0.5) {
      // Sharp turn (> 120 deg): square cap, two points.
      out.push_back(p + d * (nin + tin));
      out.push_back(p + d * (nout - tout));
    } else {
      const cv::Point2d s = nin + nout;  // |s|^2 = 2 + 2 dot >= 1
      out.push_back(p + s * (2.0 * d / s.dot(s)));
    }
    tin = tout;
  }
}

namespace {
ShapeMoments momentsOf(const std::vector<const std::vector<cv::Point2d>*>& polygons, double offset) {
  ShapeMoments m;
  double m00 = 0, m10 = 0, m01 = 0, m20 = 0, m11 = 0, m02 = 0;
  // Accumulate relative to a common origin for precision.
  cv::Point2d o(0, 0);
  for (const auto* poly : polygons)
    if (!poly->empty()) {
      o = (*poly)[0];
      break;
    }
  std::vector<cv::Point2d> buf;
  for (const auto* poly_ptr : polygons) {
    const auto& poly = *poly_ptr;
    const std::vector<cv::Point2d>* pp = &poly;
    if (offset != 0) {
      offsetOutward(poly, offset, buf);
      pp = &buf;
    }
    const auto& c = *pp;
    const std::size_t n = c.size();
    if (n < 3) continue;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = i + 1 == n ? 0 : i + 1;
      const double x0 = c[i].x - o.x, y0 = c[i].y - o.y, x1 = c[j].x - o.x, y1 = c[j].y - o.y;
      const double cr = x0 * y1 - x1 * y0;
      m00 += cr;
      m10 += (x0 + x1) * cr;
      m01 += (y0 + y1) * cr;
      m20 += (x0 * x0 + x0 * x1 + x1 * x1) * cr;
      m02 += (y0 * y0 + y0 * y1 + y1 * y1) * cr;
      m11 += (x0 * y1 + 2 * x0 * y0 + 2 * x1 * y1 + x1 * y0) * cr;
    }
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
  std::vector<const std::vector<cv::Point2d>*> polys;
  polys.reserve(polygons.size());
  for (const auto& p : polygons) polys.push_back(&p);
  return momentsOf(polys, offset);
}

ShapeMoments polygonMoments(const std::vector<Contour>& contours, double offset) {
  std::vector<const std::vector<cv::Point2d>*> polys;
  polys.reserve(contours.size());
  for (const auto& c : contours) polys.push_back(&c.points);
  return momentsOf(polys, offset);
}

}  // namespace gw
