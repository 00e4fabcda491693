#include "perception/floor_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace gw {

namespace {

constexpr int kTerms = 6;  ///< 1, x, y, x^2, xy, y^2

int stripWidth(cv::Size s, double fraction) {
  return std::clamp(static_cast<int>(std::lround(fraction * std::min(s.width, s.height))), 1,
                    std::max(1, std::min(s.width, s.height) / 2));
}

inline bool inStrip(int u, int v, cv::Size s, int w) {
  return u < w || v < w || u >= s.width - w || v >= s.height - w;
}

inline void terms(double x, double y, double* t) {
  t[0] = 1.0, t[1] = x, t[2] = y, t[3] = x * x, t[4] = x * y, t[5] = y * y;
}

/// Border samples (at most ~20000, evenly spread): normalised position and the 3 features + T.
struct Samples {
  std::vector<cv::Point2d> pos;
  std::vector<cv::Vec6f> val;
};

Samples borderSamples(const cv::Mat3f& lab, const cv::Mat1f& texture, const cv::Mat2f& chroma, int w) {
  Samples s;
  const cv::Size sz = lab.size();
  const long strip = 2L * w * (sz.width + sz.height);
  const int step = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(strip) / 20000.0)));
  const double sx = 2.0 / std::max(1, sz.width - 1), sy = 2.0 / std::max(1, sz.height - 1);
  for (int v = 0; v < sz.height; v += step)
    for (int u = 0; u < sz.width; u += step)
      if (inStrip(u, v, sz, w)) {
        const cv::Vec3f p = lab(v, u);
        const cv::Vec2f c = chroma.empty() ? cv::Vec2f(0, 0) : chroma(v, u);
        s.pos.emplace_back(u * sx - 1.0, v * sy - 1.0);
        s.val.emplace_back(p[0], p[1], p[2], texture(v, u), c[0], c[1]);
      }
  return s;
}

cv::Mat1d fitChannel(const Samples& s, int c, const std::vector<char>& keep) {
  cv::Mat1d ata = cv::Mat1d::zeros(kTerms, kTerms), atb = cv::Mat1d::zeros(kTerms, 1);
  double t[kTerms];
  for (std::size_t i = 0; i < s.pos.size(); ++i) {
    if (!keep[i]) continue;
    terms(s.pos[i].x, s.pos[i].y, t);
    for (int a = 0; a < kTerms; ++a) {
      atb(a) += t[a] * s.val[i][c];
      for (int b = 0; b < kTerms; ++b) ata(a, b) += t[a] * t[b];
    }
  }
  cv::Mat1d coef;
  cv::solve(ata, atb, coef, cv::DECOMP_SVD);
  return coef;
}

double evalAt(const cv::Mat1d& coef, cv::Point2d p) {
  double t[kTerms];
  terms(p.x, p.y, t);
  double v = 0;
  for (int a = 0; a < kTerms; ++a) v += coef(a) * t[a];
  return v;
}

/// Median and 1.4826 MAD of `x` (reordered).
std::pair<double, double> medianAndSigma(std::vector<double> x) {
  if (x.empty()) return {0.0, 0.0};
  const auto mid = x.begin() + static_cast<long>(x.size() / 2);
  std::nth_element(x.begin(), mid, x.end());
  const double med = *mid;
  for (double& e : x) e = std::abs(e - med);
  std::nth_element(x.begin(), mid, x.end());
  return {med, 1.4826 * *mid};
}

/// The sigma of a Gaussian with the same 99th percentile of |x| as `x` (reordered): the floor's
/// window chroma has blotches, a heavy tail its MAD does not see.
double tailSigma(std::vector<double> x) {
  if (x.empty()) return 0.0;
  for (double& e : x) e = std::abs(e);
  const auto q = x.begin() + static_cast<long>(0.99 * static_cast<double>(x.size() - 1));
  std::nth_element(x.begin(), q, x.end());
  return *q / 2.576;
}

