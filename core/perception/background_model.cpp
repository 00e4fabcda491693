#include "perception/background_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "perception/background_mask.hpp"
#include "perception/second_colour.hpp"

namespace gw {

namespace {

/// Border-strip samples: normalised position (x, y in [-1, 1]) and the 3 channel values.
struct Samples {
  std::vector<cv::Point2d> pos;
  std::vector<cv::Vec3f> val;
};

int stripWidth(cv::Size s, double fraction) {
  return std::clamp(static_cast<int>(std::lround(fraction * std::min(s.width, s.height))), 1,
                    std::max(1, std::min(s.width, s.height) / 2));
}

inline bool inStrip(int u, int v, cv::Size s, int w) {
  return u < w || v < w || u >= s.width - w || v >= s.height - w;
}

inline cv::Point2d normPos(int u, int v, cv::Size s) {
  return {2.0 * u / std::max(1, s.width - 1) - 1.0, 2.0 * v / std::max(1, s.height - 1) - 1.0};
}

Samples borderSamples(const cv::Mat3f& img, int w) {
  Samples s;
  const cv::Size sz = img.size();
  const long strip = 2L * w * (sz.width + sz.height);
  const int step = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(strip) / 20000.0)));
  for (int v = 0; v < sz.height; v += step)
    for (int u = 0; u < sz.width; u += step)
      if (inStrip(u, v, sz, w)) {
        s.pos.push_back(normPos(u, v, sz));
        s.val.push_back(img(v, u));
      }
  return s;
}

int termCount(BackgroundSurface s) {
  return s == BackgroundSurface::Constant ? 1 : s == BackgroundSurface::Plane ? 3 : 6;
}

inline void terms(cv::Point2d p, int n, double* t) {
  const double all[6] = {1.0, p.x, p.y, p.x * p.x, p.x * p.y, p.y * p.y};
  std::copy(all, all + n, t);
}

/// Least-squares surface of channel c over the samples with keep[i].
cv::Mat1d fitChannel(const Samples& s, int c, int n, const std::vector<char>& keep) {
  cv::Mat1d ata = cv::Mat1d::zeros(n, n), atb = cv::Mat1d::zeros(n, 1);
  double t[6];
  for (std::size_t i = 0; i < s.pos.size(); ++i) {
    if (!keep[i]) continue;
    terms(s.pos[i], n, t);
    for (int a = 0; a < n; ++a) {
      atb(a) += t[a] * s.val[i][c];
      for (int b = 0; b < n; ++b) ata(a, b) += t[a] * t[b];
    }
  }
  cv::Mat1d coef;
  cv::solve(ata, atb, coef, cv::DECOMP_SVD);
  return coef;
}

double evalSurface(const cv::Mat1d& coef, cv::Point2d p) {
  double t[6];
  terms(p, coef.rows, t);
  double v = 0;
  for (int a = 0; a < coef.rows; ++a) v += coef(a) * t[a];
  return v;
}

double robustSigma(std::vector<double>& r, double floor) {
  if (r.empty()) return floor;
  for (double& x : r) x = std::abs(x);
  std::nth_element(r.begin(), r.begin() + static_cast<long>(r.size() / 2), r.end());
  return std::max(floor, 1.4826 * r[r.size() / 2]);
}

/// Fits the three channels (robust refit once), sets sigma; returns the coefficients.
std::vector<cv::Mat1d> fitModel(const Samples& s, const BorderModelParams& p, cv::Vec3d& sigma) {
  const int n = termCount(p.surface);
  std::vector<char> keep(s.pos.size(), 1);
  std::vector<cv::Mat1d> coef(3);
  for (int pass = 0; pass < 2; ++pass) {
    for (int c = 0; c < 3; ++c) coef[static_cast<std::size_t>(c)] = fitChannel(s, c, n, keep);
    std::vector<std::vector<double>> res(3);
    for (std::size_t i = 0; i < s.pos.size(); ++i)
      for (int c = 0; c < 3; ++c)
        res[static_cast<std::size_t>(c)].push_back(s.val[i][c] -
                                                   evalSurface(coef[static_cast<std::size_t>(c)], s.pos[i]));
    for (int c = 0; c < 3; ++c) {
      std::vector<double> r = res[static_cast<std::size_t>(c)];
      sigma[c] = robustSigma(r, p.min_sigma);
    }
    for (std::size_t i = 0; i < s.pos.size(); ++i) {
      bool ok = true;
      for (int c = 0; c < 3; ++c) ok = ok && std::abs(res[static_cast<std::size_t>(c)][i]) <= 3.0 * sigma[c];
      keep[i] = ok;
    }
  }
  return coef;
}

