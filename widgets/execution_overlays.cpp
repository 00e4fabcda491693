#include "widgets/execution_overlays.hpp"

#include <algorithm>
#include <cmath>

#include "common/geometry.hpp"
#include "widgets/overlay_build.hpp"

namespace gw::widgets {
namespace {

constexpr double kPlateDepthPx = 10;    ///< how far a pad's plate is drawn behind its face
constexpr double kConeLengthPx = 26;    ///< drawn length of a friction cone's edges at most
constexpr double kNormalLengthPx = 12;  ///< drawn length of a contact's outward normal

cv::Point2d rotate(cv::Point2d v, double rad) {
  const double c = std::cos(rad), s = std::sin(rad);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

OverlayShape label(cv::Point2d at, const QString& t, QColor c) {
  OverlayShape s = makeShape(OverlayShape::Kind::Text, c);
  s.points << toQt(at);
  s.text = t;
  s.fill = QColor(0, 0, 0, 160);
  return s;
}

/// The state drawn: a trace step, or the final state of the result.
struct Shown {
  double half1 = 0, half2 = 0;
  ObjectPose pose;
  const std::vector<ExecutionContact>* contacts = nullptr;
  std::string phase;
  bool last = true;
};

Shown shownState(const ExecutionGrasp& g, const ExecutionResult& r, int step) {
  Shown s;
  if (r.trace.empty() || step < 0) {
    s.half1 = s.half2 = (r.final_opening_px > 0 ? r.final_opening_px : g.opening_px) / 2;
    s.pose = r.pose;
    s.contacts = &r.contacts;
    return s;
  }
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(step), r.trace.size() - 1);
  const ExecutionStep& st = r.trace[i];
  s.half1 = st.half_opening1_px;
  s.half2 = st.half_opening2_px;
  s.pose = st.pose;
  s.contacts = &st.contacts;
  s.phase = st.phase;
  s.last = i + 1 == r.trace.size();
  return s;
}

void addJaws(OverlayLayer& L, const ExecutionGrasp& g, const Shown& s, double jaw_width_px) {
  const double a = g.angle_deg * kDegToRad;
  const cv::Point2d d(std::cos(a), std::sin(a)), e(-d.y, d.x);
  const double hw = jaw_width_px / 2;
  const std::pair<double, cv::Point2d> jaws[] = {{s.half1, -d}, {s.half2, d}};
  int index = 1;
  for (const auto& [half, out] : jaws) {
    const cv::Point2d face = g.center_px + out * half;
    OverlayShape plate = makeShape(OverlayShape::Kind::Polygon, QColor(255, 220, 60), 1.5);
    plate.fill = QColor(255, 220, 60, 110);
    plate.points << toQt(face + e * hw) << toQt(face + e * hw + out * kPlateDepthPx)
                 << toQt(face - e * hw + out * kPlateDepthPx) << toQt(face - e * hw);
    OverlayShape pad = makeShape(OverlayShape::Kind::Polyline, QColor(255, 240, 120), 3.0);
    pad.points << toQt(face + e * hw) << toQt(face - e * hw);
    L.shapes.push_back(std::move(plate));
    L.shapes.push_back(std::move(pad));
    L.shapes.push_back(
        label(face + out * (kPlateDepthPx + 4), QString("jaw %1").arg(index++), QColor(255, 230, 120)));
  }
}

/// Cones reach at most 45 % of the way to the other pad, so the two jaws' cones do not overlap.
void addContacts(OverlayLayer& L, const std::vector<ExecutionContact>& contacts, double mu,
                 double opening_px) {
  const double half = std::atan(std::max(0.0, mu));
  const double len = std::clamp(0.45 * opening_px, 4.0, kConeLengthPx);
  for (const ExecutionContact& c : contacts) {
    OverlayShape n = makeShape(OverlayShape::Kind::Segments, QColor(70, 150, 255), 2.0);
    n.points << toQt(c.point_px) << toQt(c.point_px + c.normal * kNormalLengthPx);
    OverlayShape cone = makeShape(OverlayShape::Kind::Polygon, QColor(80, 230, 255), 1.2);
    cone.fill = QColor(80, 230, 255, 60);
    const cv::Point2d in = -c.normal;
    cone.points << toQt(c.point_px) << toQt(c.point_px + rotate(in, half) * len)
                << toQt(c.point_px + rotate(in, -half) * len);
    OverlayShape p = makeShape(OverlayShape::Kind::Points, QColor(255, 60, 200));
    p.radius_px = 4.5;
    p.points << toQt(c.point_px);
    L.shapes.push_back(std::move(cone));
    L.shapes.push_back(std::move(n));
    L.shapes.push_back(std::move(p));
  }
}

void addPath(OverlayLayer& L, const ExecutionGrasp& g, const ExecutionResult& r, int step) {
  const double a = g.angle_deg * kDegToRad;
  const cv::Point2d d(std::cos(a), std::sin(a));
  OverlayShape line = makeShape(OverlayShape::Kind::Polyline, QColor(220, 220, 220), 1.0);
  line.dashed = true;
  line.points << toQt(g.center_px - d * (g.opening_px / 2 + kPlateDepthPx))
              << toQt(g.center_px + d * (g.opening_px / 2 + kPlateDepthPx));
  L.shapes.push_back(std::move(line));
  if (r.trace.empty()) return;
  OverlayShape path = makeShape(OverlayShape::Kind::Polyline, QColor(255, 60, 200), 1.5);
  const std::size_t n =
      step < 0 ? r.trace.size() : std::min(static_cast<std::size_t>(step) + 1, r.trace.size());
  for (std::size_t i = 0; i < n; ++i) {
    const ObjectPose& p = r.trace[i].pose;
    path.points << toQt(p.apply(p.pivot_px));
  }
  L.shapes.push_back(std::move(path));
}

}  // namespace

QColor outcomeColor(ExecutionOutcome o) {
  switch (o) {
    case ExecutionOutcome::Holds:
      return QColor(32, 170, 64);
    case ExecutionOutcome::Slips:
      return QColor(235, 140, 20);
    case ExecutionOutcome::Blocked:
      return QColor(224, 48, 48);
    case ExecutionOutcome::Misses:
      break;
  }
  return QColor(150, 150, 150);
}

std::vector<OverlayLayer> executionLayers(const ExecutionObject& obj, const ExecutionGrasp& g,
                                          const ExecutionResult& r, int step, double jaw_width_px) {
  std::vector<OverlayLayer> L(5);
  const char* ids[] = {"exec_start", "exec_path", "exec_object", "exec_jaws", "exec_contacts"};
  const char* titles[] = {"Object before the grasp", "Grasp line and centroid path", "Object (moved)", "Jaws",
                          "Contacts and friction cones"};
  for (int i = 0; i < 5; ++i) L[i].id = ids[i], L[i].title = titles[i];
  const Shown s = shownState(g, r, step);
  const QColor moved = s.last ? outcomeColor(r.outcome) : QColor(0, 200, 120);
  for (std::size_t c = 0; c < obj.contours.size(); ++c) {
    OverlayShape before = makeShape(OverlayShape::Kind::Polygon, QColor(170, 170, 170), 1.0);
    before.dashed = true;
    OverlayShape now = makeShape(OverlayShape::Kind::Polygon, moved, c == 0 ? 2.0 : 1.5);
    for (const cv::Point2d& p : obj.contours[c]) {
      before.points << toQt(p);
      now.points << toQt(s.pose.apply(p));
    }
    L[0].shapes.push_back(std::move(before));
    L[2].shapes.push_back(std::move(now));
  }
  addPath(L[1], g, r, step);
  addJaws(L[3], g, s, jaw_width_px);
  if (s.contacts) addContacts(L[4], *s.contacts, r.mu, s.half1 + s.half2);
  return L;
}

Verdict executionVerdict(const ExecutionResult& r, const RobustShown& robust) {
  Verdict v;
  const QColor c = outcomeColor(r.outcome);
  QString head = QString::fromLatin1(name(r.outcome));
  if (!r.blocked_by.empty()) head += QString(" by %1").arg(QString::fromStdString(r.blocked_by));
  v.lines.push_back({head, c, true});
  if (!r.message.empty()) v.lines.push_back({QString::fromStdString(r.message), c, false});
  v.lines.push_back({QString("object turned %1° · slid %2 px")
                         .arg(r.pose.rotation_deg, 0, 'f', 1)
                         .arg(cv::norm(r.pose.translation_px), 0, 'f', 1),
                     QColor(), false});
  v.lines.push_back({QString("%1 contact(s) · μ = %2 (cone ±%3°) · opening %4 px")
                         .arg(r.contacts.size())
                         .arg(r.mu, 0, 'f', 3)
                         .arg(std::atan(std::max(0.0, r.mu)) * kRadToDeg, 0, 'f', 1)
                         .arg(r.final_opening_px, 0, 'f', 1),
                     QColor(), false});
  v.lines.push_back(
      {QString("ε = %1 (resistance to the worst wrench)").arg(r.epsilon, 0, 'f', 4), QColor(), true});
  if (robust.samples <= 0)
    v.lines.push_back({"success probability: not computed (samples = 0)", QColor(), false, true});
  else if (robust.computing || !robust.result)
    v.lines.push_back({QString("success probability: computing %1 samples (seed %2)...")
                           .arg(robust.samples)
                           .arg(robust.seed),
                       QColor(), false});
  else {
    const RobustSuccess& s = *robust.result;
    v.lines.push_back({QString("success probability %1 % (%2 of %3 hold, seed %4)")
                           .arg(100.0 * s.probability, 0, 'f', 1)
                           .arg(s.holds)
                           .arg(s.samples)
                           .arg(robust.seed),
                       s.probability >= 0.5 ? outcomeColor(ExecutionOutcome::Holds)
                                            : outcomeColor(ExecutionOutcome::Blocked),
                       true});
    v.lines.push_back({QString("slips %1 · blocked %2 · misses %3")
                           .arg(s.by_outcome[1])
                           .arg(s.by_outcome[2])
                           .arg(s.by_outcome[3]),
                       QColor(), false, true});
  }
  return v;
}

void appendWouldItHold(Verdict& v, const ExecutionResult& r) {
  const QColor c = outcomeColor(r.outcome);
  QString head = QString("would it hold? %1").arg(QString::fromLatin1(name(r.outcome)));
  if (r.outcome == ExecutionOutcome::Holds)
    head += QString(" (ε %1, turns %2°)").arg(r.epsilon, 0, 'f', 3).arg(r.pose.rotation_deg, 0, 'f', 1);
  else if (!r.blocked_by.empty())
    head += QString(" by %1").arg(QString::fromStdString(r.blocked_by));
  v.lines.push_back({head, c, true});
  if (!r.message.empty()) v.lines.push_back({QString::fromStdString(r.message), c, false, true});
}

}  // namespace gw::widgets