/// Step 2: the three colour surfaces (robust refit once) and the texture statistics.
std::vector<cv::Mat1d> fitSurfaces(const Samples& s, const FloorModelParams& p, FloorModel& m) {
  std::vector<char> keep(s.pos.size(), 1);
  std::vector<cv::Mat1d> coef(3);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::vector<double>> res(3);
    for (int c = 0; c < 3; ++c) {
      coef[static_cast<std::size_t>(c)] = fitChannel(s, c, keep);
      for (std::size_t i = 0; i < s.pos.size(); ++i)
        res[static_cast<std::size_t>(c)].push_back(s.val[i][c] -
                                                   evalAt(coef[static_cast<std::size_t>(c)], s.pos[i]));
      m.sigma[c] = std::max(p.min_sigma, medianAndSigma(res[static_cast<std::size_t>(c)]).second);
    }
    for (std::size_t i = 0; i < s.pos.size(); ++i) {
      bool ok = true;
      for (int c = 0; c < 3; ++c)
        ok = ok && std::abs(res[static_cast<std::size_t>(c)][i]) <= 3.0 * m.sigma[c];
      keep[i] = ok;
    }
  }
  std::vector<double> tex;
  std::vector<std::vector<double>> mean_res(2);
  for (std::size_t i = 0; i < s.pos.size(); ++i)
    if (keep[i]) {
      tex.push_back(s.val[i][3]);
      for (int c = 1; c < 3 && p.chroma_radius_px > 0; ++c)
        mean_res[static_cast<std::size_t>(c - 1)].push_back(
            s.val[i][c + 3] - evalAt(coef[static_cast<std::size_t>(c)], s.pos[i]));
    }
  if (p.chroma_radius_px > 0) {
    // The window mean's quantisation floor shrinks with the window's side (sqrt of its pixel count).
    const double window_floor = p.min_sigma / (2.0 * p.chroma_radius_px + 1.0);
    for (int c = 0; c < 2; ++c)
      m.chroma_sigma[c] = std::max(window_floor, tailSigma(mean_res[static_cast<std::size_t>(c)]));
  }
  const auto [t_med, t_sigma] = medianAndSigma(tex);
  m.texture_median = t_med;
  m.texture_sigma = std::max(0.05, t_sigma);
  return coef;
}

/// Step 1: the smoothed L*a*b* image (gray: L* only) and the texture T of the unsmoothed L*.
/// OpenCV fills its L*a*b* conversion tables on the first conversion without a lock: two
/// threads converting at once both fill them and one copy leaks. A function-local static
/// is initialised once, the other threads waiting, so the first conversion runs alone.
void labTablesReady() {
  static const bool ready = [] {
    cv::Mat3f one(1, 1, cv::Vec3f(0.5f, 0.5f, 0.5f)), lab;  // the floor model's float conversion
    cv::cvtColor(one, lab, cv::COLOR_BGR2Lab);
    return true;
  }();
  (void)ready;
}

void features(const cv::Mat& image, const FloorModelParams& p, FloorModel& m, cv::Mat1f& texture,
              cv::Mat2f& chroma) {
  cv::Mat src = image;
  if (src.channels() == 4) {
    cv::cvtColor(src, src, cv::COLOR_BGRA2BGR);
  } else if (src.channels() != 1 && src.channels() != 3) {
    cv::Mat first;
    cv::extractChannel(src, first, 0);
    src = first;
  }
  if (src.depth() != CV_8U) cv::normalize(src, src, 0, 255, cv::NORM_MINMAX, CV_8U);
  m.colour = src.channels() == 3;
  cv::Mat f;
  src.convertTo(f, CV_32F, 1.0 / 255.0);
  cv::Mat3f lab;
  if (m.colour) {
    labTablesReady();
    cv::cvtColor(f, f, cv::COLOR_BGR2Lab);  // in place: one full-size float image fewer
    lab = f;
  } else {
    cv::Mat z = cv::Mat::zeros(f.size(), CV_32F), l = f * 100.0;
    cv::merge(std::vector<cv::Mat>{l, z, z}, lab);
  }
  cv::Mat1f l_raw, mean, mean_sq;
  cv::extractChannel(lab, l_raw, 0);
  const int k = 2 * std::max(1, p.texture_radius_px) + 1;
  cv::boxFilter(l_raw, mean, CV_32F, cv::Size(k, k));
  cv::sqrBoxFilter(l_raw, mean_sq, CV_32F, cv::Size(k, k));
  texture.create(lab.size());  // T = sqrt(max(<L^2> - <L>^2, 0)), one pass, no temporaries
  for (int v = 0; v < lab.rows; ++v) {
    const float *mu = mean[v], *m2 = mean_sq[v];
    float* t = texture[v];
    for (int u = 0; u < lab.cols; ++u) t[u] = std::sqrt(std::max(m2[u] - mu[u] * mu[u], 0.0f));
  }
  if (p.chroma_radius_px > 0) {  // else `chroma` stays empty: no window term
    cv::Mat2f ab(lab.size());
    cv::mixChannels(std::vector<cv::Mat>{lab}, std::vector<cv::Mat>{ab}, std::vector<int>{1, 0, 2, 1});
    const int kc = 2 * p.chroma_radius_px + 1;
    cv::boxFilter(ab, chroma, CV_32F, cv::Size(kc, kc));
  }
  if (p.smoothing_sigma_px > 0)
    cv::GaussianBlur(lab, m.lab, cv::Size(), p.smoothing_sigma_px);
  else
    m.lab = lab;
}