/// Smoothed L*a*b* (colour) or L (gray, a = b = 0) image, float.
cv::Mat3f channels(const cv::Mat& image, const BorderModelParams& p, bool& colour) {
  cv::Mat src = image;
  if (src.channels() == 4) {
    cv::cvtColor(src, src, cv::COLOR_BGRA2BGR);
  } else if (src.channels() != 1 && src.channels() != 3) {  // e.g. gray + alpha: the first channel
    cv::Mat first;
    cv::extractChannel(src, first, 0);
    src = first;
  }
  if (src.depth() != CV_8U) cv::normalize(src, src, 0, 255, cv::NORM_MINMAX, CV_8U);
  colour = src.channels() == 3 && p.use_colour;
  if (src.channels() == 3 && !colour) cv::cvtColor(src, src, cv::COLOR_BGR2GRAY);
  if (p.blur_sigma_px > 0) {  // into a new buffer: src may still be the caller's image
    cv::Mat blurred;
    cv::GaussianBlur(src, blurred, cv::Size(), p.blur_sigma_px);
    src = blurred;
  }
  cv::Mat f;
  src.convertTo(f, CV_32F, 1.0 / 255.0);
  cv::Mat3f out;
  if (colour) {
    cv::cvtColor(f, out, cv::COLOR_BGR2Lab);
  } else {
    cv::Mat z = cv::Mat::zeros(f.size(), CV_32F), l = f * 100.0;
    cv::merge(std::vector<cv::Mat>{l, z, z}, out);
  }
  return out;
}

}  // namespace

namespace {

/// Residuals r = image - model (per channel), and the model itself. On row v
/// the surface is a quadratic in x: c0 + c1 x + c3 x^2 with c0, c1 from v.
void residuals(const cv::Mat3f& img, const std::vector<cv::Mat1d>& coef, cv::Mat3f& res, cv::Mat3f& model) {
  res.create(img.size());
  model.create(img.size());
  const cv::Size sz = img.size();
  const double dx = 2.0 / std::max(1, sz.width - 1);
  for (int v = 0; v < sz.height; ++v) {
    const double y = normPos(0, v, sz).y;
    double k0[3], k1[3], k2[3];
    for (int c = 0; c < 3; ++c) {
      const cv::Mat1d& q = coef[static_cast<std::size_t>(c)];
      auto at = [&](int i) { return i < q.rows ? q(i) : 0.0; };
      k0[c] = at(0) + at(2) * y + at(5) * y * y;
      k1[c] = at(1) + at(4) * y;
      k2[c] = at(3);
    }
    const cv::Vec3f* in = img[v];
    cv::Vec3f *out = res[v], *bg = model[v];
    for (int u = 0; u < sz.width; ++u) {
      const double x = -1.0 + u * dx;
      for (int c = 0; c < 3; ++c) {
        bg[u][c] = static_cast<float>(k0[c] + x * (k1[c] + x * k2[c]));
        out[u][c] = in[u][c] - bg[u][c];
      }
    }
  }
}

cv::Mat1f distanceImage(const cv::Mat3f& res, cv::Vec3d sigma, double sign, bool colour) {
  cv::Mat1f d(res.size());
  const float il = static_cast<float>(sign / sigma[0]), ia = static_cast<float>(1.0 / sigma[1]),
              ib = static_cast<float>(1.0 / sigma[2]);
  for (int v = 0; v < res.rows; ++v) {
    const cv::Vec3f* p = res[v];
    float* o = d[v];
    for (int u = 0; u < res.cols; ++u) {
      const float l = std::max(0.0f, p[u][0] * il);
      const float a = colour ? p[u][1] * ia : 0.0f, b = colour ? p[u][2] * ib : 0.0f;
      o[u] = std::sqrt(l * l + a * a + b * b);
    }
  }
  return d;
}

/// Quantile q of D over the border strip's background pixels: those within
/// kBackgroundMaxSigma of the model (beyond is an object cut by the border,
/// which must not raise the threshold above the object inside).
constexpr float kBackgroundMaxSigma = 6.0f;
/// A region of the other polarity within this of the object is "beside" it (both_polarities).
constexpr int kBesideGapPx = 5;
double borderQuantile(const cv::Mat1f& d, int w, double q) {
  std::vector<float> vals;
  for (int v = 0; v < d.rows; ++v)
    for (int u = 0; u < d.cols; ++u)
      if (inStrip(u, v, d.size(), w) && d(v, u) <= kBackgroundMaxSigma) vals.push_back(d(v, u));
  if (vals.empty()) return 0;
  const auto k = static_cast<long>(std::clamp(q, 0.0, 1.0) * static_cast<double>(vals.size() - 1));
  std::nth_element(vals.begin(), vals.begin() + k, vals.end());
  return vals[static_cast<std::size_t>(k)];
}

}  // namespace

