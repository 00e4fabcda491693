#include "tracking_fixtures.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "perception/contour_ops.hpp"
#include "tracking/contour_geometry.hpp"

namespace gw::test {
namespace {

std::vector<cv::Point2d> densify(const std::vector<cv::Point2d>& poly, double spacing) {
  std::vector<cv::Point2d> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const cv::Point2d a = poly[i], b = poly[(i + 1) % poly.size()];
    const int k = std::max(1, static_cast<int>(std::ceil(cv::norm(b - a) / spacing)));
    for (int j = 0; j < k; ++j) out.push_back(a + (b - a) * (static_cast<double>(j) / k));
  }
  return out;
}

void orient(std::vector<cv::Point2d>& c, bool external) {
  const double a = signedAreaScreen(c);
  if ((external && a < 0) || (!external && a > 0)) std::reverse(c.begin(), c.end());
}

ObjectDescription finish(ObjectDescription d, double offset_px) {
  d.moments = polygonMoments(d.contours, offset_px);
  std::vector<cv::Point2f> f;
  for (const auto& p : d.external().points) f.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  d.bounding_box = cv::boundingRect(f);
  for (auto& c : d.contours)
    for (int i = 0; i < static_cast<int>(c.points.size()); i += 3) c.reference.push_back(i);
  return d;
}

std::vector<cv::Point2d> smoothCyclic(const std::vector<cv::Point2d>& c, double sigma) {
  if (sigma <= 0) return c;
  const int r = static_cast<int>(std::ceil(3 * sigma));
  std::vector<double> w;
  double sw = 0;
  for (int k = -r; k <= r; ++k) {
    w.push_back(std::exp(-0.5 * k * k / (sigma * sigma)));
    sw += w.back();
  }
  const int n = static_cast<int>(c.size());
  std::vector<cv::Point2d> o(c.size());
  for (int i = 0; i < n; ++i) {
    cv::Point2d s(0, 0);
    for (int k = -r; k <= r; ++k)
      s += w[static_cast<std::size_t>(k + r)] * c[static_cast<std::size_t>(((i + k) % n + n) % n)];
    o[static_cast<std::size_t>(i)] = s / sw;
  }
  return o;
}

}  // namespace

ObjectDescription describePolygon(const std::vector<cv::Point2d>& outline,
                                  const std::vector<std::vector<cv::Point2d>>& holes, double spacing_px) {
  ObjectDescription d;
  Contour ext;
  ext.points = densify(outline, spacing_px);
  orient(ext.points, true);
  d.contours.push_back(ext);
  for (const auto& h : holes) {
    Contour c;
    c.external = false;
    c.points = densify(h, spacing_px);
    orient(c.points, false);
    d.contours.push_back(c);
  }
  return finish(d, 0.0);
}

ObjectDescription describeMask(const cv::Mat1b& mask, double sigma_px) {
  std::vector<std::vector<cv::Point>> cs;
  std::vector<cv::Vec4i> hier;
  cv::findContours(mask.clone(), cs, hier, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  ObjectDescription d;
  int best = -1;
  double best_area = 0;
  for (int i = 0; i < static_cast<int>(cs.size()); ++i) {
    if (hier[static_cast<std::size_t>(i)][3] >= 0) continue;
    const double a = std::abs(cv::contourArea(cs[static_cast<std::size_t>(i)]));
    if (a > best_area) {
      best_area = a;
      best = i;
    }
  }
  if (best < 0) return d;
  auto conv = [&](const std::vector<cv::Point>& v, bool external) {
    Contour c;
    c.external = external;
    for (const auto& p : v) c.points.emplace_back(p.x, p.y);
    c.points = smoothCyclic(c.points, sigma_px);
    orient(c.points, external);
    return c;
  };
  d.contours.push_back(conv(cs[static_cast<std::size_t>(best)], true));
  for (int ch = hier[static_cast<std::size_t>(best)][2]; ch >= 0; ch = hier[static_cast<std::size_t>(ch)][0])
    if (cs[static_cast<std::size_t>(ch)].size() >= 8)
      d.contours.push_back(conv(cs[static_cast<std::size_t>(ch)], false));
  return finish(d, 0.5);
}

std::vector<cv::Point2d> blob(double r0, int n) {
  std::vector<cv::Point2d> v;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * CV_PI * i / n;
    const double r = r0 * (1 + 0.25 * std::cos(2 * t) + 0.12 * std::cos(3 * t + 1) + 0.05 * std::cos(5 * t));
    v.emplace_back(r * std::cos(t), r * std::sin(t));
  }
  return v;
}

