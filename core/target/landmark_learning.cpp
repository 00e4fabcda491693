#include "target/landmark_learning.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "grasp/curvature.hpp"

namespace gw {

namespace {
double borderDistance(const cv::Point2d& p, ImageBorder b, cv::Size sz) {
  switch (b) {
    case ImageBorder::Bottom:
      return (sz.height - 1) - p.y;
    case ImageBorder::Top:
      return p.y;
    case ImageBorder::Left:
      return p.x;
    case ImageBorder::Right:
      return (sz.width - 1) - p.x;
  }
  return 0;
}

LandmarkImageResult fail(LandmarkImageResult r, std::string why) {
  r.ok = false;
  r.reason = std::move(why);
  return r;
}
}  // namespace

LandmarkImageResult learnLandmarkImage(const cv::Mat& image, ImageBorder border,
                                       const LandmarkLearningParams& params) {
  LandmarkImageResult r;
  const PerceptionResult pr = perceive(image, params.perception);
  const ObjectDescription* obj = pr.selectedObject();
  if (!obj) return fail(r, "no template found: " + pr.message);
  const Contour& ext = obj->external();
  r.contour = ext.points;
  if (ext.touches_border) return fail(r, "the template touches the image border: move it fully into view");
  const int n = static_cast<int>(ext.points.size());
  if (n < 16) return fail(r, "the template contour is too small (" + std::to_string(n) + " points)");
  const int k = std::max(2, static_cast<int>(std::lround(0.03 * n)));
  const std::vector<double> alpha = curvatureFunction(ext.points, k, CurvatureFunction::KTorsion);
  // Corners: sharpest points first, one per neighbourhood of k points.
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return alpha[a] < alpha[b]; });
  std::vector<int> picked;
  for (int i : order) {
    if (alpha[i] >= params.corner_max_deg) break;
    bool near = false;
    for (int j : picked) {
      const int d = std::abs(i - j);
      near |= std::min(d, n - d) <= 2 * k;
    }
    if (!near) picked.push_back(i);
  }
  std::sort(picked.begin(), picked.end());
  for (int i : picked) {
    r.corners.push_back(ext.points[i]);
    r.corner_angles_deg.push_back(alpha[i]);
  }
  if (picked.size() != 4) {
    std::ostringstream ss;
    ss << "found " << picked.size() << " clear corners (curvature below " << params.corner_max_deg
       << " deg), need exactly 4: the template must be a rectangle";
    return fail(r, ss.str());
  }
  for (int i = 0; i < 4; ++i) {
    const cv::Point2d a = r.corners[(i + 3) % 4] - r.corners[i], b = r.corners[(i + 1) % 4] - r.corners[i];
    const double ang = std::acos(std::clamp(a.dot(b) / (cv::norm(a) * cv::norm(b)), -1.0, 1.0)) * 180 / M_PI;
    if (std::abs(ang - 90) > params.max_corner_deviation_deg) {
      std::ostringstream ss;
      ss << "not a rectangle: corner " << i + 1 << " at (" << r.corners[i].x << ", " << r.corners[i].y
         << ") has " << ang << " deg (90 +- " << params.max_corner_deviation_deg << " expected)";
      return fail(r, ss.str());
    }
  }
  // Side closest to the border (midpoint distance to the border line).
  std::array<double, 4> dist{};
  for (int i = 0; i < 4; ++i)
    dist[i] = borderDistance(0.5 * (r.corners[i] + r.corners[(i + 1) % 4]), border, image.size());
  std::array<int, 4> idx{0, 1, 2, 3};
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return dist[a] < dist[b]; });
  if (dist[idx[1]] - dist[idx[0]] < params.ambiguity_px) {
    std::ostringstream ss;
    ss << "two sides are about equally close to the " << toString(border) << " border (" << dist[idx[0]]
       << " and " << dist[idx[1]] << " px): turn the template so one side faces the border";
    return fail(r, ss.str());
  }
  r.side = idx[0];
  r.side_distance_px = dist[idx[0]];
  r.endpoints = {r.corners[r.side], r.corners[(r.side + 1) % 4]};
  LandmarkSegment tmp;
  tmp.border = border;
  tmp.p_px[0] = r.endpoints;
  orderEndpoints(tmp);
  r.endpoints = tmp.p_px[0];
  r.ok = true;
  return r;
}

LandmarkLearningResult learnLandmark(const cv::Mat& left, const cv::Mat& right, ImageBorder border,
                                     const StereoCalibration& calib, std::optional<double> depth_m,
                                     const LandmarkLearningParams& params) {
  LandmarkLearningResult r;
  r.landmark.border = border;
  r.images[0] = learnLandmarkImage(left, border, params);
  r.images[1] = learnLandmarkImage(right, border, params);
  for (int c = 0; c < 2; ++c)
    if (!r.images[c].ok) {
      r.reason = std::string(c == 0 ? "left" : "right") + " image: " + r.images[c].reason;
      return r;
    }
  for (int c = 0; c < 2; ++c) r.landmark.p_px[c] = r.images[c].endpoints;
  if (depth_m) {
    if (!(*depth_m > 0)) {
      r.reason = "the depth must be > 0 m";
      return r;
    }
    r.landmark.depth_m = {*depth_m, *depth_m};
  } else {
    double zl = 0, zr = 0;
    for (int i = 0; i < 2; ++i) {
      const StereoPoint sp = triangulate(calib, r.landmark.p_px[0][i], r.landmark.p_px[1][i]);
      if (!sp.valid || !(sp.disparity > 0)) {
        r.reason = "endpoint " + std::to_string(i + 1) + ": disparity " + std::to_string(sp.disparity_px) +
                   " px is not positive: are the left and right images swapped?";
        return r;
      }
      zl += 0.5 * sp.P_l_m.z();
      zr += 0.5 * sp.P_r_m.z();
    }
    r.landmark.depth_m = {zl, zr};
  }
  r.length_m = landmarkFrame(r.landmark, calib, CameraSide::Left).length_m;
  r.ok = true;
  return r;
}

}  // namespace gw