double borderObjectFraction(const cv::Mat1b& mask, int w) {
  if (mask.empty()) return 0.0;
  const int W = mask.cols, H = mask.rows;
  w = std::clamp(w, 1, std::max(1, std::min(W, H) / 2));
  const cv::Rect strips[4] = {{0, 0, W, w}, {0, H - w, W, w}, {0, w, w, H - 2 * w}, {W - w, w, w, H - 2 * w}};
  long n = 0, hit = 0;
  for (const cv::Rect& r : strips)
    if (r.area() > 0) n += r.area(), hit += cv::countNonZero(mask(r));
  return n > 0 ? static_cast<double>(hit) / static_cast<double>(n) : 0.0;
}

namespace {

/// Steps 4-6 for one polarity.
PolarityCandidate makeCandidate(const cv::Mat3f& res, const BorderModelResult& r, int strip_px,
                                const BorderModelParams& p, ObjectPolarity q) {
  PolarityCandidate c;
  c.polarity = q;
  c.distance = distanceImage(res, r.sigma, q == ObjectPolarity::BrightObject ? 1.0 : -1.0, r.colour);
  c.border_quantile_sigma = borderQuantile(c.distance, strip_px, p.border_quantile);
  c.threshold_sigma = std::max(p.min_threshold_sigma, p.threshold_factor * c.border_quantile_sigma);
  c.mask = c.distance > c.threshold_sigma;
  morphClean(c.mask, p.morph_radius_px);
  dropSmallCores(c.mask, c.distance, p.min_core_area_px2);
  return c;
}

/// The polarity kept and, with both_polarities, what the other one added.
struct PolarityChoice {
  PolarityCandidate best;
  OtherPolarityMerge merge;
  cv::Mat1f other_distance;  ///< of the other polarity, when regions of it were merged
  double other_t_sigma = 0;
};

PolarityChoice choosePolarity(const cv::Mat& image, const cv::Mat3f& res, const BorderModelResult& r,
                              int strip_px, const BorderModelParams& p) {
  PolarityChoice c;
  PolarityCandidate bright = makeCandidate(res, r, strip_px, p, ObjectPolarity::BrightObject),
                    dark = makeCandidate(res, r, strip_px, p, ObjectPolarity::DarkObject);
  cv::Mat smooth;  // the score's gradient is taken on the smoothed image (texture off)
  if (p.blur_sigma_px > 0)
    cv::GaussianBlur(image, smooth, cv::Size(), p.blur_sigma_px);
  else
    smooth = image;
  const cv::Mat1f grad = gradientMagnitude(smooth);
  bright.score = objectScore(bright.mask, grad);
  dark.score = objectScore(dark.mask, grad);
  const bool bright_kept = bright.score >= dark.score;
  c.best = bright_kept ? std::move(bright) : std::move(dark);
  const PolarityCandidate& other = bright_kept ? dark : bright;
  if (!p.both_polarities) return c;
  cv::Mat1f drop;  // beside a bright object: how far below the floor, L* units
  if (bright_kept) {
    cv::extractChannel(res, drop, 0);
    drop = cv::max(-drop, 0.0f);
  }
  c.merge = mergeOtherPolarity(c.best.mask, other.mask, other.distance, other.threshold_sigma, drop,
                               kBesideGapPx, std::max(1.0, p.min_core_area_px2));
  if (c.merge.regions > 0) c.other_distance = other.distance;
  c.other_t_sigma = other.threshold_sigma;
  return c;
}

/// Step 7 (GrabCut) or the edges at half contrast; merged regions on their own distance.
void refineEdges(const cv::Mat& image, const BorderModelParams& p, const PolarityChoice& c,
                 BorderModelResult& r) {
  const int ring_px = std::max(2, p.morph_radius_px * 2);
  if (p.grabcut) {
    const cv::Rect roi = grabCutRegion(r.mask, ring_px);
    if (image.channels() != 3)
      r.grabcut_skipped = "GrabCut skipped: not a colour image";
    else if (p.grabcut_max_roi_px2 > 0 && roi.area() > p.grabcut_max_roi_px2)
      r.grabcut_skipped = "GrabCut skipped: its region " + std::to_string(roi.width) + " x " +
                          std::to_string(roi.height) + " px exceeds " +
                          std::to_string(static_cast<long>(p.grabcut_max_roi_px2)) + " px2";
    else
      r.grabcut_applied = grabCutRefine(image, r.mask, p.grabcut_iterations, ring_px);
  }
  const bool merged = c.merge.regions > 0;
  if (!r.grabcut_applied && p.blur_sigma_px > 0) {  // GrabCut places the edges itself
    const int reach = static_cast<int>(std::ceil(3 * p.blur_sigma_px));
    if (merged) {  // each polarity's part on its own distance and contrast
      cv::Mat1b kept = r.mask & ~c.merge.merged, added = r.mask & c.merge.merged;
      placeEdgesAtHalfContrast(kept, r.distance, reach);
      placeEdgesAtHalfContrast(added, c.other_distance, reach);
      r.mask = kept | added;
    } else {
      placeEdgesAtHalfContrast(r.mask, r.distance, reach);
    }
    morphClean(r.mask, p.morph_radius_px);
  }
  if (merged) {  // the distance image: each part's own polarity
    const cv::Mat1f larger = cv::max(r.distance, c.other_distance);
    larger.copyTo(r.distance, c.merge.merged);
  }
}

}  // namespace