/// Steps 3-4 on every pixel.
void layers(const std::vector<cv::Mat1d>& coef, const cv::Mat1f& texture, const cv::Mat2f& chroma,
            const FloorModelParams& p, double t_obj, FloorModel& m) {
  const cv::Size sz = m.lab.size();
  m.floor_lab.create(sz);
  m.distance.create(sz);
  m.shadow.create(sz);
  const double sx = 2.0 / std::max(1, sz.width - 1), sy = 2.0 / std::max(1, sz.height - 1);
  const double il = 1.0 / m.sigma[0], ia = 1.0 / m.sigma[1], ib = 1.0 / m.sigma[2];
  const double it = p.texture_weight / m.texture_sigma;
  const bool window = !chroma.empty();
  const double iwa = window ? 1.0 / m.chroma_sigma[0] : 0.0, iwb = window ? 1.0 / m.chroma_sigma[1] : 0.0;
  for (int v = 0; v < sz.height; ++v) {
    const double y = v * sy - 1.0;
    // f_c(x, y) = a_c + x (b_c + c3 x) along the row (the quadratic of step 2 at this y).
    double a[3], b[3], c[3];
    for (int k = 0; k < 3; ++k) {
      const cv::Mat1d& q = coef[static_cast<std::size_t>(k)];
      a[k] = q(0) + q(2) * y + q(5) * y * y, b[k] = q(1) + q(4) * y, c[k] = q(3);
    }
    cv::Vec3f* floor_row = m.floor_lab[v];
    const cv::Vec3f* lab_row = m.lab[v];
    const float* tex_row = texture[v];
    float* d_row = m.distance[v];
    unsigned char* s_row = m.shadow[v];
    for (int u = 0; u < sz.width; ++u) {
      const double x = u * sx - 1.0;
      const cv::Vec3f f(static_cast<float>(a[0] + x * (b[0] + c[0] * x)),
                        static_cast<float>(a[1] + x * (b[1] + c[1] * x)),
                        static_cast<float>(a[2] + x * (b[2] + c[2] * x)));
      floor_row[u] = f;
      const cv::Vec3f xl = lab_row[u];
      const double dark_limit = p.shadow_min_ratio * f[0];
      const double zl = xl[0] > f[0]         ? (xl[0] - f[0]) * il
                        : xl[0] < dark_limit ? (dark_limit - xl[0]) * il
                                             : 0.0;
      const double za = (xl[1] - f[1]) * ia, zb = (xl[2] - f[2]) * ib;
      double dc = m.colour ? std::sqrt(za * za + zb * zb) : 0.0;
      if (m.colour && window) {
        const cv::Vec2f cw = chroma(v, u);
        dc = std::max(dc, std::hypot((cw[0] - f[1]) * iwa, (cw[1] - f[2]) * iwb));
      }
      const double zt = std::max(
          0.0, std::abs(tex_row[u] - m.texture_median) * it - p.texture_tolerance * p.texture_weight);
      d_row[u] = static_cast<float>(std::sqrt(zl * zl + dc * dc + zt * zt));
      const bool shadow = xl[0] < f[0] - 3.0 * m.sigma[0] && xl[0] >= dark_limit && dc < t_obj;
      s_row[u] = shadow ? 255 : 0;
    }
  }
}

}  // namespace

FloorModel fitFloorModel(const cv::Mat& image, const FloorModelParams& p, double t_obj) {
  FloorModel m;
  if (image.empty()) return m;
  cv::Mat1f texture;
  cv::Mat2f chroma;
  features(image, p, m, texture, chroma);
  m.strip_px = stripWidth(m.lab.size(), p.border_fraction);
  const Samples s = borderSamples(m.lab, texture, chroma, m.strip_px);
  const std::vector<cv::Mat1d> coef = fitSurfaces(s, p, m);
  layers(coef, texture, chroma, p, t_obj, m);
  char buf[200];
  std::snprintf(buf, sizeof buf, "floor L* %.1f +- %.2f, texture %.2f +- %.2f, shadows >= %.2f of the floor",
                coef[0](0), m.sigma[0], m.texture_median, m.texture_sigma, p.shadow_min_ratio);
  m.message = buf;
  return m;
}

}  // namespace gw
