#include "polygon/polygon_error.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/error.hpp"

namespace gw {

const char* name(PolygonErrorFunction f) { return enumName(f); }

PolygonErrorFunction polygonErrorFunctionFromName(const std::string& s) {
  return kPolygonErrorFunctionTable.parse(s);
}

double PolygonErrors::value(PolygonErrorFunction f) const {
  switch (f) {
    case PolygonErrorFunction::E2:
      return e2_px2;
    case PolygonErrorFunction::EInf:
      return einf_px;
    case PolygonErrorFunction::Eo:
      return eo;
  }
  return e2_px2;
}

ChordCost::ChordCost(const std::vector<cv::Point2d>& points) : n_(static_cast<int>(points.size())) {
  cv::Point2d mean(0, 0);
  for (const auto& q : points) mean += q;
  if (n_ > 0) mean *= 1.0 / n_;
  p_.reserve(points.size());
  for (const auto& q : points) p_.push_back(q - mean);
  prefix_.assign(2 * static_cast<std::size_t>(n_) + 1, Sums{});
  for (int i = 0; i < 2 * n_; ++i) {
    const cv::Point2d& q = p_[static_cast<std::size_t>(i % n_)];
    Sums s = prefix_[static_cast<std::size_t>(i)];
    s.x += q.x;
    s.y += q.y;
    s.xx += q.x * q.x;
    s.yy += q.y * q.y;
    s.xy += q.x * q.y;
    prefix_[static_cast<std::size_t>(i) + 1] = s;
  }
}

ChordCost::Sums ChordCost::range(int from, int count) const {
  const Sums& hi = prefix_[static_cast<std::size_t>(from + count)];
  const Sums& lo = prefix_[static_cast<std::size_t>(from)];
  return {hi.x - lo.x, hi.y - lo.y, hi.xx - lo.xx, hi.yy - lo.yy, hi.xy - lo.xy};
}

double ChordCost::e2(int a, int b) const {
  int count = b - a - 1;  // points strictly between
  if (count < 0) count += n_;
  if (a == b) count = n_ - 1;
  if (count <= 0) return 0.0;
  const Sums s = range((a + 1) % n_, count);
  const cv::Point2d pa = p_[static_cast<std::size_t>(a)], pb = p_[static_cast<std::size_t>(b)];
  const double dx = pb.x - pa.x, dy = pb.y - pa.y, len2 = dx * dx + dy * dy;
  if (len2 < 1e-18) {  // distance to the point p_a
    return s.xx + s.yy - 2 * (pa.x * s.x + pa.y * s.y) + count * (pa.x * pa.x + pa.y * pa.y);
  }
  // cross = dx*y - dy*x - c, c = dx*pa.y - dy*pa.x
  const double c = dx * pa.y - dy * pa.x;
  const double sum = dx * dx * s.yy + dy * dy * s.xx + c * c * count - 2 * dx * dy * s.xy - 2 * c * dx * s.y +
                     2 * c * dy * s.x;
  return std::max(0.0, sum / len2);
}

cv::Rect2d boundingBox(const std::vector<cv::Point2d>& points) {
  if (points.empty()) return {};
  double x0 = points[0].x, x1 = x0, y0 = points[0].y, y1 = y0;
  for (const auto& p : points) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

namespace {

double lineDistance(const cv::Point2d& p, const cv::Point2d& a, const cv::Point2d& b) {
  const cv::Point2d d = b - a;
  const double len = std::hypot(d.x, d.y);
  if (len < 1e-9) return cv::norm(p - a);
  return std::abs(d.x * (p.y - a.y) - d.y * (p.x - a.x)) / len;
}

void checkVertices(int n, const std::vector<int>& v) {
  if (v.empty()) throw std::invalid_argument("polygon with no vertices");
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] < 0 || v[i] >= n) throw std::invalid_argument("polygon vertex index out of range");
    if (i > 0 && v[i] <= v[i - 1]) throw std::invalid_argument("polygon vertex indices must increase");
  }
}

}  // namespace

PolygonErrors polygonErrors(const std::vector<cv::Point2d>& points, const ChordCost& cost,
                            const std::vector<int>& vertices, bool with_einf) {
  const int n = static_cast<int>(points.size());
  checkVertices(n, vertices);
  PolygonErrors r;
  r.n_d = static_cast<int>(vertices.size());
  r.n_points = n;
  const std::size_t m = vertices.size();
  for (std::size_t j = 0; j < m; ++j) {
    const int a = vertices[j], b = vertices[(j + 1) % m];
    r.e2_px2 += cost.e2(a, b);
    if (!with_einf) continue;
    const cv::Point2d pa = points[static_cast<std::size_t>(a)], pb = points[static_cast<std::size_t>(b)];
    for (int i = (a + 1) % n; i != b; i = (i + 1) % n)
      r.einf_px = std::max(r.einf_px, lineDistance(points[static_cast<std::size_t>(i)], pa, pb));
    if (m == 1) break;
  }
  if (r.e2_px2 < 1e-9) r.e2_px2 = 0;  // rounding of the O(1) sums
  r.eo = r.e2_px2 == 0 ? static_cast<double>(r.n_d) / n : r.e2_px2 * r.n_d / (static_cast<double>(n) * n);
  return r;
}

PolygonErrors polygonErrors(const std::vector<cv::Point2d>& points, const std::vector<int>& vertices) {
  return polygonErrors(points, ChordCost(points), vertices, true);
}

}  // namespace gw
