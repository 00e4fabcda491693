#include "execution/contact_hold.hpp"

#include <algorithm>
#include <cmath>

#include "common/geometry.hpp"

namespace gw {

namespace {
constexpr double kFaceCos = 0.99996192;  // cos(0.5 deg)

cv::Point2d padNormal(int jaw) { return jaw == 0 ? cv::Point2d(-1, 0) : cv::Point2d(1, 0); }

/// P on jaw 1 (outward normal nP) and Q on jaw 2 (nQ): the compressive line P->Q
/// inside both cones, cos_phi = cos(atan mu).
bool pairHolds(cv::Point2d P, cv::Point2d nP, cv::Point2d Q, cv::Point2d nQ, double cos_phi) {
  const cv::Point2d u = unit(Q - P);
  if (u == cv::Point2d(0, 0)) return false;
  constexpr double kEps = 1e-12;
  return (-nP).dot(u) >= cos_phi - kEps && nQ.dot(u) >= cos_phi - kEps;
}

/// Points of a face segment to try against a point contact at s.
std::vector<double> faceSamples(const JawContact& j, double s) {
  std::vector<double> out{j.s_lo, j.s_hi, std::clamp(s, j.s_lo, j.s_hi)};
  constexpr int kN = 16;
  for (int i = 1; i < kN; ++i) out.push_back(j.s_lo + (j.s_hi - j.s_lo) * i / kN);
  return out;
}
}  // namespace

JawContact jawContact(const std::vector<StripPoint>& pts, int jaw, double t) {
  JawContact j;
  j.jaw = jaw;
  j.t = t;
  const cv::Point2d pn = padNormal(jaw);
  const double exact = t + 1e-9 * (1 + std::abs(t));
  for (const auto& p : pts) {
    // On the pad's face: an edge parallel to it, or a vertex at the very extreme (a vertex
    // merely within tolerance, between edges not parallel to the pad, is not pressed).
    const bool flush = p.normal.dot(pn) >= kFaceCos;
    if (flush || (p.vertex && p.local.x <= exact)) {
      if (!j.has_face) j.s_lo = j.s_hi = p.local.y;
      j.has_face = true;
      j.s_lo = std::min(j.s_lo, p.local.y);
      j.s_hi = std::max(j.s_hi, p.local.y);
      continue;
    }
    const bool dup = std::any_of(j.ends.begin(), j.ends.end(), [&](const StripPoint& q) {
      return std::abs(q.local.y - p.local.y) < 1e-9 && q.normal.dot(p.normal) > 1 - 1e-12;
    });
    if (!dup) j.ends.push_back({cv::Point2d(t, p.local.y), p.normal, false});
  }
  return j;
}

bool antipodal(const JawContact& j1, const JawContact& j2, double mu) {
  const double S = j2.t - j1.t;
  if (!(S > 0) || !(mu >= 0)) return false;
  const double cos_phi = 1.0 / std::sqrt(1.0 + mu * mu);
  const cv::Point2d n1 = padNormal(0), n2 = padNormal(1);
  if (j1.has_face && j2.has_face) {
    const double gap = std::max(j1.s_lo, j2.s_lo) - std::min(j1.s_hi, j2.s_hi);
    if (gap <= mu * S + 1e-12) return true;
  }
  if (j1.has_face)
    for (const auto& q : j2.ends)
      for (const double s : faceSamples(j1, q.local.y))
        if (pairHolds({j1.t, s}, n1, q.local, q.normal, cos_phi)) return true;
  if (j2.has_face)
    for (const auto& p : j1.ends)
      for (const double s : faceSamples(j2, p.local.y))
        if (pairHolds(p.local, p.normal, {j2.t, s}, n2, cos_phi)) return true;
  for (const auto& p : j1.ends)
    for (const auto& q : j2.ends)
      if (pairHolds(p.local, p.normal, q.local, q.normal, cos_phi)) return true;
  return false;
}

std::vector<ExecutionContact> worldContacts(const JawContact& j1, const JawContact& j2, const JawFrame& f) {
  std::vector<ExecutionContact> out;
  for (const JawContact* j : {&j1, &j2}) {
    const cv::Point2d pn = f.dirToWorld(padNormal(j->jaw));
    if (j->has_face) {
      out.push_back({j->jaw, f.toWorld({j->t, j->s_lo}), pn, true});
      if (j->s_hi - j->s_lo > 1e-9) out.push_back({j->jaw, f.toWorld({j->t, j->s_hi}), pn, true});
    }
    for (const auto& p : j->ends) out.push_back({j->jaw, f.toWorld(p.local), f.dirToWorld(p.normal), false});
  }
  return out;
}

}  // namespace gw
