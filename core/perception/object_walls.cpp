#include "perception/object_walls.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace gw {

namespace {

/// An outline point and its unit normal, in ROI coordinates.
struct OutlinePoint {
  float x, y, nx, ny;
};

/// Every `stride`-th point of every contour of `o`, with the normal of the chord between its
/// neighbours 3 points away.
std::vector<OutlinePoint> outlinePoints(const ObjectDescription& o, cv::Point origin, int stride) {
  std::vector<OutlinePoint> out;
  for (const Contour& c : o.contours) {
    const int n = static_cast<int>(c.points.size());
    if (n < 8) continue;
    for (int i = 0; i < n; i += stride) {
      const cv::Point2d t = c.points[static_cast<std::size_t>((i + 3) % n)] -
                            c.points[static_cast<std::size_t>((i + n - 3) % n)];
      const double len = std::hypot(t.x, t.y);
      if (len <= 0) continue;
      const cv::Point2d& p = c.points[static_cast<std::size_t>(i)];
      out.push_back({static_cast<float>(p.x - origin.x), static_cast<float>(p.y - origin.y),
                     static_cast<float>(-t.y / len), static_cast<float>(t.x / len)});
    }
  }
  return out;
}

/// The gradient of the smoothed ROI for the base points: NaN inside the mask (a base hidden under
/// the top face: not counted), 0 within the clearance outside it (no wall seen: no evidence).
struct EdgeField {
  cv::Mat2f gradient;  ///< (dI/du, dI/dv), gray / px; NaN / 0 as above
  double floor = 0;    ///< F
  int floor_px = 0;    ///< pixels behind F
};

EdgeField edgeField(const cv::Mat1b& gray, const cv::Mat1b& mask, const ObjectWallsParams& params) {
  EdgeField f;
  cv::Mat1f smooth, gx, gy, dist;
  gray.convertTo(smooth, CV_32F);
  cv::GaussianBlur(smooth, smooth, cv::Size(0, 0), 1.0);
  cv::Sobel(smooth, gx, CV_32F, 1, 0, 3, 1.0 / 8);
  cv::Sobel(smooth, gy, CV_32F, 0, 1, 3, 1.0 / 8);
  cv::Mat1b background = mask == 0;
  cv::distanceTransform(background, dist, cv::DIST_L2, 3);
  f.gradient.create(gray.size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const double floor_dist = params.max_offset_px + kWallEdgeClearancePx;
  double sum = 0;
  for (int y = 0; y < gray.rows; ++y)
    for (int x = 0; x < gray.cols; ++x) {
      const float d = dist(y, x);
      const float u = gx(y, x), v = gy(y, x);
      f.gradient(y, x) = d <= 0                     ? cv::Vec2f(nan, nan)
                         : d < kWallEdgeClearancePx ? cv::Vec2f(0, 0)
                                                    : cv::Vec2f(u, v);
      if (d > floor_dist) {
        sum += 0.5 * (std::abs(u) + std::abs(v));
        ++f.floor_px;
      }
    }
  f.floor = f.floor_px > 0 ? sum / f.floor_px : 0;
  return f;
}

struct Candidate {
  double vx = 0, vy = 0, k = 0;
  double evidence = -1;
  int counted = 0;
  double on_the_way = 0;  ///< edgeOnTheWay() / evidence
};

/// b(p) = p + v(p) of `cand`, ROI coordinates (centre `c`).
cv::Point2f basePoint(const OutlinePoint& p, cv::Point2f c, const Candidate& cand) {
  const float k = static_cast<float>(cand.k);
  return {p.x + static_cast<float>(cand.vx) + k * (p.x - c.x),
          p.y + static_cast<float>(cand.vy) + k * (p.y - c.y)};
}

/// E of one candidate, centre `c` in ROI coordinates.
void score(const EdgeField& f, const std::vector<OutlinePoint>& pts, cv::Point2f c, Candidate& cand) {
  double s = 0;
  int n = 0;
  const int w = f.gradient.cols, h = f.gradient.rows;
  for (const OutlinePoint& p : pts) {
    const cv::Point2f b = basePoint(p, c, cand);
    const int x = cvRound(b.x), y = cvRound(b.y);
    if (x < 0 || y < 0 || x >= w || y >= h) continue;
    const cv::Vec2f g = f.gradient(y, x);
    if (std::isnan(g[0])) continue;
    s += std::abs(g[0] * p.nx + g[1] * p.ny);
    ++n;
  }
  cand.counted = n;
  cand.evidence = n > 0 ? s / n : 0;
}

/// The best candidate of a grid, keeping `best` when none beats it.
void searchGrid(const EdgeField& f, const std::vector<OutlinePoint>& pts, cv::Point2f c,
                const std::vector<double>& ks, double vx0, double vy0, double half, double step,
                Candidate& best, std::vector<Candidate>* all = nullptr) {
  const int min_counted = static_cast<int>(0.2 * static_cast<double>(pts.size()));
  for (double k : ks)
    for (double vy = vy0 - half; vy <= vy0 + half + 1e-9; vy += step)
      for (double vx = vx0 - half; vx <= vx0 + half + 1e-9; vx += step) {
        if (std::hypot(vx, vy) < kMinWallOffsetPx) continue;
        Candidate cand{vx, vy, k};
        score(f, pts, c, cand);
        if (cand.counted < min_counted || cand.counted == 0) continue;
        if (all) all->push_back(cand);
        if (cand.evidence > best.evidence) best = cand;
      }
}

/// The best coarse candidates, at most `n`, each at least 4 px (offset) or 0.02 (k) from the others.
std::vector<Candidate> distinctBest(std::vector<Candidate> all, std::size_t n) {
  std::sort(all.begin(), all.end(),
            [](const Candidate& a, const Candidate& b) { return a.evidence > b.evidence; });
  std::vector<Candidate> out;
  for (const Candidate& c : all) {
    bool near = false;
    for (const Candidate& o : out)
      near = near || (std::hypot(c.vx - o.vx, c.vy - o.vy) < 4 && std::abs(c.k - o.k) < 0.02);
    if (!near) out.push_back(c);
    if (out.size() == n) break;
  }
  return out;
}

/// W: mean over the counted points of the strongest |grad . n| on the way from 5 px past p to 3 px
/// short of b(p), every 2 px: a wall is flat up to its base; a shadow's far edge has the base
/// edge on the way.
double edgeOnTheWay(const EdgeField& f, const std::vector<OutlinePoint>& pts, cv::Point2f c,
                    const Candidate& cand) {
  const int w = f.gradient.cols, h = f.gradient.rows;
  double s = 0;
  int n = 0;
  for (const OutlinePoint& p : pts) {
    const cv::Point2f b = basePoint(p, c, cand);
    const float vx = b.x - p.x, vy = b.y - p.y;
    const int x1 = cvRound(b.x), y1 = cvRound(b.y);
    if (x1 < 0 || y1 < 0 || x1 >= w || y1 >= h || std::isnan(f.gradient(y1, x1)[0])) continue;
    // From past the top face's own edge (5 px) to short of the base's (3 px), every 2 px.
    const float len = std::hypot(vx, vy);
    double strongest = 0;
    for (float d = 5; d <= len - 3; d += 2) {
      const int x = cvRound(p.x + vx * d / len), y = cvRound(p.y + vy * d / len);
      if (x < 0 || y < 0 || x >= w || y >= h) break;
      const cv::Vec2f g = f.gradient(y, x);
      if (std::isnan(g[0])) continue;
      strongest = std::max(strongest, static_cast<double>(std::abs(g[0] * p.nx + g[1] * p.ny)));
    }
    s += strongest;
    ++n;
  }
  return n > 0 ? s / n : 0;
}

/// Sum over the candidate's counted base points of |grad . n| at b(p) and 3 px either side
/// along n: a step's gradient falls off within a pixel or two, a penumbra's ramp does not.
double sharpness(const EdgeField& f, const std::vector<OutlinePoint>& pts, cv::Point2f c,
                 const Candidate& cand) {
  const int w = f.gradient.cols, h = f.gradient.rows;
  const auto at = [&](float x, float y, const OutlinePoint& p, double& out) {
    const int u = cvRound(x), v = cvRound(y);
    if (u < 0 || v < 0 || u >= w || v >= h) return false;
    const cv::Vec2f g = f.gradient(v, u);
    if (std::isnan(g[0])) return false;
    out = std::abs(g[0] * p.nx + g[1] * p.ny);
    return true;
  };
  double peak = 0, flank = 0;
  for (const OutlinePoint& p : pts) {
    const cv::Point2f base = basePoint(p, c, cand);
    const float x = base.x, y = base.y;
    double g0 = 0, a = 0, b = 0;
    if (!at(x, y, p, g0)) continue;
    const bool has_a = at(x + 3 * p.nx, y + 3 * p.ny, p, a), has_b = at(x - 3 * p.nx, y - 3 * p.ny, p, b);
    if (!has_a && !has_b) continue;
    peak += g0;
    flank += has_a && has_b ? 0.5 * (a + b) : (has_a ? a : b);
  }
  return flank > 0 ? peak / flank : 0;
}

/// The three best distinct coarse candidates refined on a 1 px, 0.005 grid: a long bar fixes only
/// the offset's component across it, so one coarse optimum may fit one family of bars and not
/// the others. Kept: the strongest base edge with no strong edge on the way to it (a wall is
/// flat up to its base; a shadow's far edge, also sharp, has the base edge on the way); when
/// every way has one, the strongest (reported and refused).
Candidate refineCandidates(const EdgeField& f, const std::vector<OutlinePoint>& fine, cv::Point2f c,
                           std::vector<Candidate> coarse, const ObjectWallsParams& params) {
  Candidate strongest, best;
  for (const Candidate& start : distinctBest(std::move(coarse), 3)) {
    std::vector<double> ks;
    for (int i = -3; i <= 3; ++i) {
      const double k = start.k + 0.005 * i;
      if (k <= 0 && k >= -params.max_convergence) ks.push_back(k);
    }
    Candidate r;
    searchGrid(f, fine, c, ks, start.vx, start.vy, 3, 1, r);
    if (r.evidence <= 0) continue;
    r.on_the_way = edgeOnTheWay(f, fine, c, r) / r.evidence;
    if (r.evidence > strongest.evidence) strongest = r;
    if (r.on_the_way <= params.max_edge_on_the_way && r.evidence > best.evidence) best = r;
  }
  return best.evidence < 0 ? strongest : best;
}

std::string fmt(const char* format, double a, double b = 0, double c = 0, double d = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b, c, d);
  return buf;
}

}  // namespace

