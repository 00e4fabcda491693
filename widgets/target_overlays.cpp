#include "widgets/target_overlays.hpp"

#include <cmath>
#include <limits>

#include "widgets/overlay_build.hpp"

namespace gw::widgets {

namespace {

bool finite(const cv::Point2d& p) { return std::isfinite(p.x) && std::isfinite(p.y); }
OverlayShape make(OverlayShape::Kind k, QColor c, double w) {
  OverlayShape s;
  s.kind = k;
  s.color = c;
  s.width_px = w;
  return s;
}

OverlayShape label(const cv::Point2d& at, const QString& text, QColor c, QPointF offset = {6, -6}) {
  OverlayShape t = make(OverlayShape::Kind::Text, c, 1.0);
  t.points = {toQt(at)};
  t.text = text;
  t.fill = QColor(0, 0, 0, 150);
  t.text_offset_px = offset;
  return t;
}

/// Screen offset placing a label of `chars` characters on the side `dir` points to.
QPointF outward(const cv::Point2d& dir, int chars) {
  return {dir.x >= 0 ? 8.0 : -10.0 - 7.0 * chars, dir.y >= 0 ? 16.0 : -8.0};
}

cv::Point2d unit(const cv::Point2d& d) {
  const double n = cv::norm(d);
  return n > 1e-12 ? d / n : cv::Point2d(1, 0);
}

cv::Point2d rotate(const cv::Point2d& p, double c, double s) {
  return {c * p.x - s * p.y, s * p.x + c * p.y};
}

/// The current object's box aligned with the grasp line, as the target generator
/// defines it (alg. 6.3): the grasp-line inclination alpha is the circular mean over
/// the images with a grasp; the external contour is rotated by -alpha, boxed, rotated back.
/// The generator's own box when it ran this frame, else recomputed from this frame
/// (its kept box belongs to the frame the target was computed on). Empty if unknown.
std::vector<cv::Point2d> currentBox(const FrameResult& f, int side) {
  const std::size_t c = static_cast<std::size_t>(side);
  if (f.target.computed_this_frame)
    return {f.target.current_box_px[c].begin(), f.target.current_box_px[c].end()};
  const PerceptionResult& per = side == 0 ? f.left_perception : f.right_perception;
  const ObjectDescription* obj = per.selectedObject();
  if (!obj || obj->contours.empty() || obj->external().points.empty() || !f.grasp[c].valid) return {};
  double sx = 0, sy = 0;
  for (const ImageGrasp& g : f.grasp) {
    if (!g.valid) continue;
    const double a = std::atan2(g.p2_px.y - g.p1_px.y, g.p2_px.x - g.p1_px.x);
    sx += std::cos(a), sy += std::sin(a);
  }
  const double a = std::atan2(sy, sx), co = std::cos(a), si = std::sin(a);
  double u0 = std::numeric_limits<double>::max(), u1 = -u0, v0 = u0, v1 = -u0;
  for (const cv::Point2d& p : obj->external().points) {
    const cv::Point2d r = rotate(p, co, -si);
    u0 = std::min(u0, r.x), u1 = std::max(u1, r.x), v0 = std::min(v0, r.y), v1 = std::max(v1, r.y);
  }
  return {rotate({u0, v0}, co, si), rotate({u1, v0}, co, si), rotate({u1, v1}, co, si),
          rotate({u0, v1}, co, si)};
}

cv::Size imageSize(const FrameResult& f, int side) {
  const cv::Mat& img = side == 0 ? f.left_gray : f.right_gray;
  return img.empty() ? cv::Size(640, 480) : img.size();
}

const QColor kLandmark(235, 90, 255);
const QColor kTargetBox(0, 235, 170);
const QColor kWarning(255, 170, 0);
const QColor kCurrentBox(235, 235, 235, 190);

}  // namespace

QColor graspPointColor(int point) { return point == 0 ? QColor(255, 80, 80) : QColor(70, 150, 255); }

bool targetShown(const FrameResult& f) { return f.target_ran && f.target.valid(); }

void addLandmarkShapes(OverlayLayer& layer, const FrameResult& f, int side) {
  if (!f.target_ran || f.target.status == TargetStatus::NoLandmark ||
      f.target.status == TargetStatus::NoCalibration)
    return;
  const auto& lm = f.target.landmark_px[static_cast<std::size_t>(side)];
  if (!finite(lm[0]) || !finite(lm[1])) return;
  const cv::Point2d d = lm[1] - lm[0];
  const double len = cv::norm(d);
  if (len < 1e-9) return;
  OverlayShape seg = make(OverlayShape::Kind::Segments, kLandmark, 3.0);
  seg.points = {toQt(lm[0]), toQt(lm[1])};
  layer.shapes.push_back(std::move(seg));
  OverlayShape ends = make(OverlayShape::Kind::Points, kLandmark, 1.0);
  ends.points = {toQt(lm[0]), toQt(lm[1])};
  ends.radius_px = 3.5;
  layer.shapes.push_back(std::move(ends));

  // Free-space side: towards the target grasp centre (P_gc* = P_lnc + d V_lnn, eq. 6.7),
  // else towards the image centre (away from the finger border).
  const cv::Point2d c = 0.5 * (lm[0] + lm[1]);
  const cv::Point2d u = d / len;
  cv::Point2d n(-u.y, u.x);
  cv::Point2d towards(imageSize(f, side).width / 2.0, imageSize(f, side).height / 2.0);
  const auto& t = f.target.target_px[static_cast<std::size_t>(side)];
  if (targetShown(f) && finite(t[0]) && finite(t[1])) towards = 0.5 * (t[0] + t[1]);
  if (n.dot(towards - c) < 0) n = -n;
  const double a_len = std::clamp(0.25 * len, 14.0, 40.0), head = 0.35 * a_len;
  const cv::Point2d tip = c + n * a_len;
  OverlayShape arrow = make(OverlayShape::Kind::Segments, kLandmark, 1.5);
  arrow.points << toQt(c) << toQt(tip) << toQt(tip) << toQt(tip - n * head + u * head * 0.6) << toQt(tip)
               << toQt(tip - n * head - u * head * 0.6);
  layer.shapes.push_back(std::move(arrow));
  // Label on the other side of the segment, away from the arrow and the target.
  layer.shapes.push_back(label(lm[0] - n * 6.0, QStringLiteral("landmark"), kLandmark, QPointF(0, 12)));
}

void addTargetGraspShapes(OverlayLayer& layer, const FrameResult& f, int side) {
  if (!targetShown(f)) return;
  const auto& t = f.target.target_px[static_cast<std::size_t>(side)];
  if (!finite(t[0]) || !finite(t[1])) return;
  const ImageGrasp& g = f.grasp[static_cast<std::size_t>(side)];
  OverlayShape pts = make(OverlayShape::Kind::Points, QColor(255, 255, 255), 1.5);
  pts.points = {toQt(t[0]), toQt(t[1])};
  pts.marker = OverlayShape::Marker::Square;
  pts.radius_px = 5.0;
  pts.fill = Qt::transparent;
  pts.hollow = true;
  layer.shapes.push_back(std::move(pts));
  OverlayShape target_line = make(OverlayShape::Kind::Segments, QColor(255, 255, 255, 120), 1.0);
  target_line.points = {toQt(t[0]), toQt(t[1])};
  target_line.dashed = true;
  layer.shapes.push_back(std::move(target_line));
  for (int i = 0; i < 2; ++i) {
    const cv::Point2d& ti = t[static_cast<std::size_t>(i)];
    if (g.valid) {
      const cv::Point2d& ci = i == 0 ? g.p1_px : g.p2_px;
      OverlayShape err = make(OverlayShape::Kind::Segments, graspPointColor(i), 1.2);
      err.points = {toQt(ci), toQt(ti)};
      err.dashed = true;
      layer.shapes.push_back(std::move(err));
    }
    OverlayShape inner = make(OverlayShape::Kind::Points, graspPointColor(i), 2.0);
    inner.points = {toQt(ti)};
    inner.marker = OverlayShape::Marker::Square;
    inner.radius_px = 3.5;
    inner.hollow = true;
    layer.shapes.push_back(std::move(inner));
    // Label outside the target segment (the current point's label is up-right of it).
    const cv::Point2d out = unit(ti - 0.5 * (t[0] + t[1]));
    layer.shapes.push_back(label(ti, i == 0 ? QStringLiteral("p1*") : QStringLiteral("p2*"),
                                 graspPointColor(i).lighter(130), outward(out, 3)));
  }
}

void addTargetBoxShapes(OverlayLayer& layer, const FrameResult& f, int side) {
  if (!targetShown(f)) return;
  const auto& box = f.target.target_box_px[static_cast<std::size_t>(side)];
  const std::vector<cv::Point2d> cur = currentBox(f, side);
  const bool ok = f.target.feasible();
  bool all = true;
  for (const auto& p : box) all = all && finite(p);
  if (all) {
    OverlayShape poly = make(OverlayShape::Kind::Polygon, ok ? kTargetBox : kWarning, ok ? 1.8 : 2.2);
    for (const auto& p : box) poly.points << toQt(p);
    poly.fill = ok ? QColor(0, 235, 170, 28) : QColor(255, 170, 0, 40);
    layer.shapes.push_back(std::move(poly));
  }
  bool cur_ok = cur.size() == 4;
  for (const auto& p : cur) cur_ok = cur_ok && finite(p);
  if (cur_ok) {
    OverlayShape poly = make(OverlayShape::Kind::Polygon, kCurrentBox, 1.0);
    for (const auto& p : cur) poly.points << toQt(p);
    poly.dashed = true;
    layer.shapes.push_back(std::move(poly));
  }
  if (!ok && all) {
    // Reason beyond the box side far from the landmark (p_bb2* p_bb3*, eq. 6.14-6.15), where
    // no other label is; the view keeps the text inside the image.
    QString text = QStringLiteral("target infeasible");
    if (!f.target.message.empty())
      text += QStringLiteral(":\n") +
              QString::fromStdString(f.target.message).replace(QStringLiteral("; "), QStringLiteral("\n"));
    const QStringList lines = text.split(QLatin1Char('\n'));
    qsizetype chars = 0;
    for (const QString& l : lines) chars = std::max(chars, l.size());
    const cv::Point2d far = 0.5 * (box[1] + box[2]), near = 0.5 * (box[0] + box[3]);
    const cv::Point2d dir = unit(far - near);
    const cv::Size sz = imageSize(f, side);
    const cv::Point2d at(std::clamp(far.x, 0.0, static_cast<double>(sz.width)),
                         std::clamp(far.y, 0.0, static_cast<double>(sz.height)));
    const double h = 15.0 * static_cast<double>(lines.size());
    const QPointF off(dir.x < -0.7  ? -10.0 - 7.0 * static_cast<double>(chars)
                      : dir.x > 0.7 ? 10.0
                                    : -3.5 * static_cast<double>(chars),
                      dir.y < -0.7  ? -h
                      : dir.y > 0.7 ? 18.0
                                    : 4.0);
    layer.shapes.push_back(label(at, text, kWarning, off));
  }
}

void addTrackingWindowShapes(OverlayLayer& layer, const FrameResult& f, int side) {
  if (side != 0 || !f.left_tracking) return;
  const TrackingResult& t = *f.left_tracking;
  std::vector<OverlayShape> labels;
  for (const WindowSummary& w : t.window) {
    const bool applied = w.id == t.window_entry_id;
    const QColor c = applied ? QColor(255, 255, 80) : QColor(255, 215, 120, 170);
    OverlayShape s = make(OverlayShape::Kind::Segments, c, applied ? 2.5 : 1.2);
    s.points = {toQt(w.p1_px), toQt(w.p2_px)};
    s.dashed = !applied;
    layer.shapes.push_back(std::move(s));
    const QString text =
        applied ? QStringLiteral("#%1 applied, %2 failed").arg(w.id).arg(w.last_failed)
                : QStringLiteral("#%1 (f%2), %3 failed").arg(w.id).arg(w.last_frame).arg(w.last_failed);
    // Left of the p1 end of the entry (the p1 / p2 labels of the selected grasp sit
    // up-right of the points), stacked when entries lie close together.
    const cv::Point2d out = unit(w.p1_px - w.p2_px);
    QPointF off = outward(cv::Point2d(-1, out.y), static_cast<int>(text.size()));
    off.ry() += (out.y >= 0 ? 15.0 : -15.0) * static_cast<double>(labels.size());
    labels.push_back(label(w.p1_px, text, c, off));
  }
  for (auto& l : labels) layer.shapes.push_back(std::move(l));
}

}  // namespace gw::widgets