std::vector<std::vector<cv::Point2d>> syntheticShapes() {
  return {
      // L-shape
      {{-60, -80}, {-10, -80}, {-10, 30}, {70, 30}, {70, 80}, {-60, 80}},
      // irregular hexagon with a concave vertex (a convex pentagon was found to be
      // nearly projectively self-similar under a cyclic shift of its corners)
      {{-70, -40}, {20, -75}, {85, -10}, {40, 70}, {5, 25}, {-55, 50}},
      // T-shape, asymmetric stem
      {{-90, -60}, {90, -60}, {90, -20}, {10, -20}, {30, 80}, {-20, 80}, {-25, -20}, {-90, -20}},
      // wrench-like bar with a notch
      {{-110, -20}, {60, -25}, {80, -45}, {110, -30}, {95, 0}, {110, 30}, {80, 45}, {60, 25}, {-110, 20}},
      blob(80),
  };
}

cv::Point2d apply(const cv::Matx33d& h, cv::Point2d p) {
  const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1);
  return {q[0] / q[2], q[1] / q[2]};
}

std::vector<cv::Point2d> apply(const cv::Matx33d& h, const std::vector<cv::Point2d>& v) {
  std::vector<cv::Point2d> o;
  for (const auto& p : v) o.push_back(apply(h, p));
  return o;
}

cv::Matx33d randomSimilarity(std::mt19937& rng, cv::Point2d centre, double s_lo, double s_hi) {
  std::uniform_real_distribution<double> ang(-CV_PI, CV_PI), sc(s_lo, s_hi), off(-20, 20);
  const double a = ang(rng), s = sc(rng);
  return {s * std::cos(a),
          -s * std::sin(a),
          centre.x + off(rng),
          s * std::sin(a),
          s * std::cos(a),
          centre.y + off(rng),
          0,
          0,
          1};
}

cv::Matx33d randomPerspective(std::mt19937& rng, cv::Point2d centre, double tilt_deg, double f_px) {
  std::uniform_real_distribution<double> u(0, 1);
  const double axis = 2 * CV_PI * u(rng), tilt = tilt_deg * CV_PI / 180 * u(rng), spin = 2 * CV_PI * u(rng);
  const double z = f_px;  // plane at distance f: scale 1 at the centre
  cv::Vec3d k(std::cos(axis), std::sin(axis), 0);
  cv::Matx33d rt;
  cv::Rodrigues(k * tilt, rt);
  cv::Matx33d rz(std::cos(spin), -std::sin(spin), 0, std::sin(spin), std::cos(spin), 0, 0, 0, 1);
  const cv::Matx33d r = rt * rz;
  // x_img ~ K [r1 r2 t] (X, Y, 1), t = (0, 0, z)
  const cv::Matx33d kk(f_px, 0, centre.x, 0, f_px, centre.y, 0, 0, 1);
  const cv::Matx33d m(r(0, 0), r(0, 1), 0, r(1, 0), r(1, 1), 0, r(2, 0), r(2, 1), z);
  cv::Matx33d h = kk * m;
  return h * (1.0 / h(2, 2));
}

GraspPoints graspAcross(const ObjectDescription& obj, double angle_deg, double offset_px) {
  const cv::Point2d c = obj.moments.centroid_px;
  const double a = angle_deg * CV_PI / 180;
  const cv::Point2d dir(std::cos(a), std::sin(a)), n(-dir.y, dir.x);
  const cv::Point2d p0 = c + offset_px * n;
  const auto hits = lineContourIntersections(obj, p0 - dir, p0 + dir);
  GraspPoints g;
  if (hits.size() < 2) return g;
  g.p1 = hits.front().loc;
  g.p2 = hits.back().loc;
  g.p1_px = obj.point(g.p1);
  g.p2_px = obj.point(g.p2);
  return g;
}

double median(std::vector<double> v) { return percentile(std::move(v), 0.5); }

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double f = pos - i;
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

}  // namespace gw::test