ObjectWallsResult findObjectWalls(const cv::Mat1b& gray, const cv::Mat1b& mask,
                                  const ObjectDescription& object, const ObjectWallsParams& params) {
  ObjectWallsResult w;
  if (gray.empty() || gray.size() != mask.size() || object.empty()) {
    w.message = "walls: not searched (no image or object)";
    return w;
  }
  w.searched = true;
  w.centre_px = object.moments.centroid_px;
  const cv::Rect box = object.bounding_box;
  const double half_diagonal = 0.5 * std::hypot(box.width, box.height);
  const int margin = static_cast<int>(std::ceil(
      params.max_offset_px + params.max_convergence * half_diagonal + 2 * kWallEdgeClearancePx + 16));
  w.roi_px = cv::Rect(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin) &
             cv::Rect(0, 0, gray.cols, gray.rows);
  const EdgeField f = edgeField(gray(w.roi_px), mask(w.roi_px), params);
  w.floor_gradient = f.floor;
  if (f.floor_px < 500 || f.floor <= 0) {
    w.message = f.floor_px < 500
                    ? "walls: none (too little floor around the object to compare its edges with)"
                    : "walls: none (a floor without texture: no gradient to compare edges with)";
    return w;
  }
  const cv::Point origin = w.roi_px.tl();
  const cv::Point2f c(static_cast<float>(w.centre_px.x - origin.x),
                      static_cast<float>(w.centre_px.y - origin.y));
  Candidate best;
  std::vector<double> ks;
  for (int i = 0; i < 4; ++i) ks.push_back(-params.max_convergence * i / 4.0);
  // About 500 points for the coarse grid, 2000 for the fine one: E is a mean.
  std::size_t outline = 0;
  for (const Contour& ct : object.contours) outline += ct.points.size();
  const auto stride = [&](std::size_t target) {
    return static_cast<int>(std::max<std::size_t>(2, outline / target));
  };
  std::vector<Candidate> coarse;
  searchGrid(f, outlinePoints(object, origin, stride(500)), c, ks, 0, 0, params.max_offset_px, 2, best,
             &coarse);
  if (best.evidence < 0) {
    w.message = "walls: none (no base outline clear of the object)";
    return w;
  }
  const std::vector<OutlinePoint> fine = outlinePoints(object, origin, stride(2000));
  best = refineCandidates(f, fine, c, std::move(coarse), params);
  if (best.evidence < 0) {
    w.message = "walls: none (no base outline clear of the object)";
    return w;
  }
  w.offset_px = {best.vx, best.vy};
  w.convergence = best.k;
  w.evidence = best.evidence;
  w.evidence_ratio = best.evidence / f.floor;
  w.sharpness = sharpness(f, fine, c, best);
  const std::size_t every = std::max<std::size_t>(1, fine.size() / 300);
  for (std::size_t i = 0; i < fine.size(); i += every)
    w.top_outline_px.emplace_back(fine[i].x + origin.x, fine[i].y + origin.y);
  w.edge_on_the_way = best.on_the_way;
  w.applied = w.evidence_ratio >= params.min_evidence_ratio && w.sharpness >= params.min_sharpness &&
              w.edge_on_the_way <= params.max_edge_on_the_way;
  const std::string model = fmt("offset (%.0f, %.0f) px, k %.3f, base edge %.1fx the floor's gradient",
                                best.vx, best.vy, best.k, w.evidence_ratio) +
                            fmt(", %.1fx its flanks', %.2fx on the way", w.sharpness, w.edge_on_the_way);
  std::string why;
  if (w.evidence_ratio < params.min_evidence_ratio)
    why = fmt(": edge < %.1fx", params.min_evidence_ratio);
  else if (w.edge_on_the_way > params.max_edge_on_the_way)
    why = fmt(": an edge %.2fx as strong on the way to it (a shadow's far edge)", w.edge_on_the_way);
  else if (w.sharpness < params.min_sharpness)
    why = fmt(": flanks > 1/%.1f, a ramp (shadow)", params.min_sharpness);
  w.message = w.applied ? "walls: " + model : "walls: none (best " + model + why + ")";
  return w;
}

