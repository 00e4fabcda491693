#include "grasp/full_resolution.hpp"

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "grasp/pair_score.hpp"
#include "perception/object_extraction.hpp"

namespace gw {
namespace {

constexpr int kMaxRounds = 8;  ///< windows searched at most per contact

/// The contacts tried around one point: full-resolution contour points and their measures.
struct Contacts {
  std::vector<cv::Point2d> p, n;
  std::vector<double> alpha, fit;
};

/// The gray window `win` of an 8-bit image (empty for another type).
cv::Mat1b grayWindow(const cv::Mat& image, const cv::Rect& win) {
  cv::Mat1b g;
  if (image.type() == CV_8UC1)
    g = image(win);
  else if (image.type() == CV_8UC3)
    cv::cvtColor(image(win), g, cv::COLOR_BGR2GRAY);
  else if (image.type() == CV_8UC4)
    cv::cvtColor(image(win), g, cv::COLOR_BGRA2GRAY);
  return g;
}

/// The contour points within rw of q in the window around q (full-resolution header comment),
/// k from the full contour's point spacing `spacing`.
bool contactsAround(const cv::Mat& image, cv::Point2d q, const PerceptionResult& per,
                    const PerceptionParams& pp, const GraspParams& gp, double rw, double spacing,
                    Contacts& out) {
  const double sigma = pp.extraction.smoothing_sigma_px;
  const int k_est = kFromFingerWidth(gp.finger_width_px, spacing, 1000000);
  const int half = static_cast<int>(std::ceil(rw + 1.5 * (k_est + 3.0 * sigma) + 4.0));
  const cv::Rect win = cv::Rect(static_cast<int>(std::lround(q.x)) - half,
                                static_cast<int>(std::lround(q.y)) - half, 2 * half + 1, 2 * half + 1) &
                       cv::Rect(0, 0, image.cols, image.rows);
  if (win.empty()) return false;
  const cv::Mat1b gray = grayWindow(image, win);
  if (gray.empty()) return false;
  cv::Mat1b mask;
  thresholdGray(gray, per.binarization.threshold, per.binarization.polarity, mask);
  ExtractionParams ep = pp.extraction;
  ep.min_object_area_px2 = 0, ep.min_hole_area_px2 = 0;
  bool edge = false;
  const std::vector<ObjectDescription> objs = extractObjectsInWindow(mask, win.tl(), image.size(), ep, edge);
  std::vector<double> curv, fit;
  std::vector<cv::Point2d> nrm;
  for (const ObjectDescription& o : objs)
    for (const Contour& c : o.contours) {
      if (c.points.size() < 8) continue;
      const int k = kFromFingerWidth(gp.finger_width_px, spacing, c.points.size());
      contourGeometry(c.points, k, gp.curvature_function, &curv, &nrm, nullptr);
      if (gp.quality_weight_jaw != 0 || gp.jaw_fit_check)
        fit = flatRunFits(curv, gp.alpha_deg, spacing);
      else
        fit.assign(c.points.size(), 0.0);
      for (std::size_t i = 0; i < c.points.size(); ++i) {
        const cv::Point2d d = c.points[i] - q;
        if (d.dot(d) > rw * rw || (i < c.on_image_border.size() && c.on_image_border[i])) continue;
        out.p.push_back(c.points[i]), out.n.push_back(nrm[i]), out.alpha.push_back(curv[i]);
        out.fit.push_back(fit[i]);
      }
    }
  return !out.p.empty();
}

}  // namespace

FullResolutionRefinement refineAtFullResolution(const cv::Mat& image, const PerceptionResult& per,
                                                const PerceptionParams& pp, const GraspParams& gp,
                                                GraspSearchResult& res) {
  FullResolutionRefinement out;
  const ObjectDescription* obj = per.selectedObject();
  if (per.working_scale >= 1 || !obj || res.selected < 0) return out;
  Grasp& g = res.grasps[static_cast<std::size_t>(res.selected)];
  if (per.segmentation.used != SegmentationMethod::Threshold || per.binarization.threshold < 0) {
    out.message =
        "grasp points not refined at full resolution (" + per.binarization.method + " segmentation)";
    return out;
  }
  const double rw = 3.0 / per.working_scale + gp.finger_width_px;
  const QualityFrame frame = qualityFrame(*obj);
  const QualityWeights w = gp.weights();
  const bool squeezing = g.type == GraspType::Squeezing;
  // The best pair of the two windows; while it lies in a window's outer half (the optimum
  // may slide further along a straight edge), the windows are moved there and searched again.
  cv::Point2d q1 = g.p1_px, q2 = g.p2_px;
  // The full contour's point spacing (k, flat runs): a chain's mean step in its own pixels
  // depends on the shape's directions, not on the scale (the working contour's, times s).
  const double spacing =
      std::max(1e-9, meanPointSpacing(obj->contours[static_cast<std::size_t>(g.p1_loc.contour)].points) *
                         per.working_scale);
  Contacts c1, c2;
  std::size_t bi = 0, bj = 0;
  for (int round = 0; round < kMaxRounds; ++round) {
    c1 = {}, c2 = {};
    if (!contactsAround(image, q1, per, pp, gp, rw, spacing, c1) ||
        !contactsAround(image, q2, per, pp, gp, rw, spacing, c2)) {
      out.message = "grasp points not refined at full resolution (no contour near them in the full image)";
      return out;
    }
    detail::Score best;
    for (std::size_t i = 0; i < c1.p.size(); ++i)
      for (std::size_t j = 0; j < c2.p.size(); ++j) {
        const detail::Score s =
            detail::scorePair(c1.p[i], c2.p[j], c1.n[i], c2.n[j], c1.alpha[i], c2.alpha[j], c1.fit[i],
                              c2.fit[j], frame, squeezing, gp, w, &best);
        if (s.better(best)) best = s, bi = i, bj = j;
      }
    const bool inner = cv::norm(c1.p[bi] - q1) <= 0.5 * rw && cv::norm(c2.p[bj] - q2) <= 0.5 * rw;
    q1 = c1.p[bi], q2 = c2.p[bj];
    if (inner) break;
  }
  out.applied = true;
  out.moved1_px = std::hypot(c1.p[bi].x - g.p1_px.x, c1.p[bi].y - g.p1_px.y);
  out.moved2_px = std::hypot(c2.p[bj].x - g.p2_px.x, c2.p[bj].y - g.p2_px.y);
  g.p1_px = c1.p[bi], g.p2_px = c2.p[bj], g.n1 = c1.n[bi], g.n2 = c2.n[bj];
  g.eval = evaluateMeasures(g.p1_px, g.p2_px, g.n1, g.n2, c1.alpha[bi], c2.alpha[bj], obj->moments, gp,
                            &frame, c1.fit[bi], c2.fit[bj]);
  g.type = g.eval.type;
  g.relative = relativeCoords(obj->moments, g.p1_px, g.p2_px);
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "grasp points refined at full resolution (%zu x %zu contacts, moved %.1f, %.1f px)",
                c1.p.size(), c2.p.size(), out.moved1_px, out.moved2_px);
  out.message = buf;
  return out;
}

}  // namespace gw