namespace {

/// Steps 1-2 and the residuals: what every polarity shares.
struct BackgroundFit {
  BorderModelResult base;  ///< colour, sigma, background set
  cv::Mat3f res;
  int strip_px = 0;
};

BackgroundFit fitBackground(const cv::Mat& image, const BorderModelParams& p) {
  BackgroundFit f;
  const cv::Mat3f lab = channels(image, p, f.base.colour);
  f.strip_px = stripWidth(lab.size(), p.border_fraction);
  const Samples s = borderSamples(lab, f.strip_px);
  const std::vector<cv::Mat1d> coef = fitModel(s, p, f.base.sigma);
  residuals(lab, coef, f.res, f.base.background);
  return f;
}

/// The result of polarity choice `c` (step 7 / edges, message).
BorderModelResult finish(const cv::Mat& image, const BorderModelParams& p, ObjectPolarity pol,
                         const PolarityChoice& c, BorderModelResult r) {
  r.polarity = c.best.polarity;
  r.polarity_score = c.best.score;
  r.distance = c.best.distance;
  r.mask = c.best.mask;
  r.threshold_sigma = c.best.threshold_sigma;
  r.border_quantile_sigma = c.best.border_quantile_sigma;
  r.other_polarity_regions = c.merge.regions;
  refineEdges(image, p, c, r);
  char buf[240];
  std::snprintf(buf, sizeof buf, "border model (%s, %s): %s%s, t = %.2f sigma (border q%.3g = %.2f)%s",
                toString(p.surface).c_str(), r.colour ? "L*a*b*" : "gray", toString(r.polarity).c_str(),
                pol == ObjectPolarity::Auto ? " (from the border model)" : "", r.threshold_sigma,
                p.border_quantile, r.border_quantile_sigma, r.grabcut_applied ? ", GrabCut refined" : "");
  r.message = buf;
  if (!r.grabcut_skipped.empty()) r.message += ", " + r.grabcut_skipped;
  if (c.merge.regions > 0) {
    std::snprintf(buf, sizeof buf,
                  "; + %d region(s) of the other polarity beside it, %ld px (a second colour: distance "
                  "median %.1f t, spread %.2f)",
                  c.merge.regions, c.merge.area_px,
                  c.merge.distances.median / std::max(1e-9, c.other_t_sigma), c.merge.distances.spread);
    r.message += buf;
  }
  return r;
}

}  // namespace

BorderModelResult segmentByBorderModel(const cv::Mat& image, const BorderModelParams& p, ObjectPolarity pol) {
  if (image.empty()) return {};
  BackgroundFit f = fitBackground(image, p);
  PolarityChoice c;
  if (pol != ObjectPolarity::Auto)
    c.best = makeCandidate(f.res, f.base, f.strip_px, p, pol);
  else
    c = choosePolarity(image, f.res, f.base, f.strip_px, p);
  return finish(image, p, pol, c, std::move(f.base));
}

std::array<BorderModelResult, 2> segmentByBorderModelBothPolarities(const cv::Mat& image,
                                                                    const BorderModelParams& p) {
  if (image.empty()) return {};
  const BackgroundFit f = fitBackground(image, p);
  std::array<BorderModelResult, 2> out;
  const ObjectPolarity pols[2] = {ObjectPolarity::BrightObject, ObjectPolarity::DarkObject};
  for (int i = 0; i < 2; ++i) {
    PolarityChoice c;
    c.best = makeCandidate(f.res, f.base, f.strip_px, p, pols[i]);
    out[static_cast<std::size_t>(i)] = finish(image, p, pols[i], c, f.base);
  }
  return out;
}

}  // namespace gw
