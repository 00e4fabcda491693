#include "simulation/polygon_raster.hpp"

#include <algorithm>
#include <cmath>

#include "simulation/planar_object.hpp"

namespace gw {

namespace {

using Ring = std::vector<cv::Point2d>;

double coord(const cv::Point2d& p, int axis) { return axis == 0 ? p.x : p.y; }

// Point of segment p-q where coordinate `axis` equals b (p and q on opposite
// sides). The halves keep q - p finite for coordinates near DBL_MAX.
cv::Point2d crossing(const cv::Point2d& p, const cv::Point2d& q, int axis, double b) {
  const double cp = coord(p, axis), cq = coord(q, axis);
  const double t = std::clamp((0.5 * b - 0.5 * cp) / (0.5 * cq - 0.5 * cp), 0.0, 1.0);
  cv::Point2d r((1.0 - t) * p.x + t * q.x, (1.0 - t) * p.y + t * q.y);
  (axis == 0 ? r.x : r.y) = b;
  return r;
}

// Sutherland-Hodgman against one half-plane (coordinate `axis` >= b, or <= b
// when `below`). For every point inside the half-plane the winding number is
// unchanged (the part outside is replaced by a path along the border), so
// clipping any ring, even a self-crossing one, keeps the coverage exact.
void clipHalfPlane(const Ring& in, Ring& out, int axis, double b, bool below) {
  out.clear();
  const std::size_t n = in.size();
  auto inside = [&](const cv::Point2d& p) { return below ? coord(p, axis) <= b : coord(p, axis) >= b; };
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2d& p = in[i];
    const cv::Point2d& q = in[(i + 1) % n];
    const bool pin = inside(p), qin = inside(q);
    if (pin) out.push_back(p);
    if (pin != qin) out.push_back(crossing(p, q, axis, b));
  }
}

// The ring clipped to [0, w] x [0, h]; every output coordinate is finite and
// inside the box (a crossing that rounds outside is clamped back onto it).
void clipToBox(const Ring& ring, double w, double h, Ring& out, Ring& tmp) {
  clipHalfPlane(ring, out, 0, 0.0, false);
  clipHalfPlane(out, tmp, 0, w, true);
  clipHalfPlane(tmp, out, 1, 0.0, false);
  clipHalfPlane(out, tmp, 1, h, true);
  out.clear();
  for (const cv::Point2d& p : tmp) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      out.clear();
      return;
    }
    out.emplace_back(std::clamp(p.x, 0.0, w), std::clamp(p.y, 0.0, h));
  }
}

// Exact signed-area accumulation (the "font-rs" method, R. Levien 2016): every
// edge adds, to the cells of each pixel row it crosses, the signed area between
// it and the cell's right border; a prefix sum along the row gives the winding
// coverage. Coordinates are local: cell k of a row spans [k, k+1), row j spans
// [j, j+1). Edges must lie inside [0, w] x [0, h] (clipToBox); every index is
// then in [0, w + 1], the row's storage.
class Accumulator {
 public:
  Accumulator(int w, int h) : w_(w), h_(h), a_(static_cast<std::size_t>(h) * (w + 2), 0.0f) {}

  void ring(const Ring& r, double sign) {
    for (std::size_t k = 0, n = r.size(); k < n; ++k) draw(r[k], r[(k + 1) % n], sign);
  }

  void resolve(cv::Mat1f& alpha) const {
    for (int j = 0; j < h_; ++j) {
      const float* a = &a_[static_cast<std::size_t>(j) * (w_ + 2)];
      float* out = alpha.ptr<float>(j);
      double acc = 0;
      for (int k = 0; k < w_; ++k) {
        acc += a[k];
        out[k] = static_cast<float>(std::min(1.0, std::abs(acc)));
      }
    }
  }

 private:
  void draw(cv::Point2d p, cv::Point2d q, double dir) {
    if (p.y == q.y) return;
    if (p.y > q.y) {
      std::swap(p, q);
      dir = -dir;
    }
    const double w = w_;
    // x along the edge at height y, from the edge parameter (never an inf slope).
    auto xAt = [&](double y) {
      const double t = std::clamp((y - p.y) / (q.y - p.y), 0.0, 1.0);
      return std::clamp(p.x + t * (q.x - p.x), 0.0, w);
    };
    const int ystart = std::clamp(static_cast<int>(std::floor(p.y)), 0, h_);
    const int yend = std::clamp(static_cast<int>(std::ceil(q.y)), 0, h_);
    for (int y = ystart; y < yend; ++y) {
      const double ya = std::max<double>(y, p.y), yb = std::min<double>(y + 1, q.y);
      if (yb <= ya) continue;
      cell(&a_[static_cast<std::size_t>(y) * (w_ + 2)], xAt(ya), xAt(yb), (yb - ya) * dir);
    }
  }

