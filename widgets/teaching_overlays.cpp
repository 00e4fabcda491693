#include "widgets/teaching_overlays.hpp"

#include <cmath>

#include "widgets/overlay_build.hpp"

namespace gw::widgets {
namespace {

OverlayShape text(cv::Point2d at, const QString& t, QColor c) {
  OverlayShape s = makeShape(OverlayShape::Kind::Text, c);
  s.points << toQt(at);
  s.text = t;
  s.fill = QColor(0, 0, 0, 160);
  return s;
}

cv::Point2d rotate(cv::Point2d v, double deg) {
  const double a = deg * CV_PI / 180.0, c = std::cos(a), s = std::sin(a);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

QColor verdict(bool failed) { return failed ? QColor(230, 40, 40) : QColor(40, 200, 60); }

void addPoint(std::vector<OverlayLayer>& L, const PointInspection& p, const CriterionCheck& alpha,
              const CriterionCheck& beta, double beta_deg, double signed_beta, int index, double cone_deg) {
  OverlayShape nb = makeShape(OverlayShape::Kind::Segments, QColor(255, 170, 0), 2.0);
  nb.points << toQt(p.p_px) << toQt(p.before_px) << toQt(p.p_px) << toQt(p.after_px);
  OverlayShape ends = makeShape(OverlayShape::Kind::Points, QColor(255, 170, 0));
  ends.points << toQt(p.before_px) << toQt(p.after_px);
  ends.radius_px = 3.5;
  L[1].shapes.push_back(nb);
  L[1].shapes.push_back(ends);
  L[1].shapes.push_back(text(p.before_px + p.normal * 14,
                             QString("α%1 = %2°").arg(index).arg(alpha.value, 0, 'f', 1),
                             verdict(alpha.failed)));
  const double len = 28;
  OverlayShape n = makeShape(OverlayShape::Kind::Segments, QColor(70, 150, 255), 2.0);
  n.points << toQt(p.p_px) << toQt(p.p_px + p.normal * len);
  OverlayShape cone = makeShape(OverlayShape::Kind::Segments, verdict(beta.failed), 1.2);
  cone.dashed = true;
  const cv::Point2d in = -p.normal;
  for (double s : {-1.0, 1.0}) cone.points << toQt(p.p_px) << toQt(p.p_px + rotate(in, s * cone_deg) * len);
  L[2].shapes.push_back(n);
  L[2].shapes.push_back(cone);
  L[2].shapes.push_back(text(p.p_px + p.normal * (len + 6),
                             QString("β%1 = %2°").arg(index).arg(signed_beta, 0, 'f', 1),
                             verdict(beta.failed)));
  (void)beta_deg;
  OverlayShape h = makeShape(OverlayShape::Kind::Points, QColor(255, 255, 255), 2.0);
  h.points << toQt(p.p_px);
  h.radius_px = 7;
  h.hollow = true;
  L[4].shapes.push_back(h);
  L[4].shapes.push_back(text(p.p_px, QString::number(index), Qt::white));
}

}  // namespace

std::vector<OverlayLayer> teachingLayers(const ObjectDescription& obj, const PairInspection& in) {
  std::vector<OverlayLayer> L(5);
  const char* ids[] = {"teach_contours", "teach_neighbourhood", "teach_normals", "teach_line",
                       "teach_handles"};
  const char* titles[] = {"Contours", "k-neighbourhoods and α", "Normals, friction cones and β",
                          "Grasp line, centroid and γ", "Grasp points"};
  for (int i = 0; i < 5; ++i) L[i].id = ids[i], L[i].title = titles[i];
  for (std::size_t c = 0; c < obj.contours.size(); ++c) {
    OverlayShape s =
        makeShape(OverlayShape::Kind::Polygon, c == 0 ? QColor(0, 200, 120) : QColor(0, 190, 220), 1.2);
    for (const auto& p : obj.contours[c].points) s.points << toQt(p);
    L[0].shapes.push_back(std::move(s));
  }
  const auto& k = in.eval.checks;
  if (k.size() < 7) return L;
  addPoint(L, in.p1, k[0], k[2], in.friction_half_angle_deg, in.eval.beta1_deg, 1,
           in.friction_half_angle_deg);
  addPoint(L, in.p2, k[1], k[3], in.friction_half_angle_deg, in.eval.beta2_deg, 2,
           in.friction_half_angle_deg);
  const bool stable = in.eval.stable();
  const cv::Point2d d = in.p2.p_px - in.p1.p_px;
  OverlayShape ext = makeShape(OverlayShape::Kind::Polyline, QColor(200, 200, 200), 1.0);
  ext.dashed = true;
  ext.points << toQt(in.p1.p_px - d * 0.25) << toQt(in.p2.p_px + d * 0.25);
  OverlayShape line = makeShape(OverlayShape::Kind::Polyline, verdict(!stable), 2.5);
  line.points << toQt(in.p1.p_px) << toQt(in.p2.p_px);
  OverlayShape perp = makeShape(OverlayShape::Kind::Polyline, verdict(k[4].failed), 1.5);
  perp.points << toQt(in.centroid_px) << toQt(in.gamma_foot_px);
  OverlayShape c = makeShape(OverlayShape::Kind::Points, QColor(255, 60, 200));
  c.marker = OverlayShape::Marker::Diamond;
  c.radius_px = 5;
  c.points << toQt(in.centroid_px);
  L[3].shapes = {ext, line, perp, c,
                 text((in.centroid_px + in.gamma_foot_px) * 0.5,
                      QString("γ = %1 px").arg(in.eval.gamma_px, 0, 'f', 1), verdict(k[4].failed))};
  return L;
}

OverlayLayer polygonDraftLayer(const std::vector<QPointF>& vertices) {
  OverlayLayer l;
  l.id = "teach_polygon_draft";
  l.title = "Polygon being drawn";
  OverlayShape s = makeShape(OverlayShape::Kind::Polyline, QColor(255, 255, 0), 2.0);
  OverlayShape v = makeShape(OverlayShape::Kind::Points, QColor(255, 255, 0));
  for (const QPointF& p : vertices) s.points << p, v.points << p;
  l.shapes = {s, v};
  return l;
}

Verdict verdictOf(const PairInspection& in, const GraspParams& prm) {
  const QColor ok(32, 160, 64), fail(224, 48, 48);
  const auto& e = in.eval;
  Verdict v;
  for (const CriterionCheck& c : e.checks) {
    const bool lower = criterionIsLowerBound(c.criterion), px = criterionInPx(c.criterion);
    v.rows.push_back({QString::fromUtf8(name(c.criterion)),
                      QString("%1 %2").arg(c.value, 0, 'f', 1).arg(px ? "px" : "°"), lower ? "≥" : "≤",
                      QString::number(c.threshold, 'f', 1), !c.failed});
  }
  v.lines.push_back({QString("%1 grasp · opening %2 px")
                         .arg(e.type == GraspType::Squeezing ? "squeezing" : "expansion")
                         .arg(e.opening_px, 0, 'f', 1),
                     QColor(), true});
  v.lines.push_back(e.stable()
                        ? VerdictLine{"stable", ok, false}
                        : VerdictLine{"unstable: " + QString::fromStdString(e.reasons()), fail, false});
  v.lines.push_back(
      {QString(e.feasible ? "fits the gripper [%1, %2] px" : "does not fit the gripper [%1, %2] px")
           .arg(prm.min_opening_px)
           .arg(prm.max_opening_px),
       e.feasible ? ok : fail, false});
  v.lines.push_back({QString("quality %1 (0 = best)").arg(e.quality, 0, 'f', 3), QColor(), true});
  QString terms = "=";
  for (std::size_t i = 0; i < in.terms.size(); ++i)
    terms += QString("%1 %2×%3 %4")
                 .arg(i ? " +" : "")
                 .arg(in.terms[i].weight, 0, 'g', 3)
                 .arg(QString::fromStdString(in.terms[i].name))
                 .arg(in.terms[i].term, 0, 'f', 3);
  v.lines.push_back({terms, QColor(), false, true});
  return v;
}

}  // namespace gw::widgets
