#include "simulation/polygon_raster.hpp"

#include <algorithm>
#include <cmath>

namespace gw {

namespace {

// Exact signed-area accumulation (the "font-rs" method, R. Levien 2016): every
// edge adds, to the cells of each pixel row it crosses, the signed area between
// it and the cell's right border; a prefix sum along the row gives the winding
// coverage. Coordinates are local: cell k of a row spans [k, k+1), row j spans [j, j+1).
class Accumulator {
 public:
  Accumulator(int w, int h) : w_(w), h_(h), a_(static_cast<std::size_t>(h) * (w + 2), 0.0f) {}

  void line(double x0, double y0, double x1, double y1, double sign) {
    // Split at the left/right borders; parts outside are moved onto the border
    // (a crossing left of the image still counts for every visible pixel).
    const double xs[2] = {0.0, static_cast<double>(w_)};
    for (double b : xs) {
      if ((x0 < b && x1 > b) || (x0 > b && x1 < b)) {
        const double t = (b - x0) / (x1 - x0);
        const double yb = y0 + t * (y1 - y0);
        line(x0, y0, b, yb, sign);
        line(b, yb, x1, y1, sign);
        return;
      }
    }
    x0 = std::clamp(x0, 0.0, static_cast<double>(w_));
    x1 = std::clamp(x1, 0.0, static_cast<double>(w_));
    draw(x0, y0, x1, y1, sign);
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
  void draw(double px0, double py0, double px1, double py1, double sign) {
    if (std::abs(py0 - py1) <= 1e-12) return;
    double dir = sign;
    if (py0 > py1) {
      std::swap(px0, px1);
      std::swap(py0, py1);
      dir = -dir;
    }
    if (py1 <= 0 || py0 >= h_) return;
    const double dxdy = (px1 - px0) / (py1 - py0);
    double x = px0;
    if (py0 < 0) x -= py0 * dxdy;
    const int ystart = std::max(0, static_cast<int>(std::floor(py0)));
    const int yend = std::min(h_, static_cast<int>(std::ceil(py1)));
    for (int y = ystart; y < yend; ++y) {
      float* row = &a_[static_cast<std::size_t>(y) * (w_ + 2)];
      const double dy = std::min<double>(y + 1, py1) - std::max<double>(y, py0);
      const double xnext = x + dxdy * dy;
      const double d = dy * dir;
      const double xa = std::min(x, xnext), xb = std::max(x, xnext);
      const double xa_floor = std::floor(xa);
      const int xai = static_cast<int>(xa_floor);
      const double xb_ceil = std::ceil(xb);
      const int xbi = static_cast<int>(xb_ceil);
      if (xbi <= xai + 1) {
        const double xmf = 0.5 * (x + xnext) - xa_floor;
        row[xai] += static_cast<float>(d - d * xmf);
        row[xai + 1] += static_cast<float>(d * xmf);
      } else {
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
      x = xnext;
    }
  }

  int w_, h_;
  std::vector<float> a_;
};

double ringArea(const std::vector<cv::Point2d>& r) {
  double a = 0;
  for (std::size_t i = 0, n = r.size(); i < n; ++i) {
    const cv::Point2d& p = r[i];
    const cv::Point2d& q = r[(i + 1) % n];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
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
  const int x_lo = std::max(0, static_cast<int>(std::floor(minx + 0.5)));
  const int x_hi = std::min(size.width - 1, static_cast<int>(std::floor(maxx + 0.5)));
  const int y_lo = std::max(0, static_cast<int>(std::floor(miny + 0.5)));
  const int y_hi = std::min(size.height - 1, static_cast<int>(std::floor(maxy + 0.5)));
  if (x_lo > x_hi || y_lo > y_hi) return cov;
  cov.roi = cv::Rect(x_lo, y_lo, x_hi - x_lo + 1, y_hi - y_lo + 1);
  cov.alpha.create(cov.roi.size());
  Accumulator acc(cov.roi.width, cov.roi.height);
  const double ox = 0.5 - x_lo, oy = 0.5 - y_lo;
  for (std::size_t i = 0; i < rings.size(); ++i) {
    const auto& r = rings[i];
    if (r.size() < 3) continue;
    // Outline counted +1, holes -1, whatever their orientation.
    const double a = ringArea(r);
    if (a == 0) continue;
    const double sign = (i == 0 ? 1.0 : -1.0) * (a > 0 ? 1.0 : -1.0);
    for (std::size_t k = 0, n = r.size(); k < n; ++k) {
      const cv::Point2d& p = r[k];
      const cv::Point2d& q = r[(k + 1) % n];
      acc.line(p.x + ox, p.y + oy, q.x + ox, q.y + oy, sign);
    }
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