  // One row: the edge goes from x to xnext (both in [0, w]) over a height d (signed).
  static void cell(float* row, double x, double xnext, double d) {
    const double xa = std::min(x, xnext), xb = std::max(x, xnext);
    const double xa_floor = std::floor(xa);
    const int xai = static_cast<int>(xa_floor);
    const double xb_ceil = std::ceil(xb);
    const int xbi = static_cast<int>(xb_ceil);
    if (xbi <= xai + 1) {
      const double xmf = 0.5 * (x + xnext) - xa_floor;
      row[xai] += static_cast<float>(d - d * xmf);
      row[xai + 1] += static_cast<float>(d * xmf);
      return;
    }
    const double s = 1.0 / (xb - xa);
    const double xaf = xa - xa_floor;
    const double a0 = 0.5 * s * (1.0 - xaf) * (1.0 - xaf);
    const double xbf = xb - xb_ceil + 1.0;
    const double am = 0.5 * s * xbf * xbf;
    row[xai] += static_cast<float>(d * a0);
    if (xbi == xai + 2) {
      row[xai + 1] += static_cast<float>(d * (1.0 - a0 - am));
    } else {
      const double a1 = s * (1.5 - xaf);
      row[xai + 1] += static_cast<float>(d * (a1 - a0));
      for (int xi = xai + 2; xi < xbi - 1; ++xi) row[xi] += static_cast<float>(d * s);
      const double a2 = a1 + (xbi - xai - 3) * s;
      row[xbi - 1] += static_cast<float>(d * (1.0 - a2 - am));
    }
    row[xbi] += static_cast<float>(d * am);
  }

  int w_, h_;
  std::vector<float> a_;
};

// Pixel index of coordinate c (pixel k covers [k - 0.5, k + 0.5)), clamped to
// [lo, hi] before the conversion so huge coordinates cannot overflow an int.
int pixelIndex(double c, int lo, int hi) {
  return static_cast<int>(std::clamp(std::floor(c + 0.5), static_cast<double>(lo), static_cast<double>(hi)));
}

}  // namespace

Coverage rasterizeCoverage(const std::vector<std::vector<cv::Point2d>>& rings, cv::Size size) {
  Coverage cov;
  double minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300;
  bool any = false;
  for (const auto& r : rings) {
    if (r.size() < 3) continue;
    for (const auto& p : r) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) return cov;
      minx = std::min(minx, p.x), maxx = std::max(maxx, p.x);
      miny = std::min(miny, p.y), maxy = std::max(maxy, p.y);
      any = true;
    }
  }
  if (!any) return cov;
  const int x_lo = pixelIndex(minx, 0, size.width);
  const int x_hi = pixelIndex(maxx, -1, size.width - 1);
  const int y_lo = pixelIndex(miny, 0, size.height);
  const int y_hi = pixelIndex(maxy, -1, size.height - 1);
  if (x_lo > x_hi || y_lo > y_hi) return cov;
  cov.roi = cv::Rect(x_lo, y_lo, x_hi - x_lo + 1, y_hi - y_lo + 1);
  cov.alpha.create(cov.roi.size());
  Accumulator acc(cov.roi.width, cov.roi.height);
  const double ox = 0.5 - x_lo, oy = 0.5 - y_lo;
  Ring local, clipped, tmp;
  for (std::size_t i = 0; i < rings.size(); ++i) {
    const Ring& r = rings[i];
    if (r.size() < 3) continue;
    local.clear();
    for (const cv::Point2d& p : r) local.emplace_back(p.x + ox, p.y + oy);
    clipToBox(local, cov.roi.width, cov.roi.height, clipped, tmp);
    // Outline counted +1, holes -1, whatever their orientation (the clipped
    // ring keeps the orientation; its area is bounded, so it cannot overflow).
    const double a = signedArea(clipped);
    if (!(a != 0)) continue;
    acc.ring(clipped, (i == 0 ? 1.0 : -1.0) * (a > 0 ? 1.0 : -1.0));
  }
  acc.resolve(cov.alpha);
  return cov;
}

void compositeCoverage(cv::Mat& img, const Coverage& cov, double gray, const cv::Mat& gain) {
  if (cov.empty() || img.empty()) return;
  CV_Assert(img.type() == CV_8UC1);
  const cv::Rect r = cov.roi & cv::Rect(0, 0, img.cols, img.rows);
  const float g = static_cast<float>(gray);
  for (int y = r.y; y < r.y + r.height; ++y) {
    unsigned char* p = img.ptr<unsigned char>(y);
    const float* a = cov.alpha.ptr<float>(y - cov.roi.y) - cov.roi.x;
    const float* k = gain.empty() ? nullptr : gain.ptr<float>(y);
    for (int x = r.x; x < r.x + r.width; ++x) {
      const float al = a[x];
      if (al <= 0.0f) continue;
      const float val = k ? g * k[x] : g;
      const float res = p[x] + al * (val - p[x]);
      p[x] = cv::saturate_cast<unsigned char>(res);
    }
  }
}

void compositeCoverage(cv::Mat& img, const Coverage& cov, const cv::Mat& values, const cv::Mat& gain) {
  if (cov.empty() || img.empty()) return;
  CV_Assert(img.type() == CV_8UC1 && values.type() == CV_8UC1 && values.size() == cov.roi.size());
  const cv::Rect r = cov.roi & cv::Rect(0, 0, img.cols, img.rows);
  for (int y = r.y; y < r.y + r.height; ++y) {
    unsigned char* p = img.ptr<unsigned char>(y);
    const float* a = cov.alpha.ptr<float>(y - cov.roi.y) - cov.roi.x;
    const unsigned char* t = values.ptr<unsigned char>(y - cov.roi.y) - cov.roi.x;
    const float* k = gain.empty() ? nullptr : gain.ptr<float>(y);
    for (int x = r.x; x < r.x + r.width; ++x) {
      const float al = a[x];
      if (al <= 0.0f) continue;
      const float val = k ? t[x] * k[x] : static_cast<float>(t[x]);
      p[x] = cv::saturate_cast<unsigned char>(p[x] + al * (val - p[x]));
    }
  }
}

}  // namespace gw
