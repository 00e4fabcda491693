#include "evaluation/composite_scene.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace gw {

namespace {

cv::Mat disc(int r) { return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)); }

/// Low frequencies of `f` over the `valid` pixels only (normalised convolution, sigma 40 px).
cv::Mat3f lowPass(const cv::Mat3f& f, const cv::Mat1b& valid) {
  cv::Mat1f v;
  valid.convertTo(v, CV_32F, 1.0 / 255);
  cv::Mat3f v3, num, den;
  cv::merge(std::vector<cv::Mat>{v, v, v}, v3);
  cv::GaussianBlur(f.mul(v3), num, cv::Size(), 40);
  cv::GaussianBlur(v3, den, cv::Size(), 40);
  return num / (den + cv::Scalar::all(1e-6));
}

/// The scaled, turned silhouette as a mask of `size`, centred at `c`.
cv::Mat1b placeSilhouette(const cv::Mat1b& silhouette, cv::Size size, cv::Point2d c, double side_px,
                          double angle_deg) {
  cv::Mat1b s = silhouette(cv::boundingRect(silhouette)).clone();
  const double k = side_px / std::max(s.cols, s.rows);
  cv::resize(s, s, cv::Size(), k, k, cv::INTER_LINEAR);
  s = s > 127;
  cv::Mat A = cv::getRotationMatrix2D(cv::Point2f(s.cols * 0.5f, s.rows * 0.5f), angle_deg, 1.0);
  A.at<double>(0, 2) += c.x - s.cols * 0.5;
  A.at<double>(1, 2) += c.y - s.rows * 0.5;
  cv::Mat1b out;
  cv::warpAffine(s, out, A, size, cv::INTER_NEAREST);
  return out;
}

cv::Vec3f randomColour(CompositePaint p, cv::RNG& rng) {
  cv::Mat3b hsv(1, 1);
  const auto h = static_cast<uchar>(rng.uniform(0, 180));
  if (p == CompositePaint::Light)
    hsv(0) = {h, static_cast<uchar>(rng.uniform(0, 25)), static_cast<uchar>(rng.uniform(200, 256))};
  else if (p == CompositePaint::Dark)
    hsv(0) = {h, static_cast<uchar>(rng.uniform(0, 256)), static_cast<uchar>(rng.uniform(20, 80))};
  else
    hsv(0) = {h, static_cast<uchar>(rng.uniform(0, 256)), static_cast<uchar>(rng.uniform(60, 256))};
  cv::Mat3b bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return cv::Vec3f(bgr(0)[0], bgr(0)[1], bgr(0)[2]);
}

}  // namespace

cv::Mat3b floorWithoutObject(const cv::Mat3b& rgb, const cv::Mat1b& mask) {
  cv::Mat1b hidden;
  cv::dilate(mask > 127, hidden, disc(75));
  cv::Mat3f f;
  rgb.convertTo(f, CV_32F);
  const cv::Mat3f low = lowPass(f, ~hidden);
  cv::Mat3b out = rgb.clone();
  cv::Mat1b todo = hidden.clone();
  for (const int d : {400, 300, 600})
    for (const cv::Point o : {cv::Point(d, 0), cv::Point(-d, 0), cv::Point(0, d), cv::Point(0, -d),
                              cv::Point(d, d), cv::Point(-d, -d), cv::Point(d, -d), cv::Point(-d, d)})
      for (int v = 0; v < rgb.rows; ++v)
        for (int u = 0; u < rgb.cols; ++u) {
          const cv::Point s(u + o.x, v + o.y);
          if (!todo(v, u) || s.x < 0 || s.y < 0 || s.x >= rgb.cols || s.y >= rgb.rows || hidden(s)) continue;
          const cv::Vec3f p = f(s) - low(s) + low(v, u);
          out(v, u) = cv::Vec3b(cv::saturate_cast<uchar>(p[0]), cv::saturate_cast<uchar>(p[1]),
                                cv::saturate_cast<uchar>(p[2]));
          todo(v, u) = 0;
        }
  return out;
}

Composite makeComposite(const cv::Mat1b& silhouette, const cv::Mat3b& floor_in, CompositePaint paint,
                        std::uint64_t seed) {
  cv::RNG rng(seed);
  Composite c;
  c.paint = paint;
  cv::Mat3b floor = floor_in.clone();
  if (const int turn = rng.uniform(0, 4); turn > 0) cv::rotate(floor, floor, turn - 1);
  if (rng.uniform(0, 2)) cv::flip(floor, floor, 1);
  const cv::Size size = floor.size();
  const cv::Point2d mid(size.width * 0.5, size.height * 0.5);
  const cv::Point2d at(mid.x + rng.uniform(-150.0, 150.0), mid.y + rng.uniform(-150.0, 150.0));
  const cv::Mat1b base =
      placeSilhouette(silhouette, size, at, rng.uniform(150.0, 450.0), rng.uniform(0.0, 360.0));
  // Perspective from a camera above the image centre: the top face is the base scaled about the
  // centre by 1 + h; the side is what the sweep between them covers.
  const double h = rng.uniform(0.01, 0.06);
  cv::Mat1b top;
  c.truth = base.clone();
  for (int k = 1; k <= 8; ++k) {
    const double l = 1 + h * k / 8;
    const cv::Mat B = (cv::Mat_<double>(2, 3) << l, 0, mid.x * (1 - l), 0, l, mid.y * (1 - l));
    cv::warpAffine(base, top, B, size, cv::INTER_NEAREST);
    c.truth |= top;
  }
  const double shadow_px = rng.uniform(5.0, 20.0), shadow_dir = rng.uniform(0.0, 2 * CV_PI);
  const cv::Mat S = (cv::Mat_<double>(2, 3) << 1, 0, shadow_px * std::cos(shadow_dir), 0, 1,
                     shadow_px * std::sin(shadow_dir));
  cv::Mat1b cast;
  cv::warpAffine(c.truth, cast, S, size, cv::INTER_NEAREST);
  cv::Mat1f shade;
  cast.convertTo(shade, CV_32F, 1.0 / 255);
  cv::GaussianBlur(shade, shade, cv::Size(), rng.uniform(4.0, 10.0));
  const double darkening = rng.uniform(0.03, 0.08);  // Jacquard's shadows are faint
  const cv::Vec3f c1 = randomColour(paint == CompositePaint::TwoParts ? CompositePaint::Uniform : paint, rng);
  const cv::Vec3f c2 = randomColour(rng.uniform(0, 2) ? CompositePaint::Uniform : CompositePaint::Light, rng);
  const double split = rng.uniform(0.0, CV_PI), side_shade = rng.uniform(0.6, 0.9);
  c.image = floor;
  for (int v = 0; v < size.height; ++v)
    for (int u = 0; u < size.width; ++u) {
      cv::Vec3b& p = c.image(v, u);
      if (!c.truth(v, u)) {
        p = p * (1 - darkening * shade(v, u));
        continue;
      }
      const bool second = paint == CompositePaint::TwoParts &&
                          (u - at.x) * std::cos(split) + (v - at.y) * std::sin(split) > 0;
      const cv::Vec3f col = (second ? c2 : c1) * (top(v, u) ? 1.0f : static_cast<float>(side_shade));
      for (int ch = 0; ch < 3; ++ch) p[ch] = cv::saturate_cast<uchar>(col[ch] + rng.gaussian(2.0));
    }
  cv::GaussianBlur(c.image, c.image, cv::Size(), 0.8);
  return c;
}

}  // namespace gw