int sweepObject(cv::Mat1b& mask, const cv::Rect& roi, const ObjectWallsResult& walls) {
  const cv::Rect r = roi & cv::Rect(0, 0, mask.cols, mask.rows);
  if (r.empty()) return 0;
  const cv::Mat1b top = mask(r) > 0;
  cv::Mat1b acc = top.clone(), moved;
  const cv::Point2d c = walls.centre_px - cv::Point2d(r.tl());
  double longest = 0;
  for (const cv::Point2d corner : {cv::Point2d(0, 0), cv::Point2d(r.width, 0), cv::Point2d(0, r.height),
                                   cv::Point2d(r.width, r.height)}) {
    const cv::Point2d v = walls.offset_px + walls.convergence * (corner - c);
    longest = std::max(longest, std::hypot(v.x, v.y));
  }
  const int steps = std::max(1, static_cast<int>(std::ceil(longest)));
  for (int i = 1; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps, a = 1 + t * walls.convergence;
    const cv::Matx23d map(a, 0, t * (walls.offset_px.x - walls.convergence * c.x), 0, a,
                          t * (walls.offset_px.y - walls.convergence * c.y));
    cv::warpAffine(top, moved, map, top.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
    acc |= moved;
  }
  const int added = cv::countNonZero(acc & ~top);
  cv::Mat1b dst = mask(r);
  dst.setTo(255, acc);
  return added;
}

}  // namespace gw
