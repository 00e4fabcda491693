#include "grasp/grasp_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace gw {
namespace {

constexpr int kShift = 4;  // sub-pixel drawing
inline cv::Point fx(cv::Point2d p) { return {cvRound(p.x * (1 << kShift)), cvRound(p.y * (1 << kShift))}; }
inline bool finite(cv::Point2d p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::abs(p.x) < 1e6 && std::abs(p.y) < 1e6;
}

void arrow(cv::Mat& img, cv::Point2d from, cv::Point2d to, const cv::Scalar& c, int t) {
  if (!finite(from) || !finite(to)) return;
  cv::arrowedLine(img, fx(from), fx(to), c, t, cv::LINE_AA, kShift, 0.35);
}

}  // namespace

cv::Mat toBgrCanvas(const cv::Mat& image) {
  cv::Mat m8;
  if (image.empty()) return {};
  if (image.depth() != CV_8U) {
    cv::normalize(image, m8, 0, 255, cv::NORM_MINMAX, CV_8U);
  } else {
    m8 = image;
  }
  cv::Mat out;
  if (m8.channels() == 1)
    cv::cvtColor(m8, out, cv::COLOR_GRAY2BGR);
  else if (m8.channels() == 4)
    cv::cvtColor(m8, out, cv::COLOR_BGRA2BGR);
  else if (m8.channels() == 3)
    out = m8.clone();
  else {
    std::vector<cv::Mat> ch;
    cv::split(m8, ch);
    cv::cvtColor(ch[0], out, cv::COLOR_GRAY2BGR);
  }
  return out;
}

void drawGrasp(cv::Mat& bgr, const Grasp& g, const cv::Scalar& color, int thickness, double len) {
  if (!finite(g.p1_px) || !finite(g.p2_px)) return;
  cv::line(bgr, fx(g.p1_px), fx(g.p2_px), color, std::max(1, thickness / 2), cv::LINE_AA, kShift);
  cv::Point2d d = g.p2_px - g.p1_px;
  const double l = std::hypot(d.x, d.y);
  d = l > 0 ? d * (1.0 / l) : cv::Point2d(1, 0);
  if (g.type == GraspType::Squeezing) {  // fingers outside, pushing towards each other
    arrow(bgr, g.p1_px - d * len, g.p1_px, color, thickness);
    arrow(bgr, g.p2_px + d * len, g.p2_px, color, thickness);
  } else {  // fingers inside the gap, pushing outwards
    const double a = std::min(len, l / 2);
    arrow(bgr, g.p1_px + d * a, g.p1_px, color, thickness);
    arrow(bgr, g.p2_px - d * a, g.p2_px, color, thickness);
  }
}

void drawGraspSearch(cv::Mat& bgr, const ObjectDescription& obj, const GraspSearchResult& r,
                     const GraspDrawOptions& opt) {
  if (bgr.empty()) return;
  if (opt.contours) {
    for (const auto& c : obj.contours) {
      std::vector<cv::Point> pts;
      for (const auto& p : c.points)
        if (finite(p)) pts.push_back(fx(p));
      if (pts.size() >= 2)
        cv::polylines(bgr, std::vector<std::vector<cv::Point>>{pts}, true,
                      c.external ? cv::Scalar(0, 200, 0) : cv::Scalar(200, 200, 0), 1, cv::LINE_AA, kShift);
    }
  }
  if (opt.regions) {
    for (const auto& reg : r.regions) {
      if (reg.contour < 0 || static_cast<std::size_t>(reg.contour) >= obj.contours.size()) continue;
      const auto& pts = obj.contours[static_cast<std::size_t>(reg.contour)].points;
      const int n = static_cast<int>(pts.size());
      if (n == 0) continue;
      std::vector<cv::Point> seg;
      for (int o = 0; o < reg.count; ++o) {
        const auto& p = pts[static_cast<std::size_t>(((reg.first + o) % n + n) % n)];
        if (finite(p)) seg.push_back(fx(p));
      }
      if (seg.size() >= 2)
        cv::polylines(bgr, std::vector<std::vector<cv::Point>>{seg}, false, cv::Scalar(0, 140, 255), 3,
                      cv::LINE_AA, kShift);
      const auto& c = pts[static_cast<std::size_t>(((reg.center % n) + n) % n)];
      if (finite(c))
        cv::line(bgr, fx(c), fx(c + reg.normal * 8.0), cv::Scalar(0, 140, 255), 1, cv::LINE_AA, kShift);
    }
  }
  if (opt.all_grasps) {
    const int n = std::min<int>(opt.max_grasps, static_cast<int>(r.grasps.size()));
    for (int i = n - 1; i >= 0; --i) {
      const Grasp& g = r.grasps[static_cast<std::size_t>(i)];
      drawGrasp(bgr, g, g.eval.stable() ? cv::Scalar(160, 160, 160) : cv::Scalar(0, 0, 120), 1,
                opt.arrow_length_px * 0.6);
    }
  }
  if (opt.selected) {
    if (const Grasp* g = r.selectedGrasp()) drawGrasp(bgr, *g, cv::Scalar(0, 0, 255), 2, opt.arrow_length_px);
  }
}

}  // namespace gw
