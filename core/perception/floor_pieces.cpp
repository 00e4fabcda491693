#include "perception/floor_pieces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <tuple>

namespace gw {

namespace {

struct Pieces {
  cv::Mat1i labels;               ///< 0 = floor, 1..n-1 = piece
  std::vector<cv::Rect> box;      ///< per label
  std::vector<double> radius_px;  ///< largest inscribed radius per label
  std::vector<char> piece;        ///< per label: large enough to take part
  std::vector<char> cut;          ///< per label: touches the image border
  int n = 0;                      ///< labels including 0
};

Pieces findPieces(const cv::Mat1b& mask, double min_area_px2) {
  Pieces p;
  cv::Mat1i stats;
  cv::Mat1d centroids;
  p.n = cv::connectedComponentsWithStats(mask, p.labels, stats, centroids, 8, CV_32S);
  p.box.resize(static_cast<std::size_t>(p.n));
  p.radius_px.assign(static_cast<std::size_t>(p.n), 0.0);
  p.piece.assign(static_cast<std::size_t>(p.n), 0);
  p.cut.assign(static_cast<std::size_t>(p.n), 0);
  for (int i = 1; i < p.n; ++i)
    p.piece[static_cast<std::size_t>(i)] = stats(i, cv::CC_STAT_AREA) >= min_area_px2;
  for (int i = 1; i < p.n; ++i) {
    const cv::Rect b(stats(i, cv::CC_STAT_LEFT), stats(i, cv::CC_STAT_TOP), stats(i, cv::CC_STAT_WIDTH),
                     stats(i, cv::CC_STAT_HEIGHT));
    p.box[static_cast<std::size_t>(i)] = b;
    p.cut[static_cast<std::size_t>(i)] =
        b.x == 0 || b.y == 0 || b.br().x == mask.cols || b.br().y == mask.rows;
  }
  if (p.n <= 2) return p;
  cv::Mat1f inside;
  cv::distanceTransform(mask, inside, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  for (int v = 0; v < mask.rows; ++v)
    for (int u = 0; u < mask.cols; ++u)
      if (const int l = p.labels(v, u); l > 0) {
        double& r = p.radius_px[static_cast<std::size_t>(l)];
        r = std::max(r, static_cast<double>(inside(v, u)));
      }
  return p;
}

struct Edge {
  double gap_px;
  int i, j;
  cv::Point a, b;  ///< nearest pixels of i and j
};

/// The pixel of piece i in `roi` nearest to q.
cv::Point nearestOf(const Pieces& p, int i, const cv::Rect& roi, cv::Point q) {
  cv::Point best = q;
  double best_d2 = std::numeric_limits<double>::max();
  for (int v = roi.y; v < roi.y + roi.height; ++v)
    for (int u = roi.x; u < roi.x + roi.width; ++u)
      if (p.labels(v, u) == i) {
        const double d2 = static_cast<double>(u - q.x) * (u - q.x) + static_cast<double>(v - q.y) * (v - q.y);
        if (d2 < best_d2) best_d2 = d2, best = {u, v};
      }
  return best;
}

/// Edges from piece i to every piece j > i within g: the pixel of j nearest to i (Euclidean
/// distance transform of "not i" over i's box grown by g), then i's pixel nearest to it.
void edgesFrom(const Pieces& p, int i, int g, std::vector<Edge>& edges) {
  const cv::Rect all(0, 0, p.labels.cols, p.labels.rows);
  const cv::Rect roi =
      (p.box[static_cast<std::size_t>(i)] - cv::Point(g + 1, g + 1) + cv::Size(2 * g + 2, 2 * g + 2)) & all;
  const cv::Mat1i lab = p.labels(roi);
  const cv::Mat1b not_i = lab != i;
  cv::Mat1f d;
  cv::distanceTransform(not_i, d, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  std::vector<std::pair<float, cv::Point>> best;  // per j: nearest distance, pixel
  std::vector<int> js;
  for (int v = 0; v < roi.height; ++v)
    for (int u = 0; u < roi.width; ++u) {
      const int j = lab(v, u);
      if (j <= i || d(v, u) > static_cast<float>(g) || !p.piece[static_cast<std::size_t>(j)]) continue;
      auto it = std::find(js.begin(), js.end(), j);
      if (it == js.end()) {
        js.push_back(j);
        best.emplace_back(d(v, u), cv::Point(u + roi.x, v + roi.y));
      } else if (auto& b = best[static_cast<std::size_t>(it - js.begin())]; d(v, u) < b.first) {
        b = {d(v, u), cv::Point(u + roi.x, v + roi.y)};
      }
    }
  for (std::size_t k = 0; k < js.size(); ++k) {
    const cv::Point b = best[k].second;
    const cv::Point a = nearestOf(p, i, roi, b);
    const double gap = std::hypot(static_cast<double>(a.x - b.x), static_cast<double>(a.y - b.y));
    if (gap <= g) edges.push_back({gap, i, js[k], a, b});
  }
}

int findRoot(std::vector<int>& parent, int x) {
  while (parent[static_cast<std::size_t>(x)] != x)
    x = parent[static_cast<std::size_t>(x)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
  return x;
}

/// The bridges of a set of pieces: Kruskal over the links within g, shortest first.
std::vector<PieceBridge> bridgesOf(const Pieces& p, int g, std::vector<std::pair<int, int>>* joined) {
  std::vector<PieceBridge> bridges;
  std::vector<Edge> edges;
  for (int i = 1; i < p.n; ++i)
    if (p.piece[static_cast<std::size_t>(i)]) edgesFrom(p, i, g, edges);
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
    return std::tie(x.gap_px, x.i, x.j) < std::tie(y.gap_px, y.i, y.j);
  });
  std::vector<int> parent(static_cast<std::size_t>(p.n));
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> cut = p.cut;  // per root: the group touches the border
  for (const Edge& e : edges) {
    const int ri = findRoot(parent, e.i), rj = findRoot(parent, e.j);
    if (ri == rj || cut[static_cast<std::size_t>(ri)] != cut[static_cast<std::size_t>(rj)]) continue;
    parent[static_cast<std::size_t>(std::max(ri, rj))] = std::min(ri, rj);
    const double r =
        std::min(p.radius_px[static_cast<std::size_t>(e.i)], p.radius_px[static_cast<std::size_t>(e.j)]);
    const int w = std::min(g, static_cast<int>(std::lround(2.0 * std::max(1.0, r))));
    bridges.push_back({e.a, e.b, e.gap_px, w});
    if (joined) joined->emplace_back(e.i, e.j);
  }
  return bridges;
}

/// The bridge of pieces i and j: the convex hull of their pixels within |a - b| / 2 + w of the
/// gap's midpoint (a bar's broken end continues at the bar's width; nothing spills past the
/// pieces' own extent near the gap).
void drawBridge(const Pieces& p, int i, int j, const PieceBridge& b, cv::Mat1b& mask) {
  const cv::Point2d m((b.a.x + b.b.x) * 0.5, (b.a.y + b.b.y) * 0.5);
  const double radius = 0.5 * b.gap_px + b.width_px;
  const int rr = static_cast<int>(std::ceil(radius));
  const cv::Rect roi = cv::Rect(cvFloor(m.x) - rr, cvFloor(m.y) - rr, 2 * rr + 2, 2 * rr + 2) &
                       cv::Rect(0, 0, mask.cols, mask.rows);
  std::vector<cv::Point> pts;
  for (int v = roi.y; v < roi.y + roi.height; ++v)
    for (int u = roi.x; u < roi.x + roi.width; ++u)
      if (const int l = p.labels(v, u); (l == i || l == j) && std::hypot(u - m.x, v - m.y) <= radius)
        pts.emplace_back(u, v);
  std::vector<cv::Point> hull;
  cv::convexHull(pts, hull);
  cv::fillConvexPoly(mask, hull, cv::Scalar(255), cv::LINE_8);
  cv::line(mask, b.a, b.b, cv::Scalar(255), 1, cv::LINE_8);  // connected even when the hull is a sliver
}

}  // namespace

std::vector<PieceBridge> pieceBridges(const cv::Mat1b& mask, const FloorPiecesParams& params) {
  if (params.join_gap_px <= 0 || mask.empty()) return {};
  const Pieces p = findPieces(mask, params.min_piece_area_px2);
  if (p.n <= 2) return {};
  return bridgesOf(p, params.join_gap_px, nullptr);
}

int joinNearbyPieces(cv::Mat1b& mask, const FloorPiecesParams& params) {
  if (params.join_gap_px <= 0 || mask.empty()) return 0;
  const Pieces p = findPieces(mask, params.min_piece_area_px2);
  if (p.n <= 2) return 0;
  std::vector<std::pair<int, int>> joined;
  const std::vector<PieceBridge> bridges = bridgesOf(p, params.join_gap_px, &joined);
  for (std::size_t k = 0; k < bridges.size(); ++k)
    drawBridge(p, joined[k].first, joined[k].second, bridges[k], mask);
  return static_cast<int>(bridges.size());
}

}  // namespace gw
